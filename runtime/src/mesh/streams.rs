//! A mesh as the GPU reads it: one stream of four floats per vertex for every attribute a
//! shader may read, and which stream feeds which vertex input of a bundle.
//!
//! Consumes a [`Mesh`]; produces vertex streams and indices.

use effectc_compiler::effect::AttributeSemantic;
use glam::{Vec2, Vec4};

use super::Mesh;
use crate::error::Result;

/// Vertex attributes are uploaded as four floats each, one buffer per attribute; a pipeline
/// reads as many components as the shader declares.
pub const ATTRIBUTE_STRIDE: u64 = 16;

/// WebGPU's default limit of vertex buffers, which the runtime and the page keep to (a frame
/// that renders here renders in a browser). OpenGL guarantees 16 attributes: an effect with
/// more inputs than this reads them all from one interleaved buffer ([`interleaved`]).
pub const MAX_VERTEX_BUFFERS: usize = 8;

/// The streams `order` names, interleaved: per vertex, each stream's four floats in turn (a
/// stride of `ATTRIBUTE_STRIDE` × their number). `None` names the first stream the mesh lacks.
///
/// # Errors
/// A stream of `order` that `streams` lacks.
pub fn interleaved(
    streams: &[Stream],
    order: &[AttributeSemantic],
) -> std::result::Result<Vec<Vec4>, AttributeSemantic> {
    let picked: Vec<&Vec<Vec4>> = order
        .iter()
        .map(|s| {
            streams
                .iter()
                .find(|(m, _)| m == s)
                .map(|(_, d)| d)
                .ok_or(*s)
        })
        .collect::<std::result::Result<_, _>>()?;
    let n = picked.first().map_or(0, |d| d.len());
    let mut out = Vec::with_capacity(n * picked.len());
    for v in 0..n {
        for d in &picked {
            out.push(d.get(v).copied().unwrap_or(Vec4::ZERO));
        }
    }
    Ok(out)
}

/// The vertex semantic a bundle input is fed from: its declared semantic, else its name if it
/// is one of the standard names.
pub fn input_semantic(
    name: &str,
    declared: Option<AttributeSemantic>,
) -> Option<AttributeSemantic> {
    declared.or(match name {
        "position" => Some(AttributeSemantic::Position),
        "normal" => Some(AttributeSemantic::Normal),
        "texcoord" => Some(AttributeSemantic::TexCoord),
        "tangent" => Some(AttributeSemantic::Tangent),
        "color" => Some(AttributeSemantic::Color),
        _ => None,
    })
}

/// One attribute's values, four floats per vertex.
pub type Stream = (AttributeSemantic, Vec<Vec4>);

/// A mesh as the GPU reads it: one stream of four floats per vertex for every attribute
/// semantic a shader may read (normals and tangents computed where the mesh lacks them; GL's
/// current colour, secondary colour and fog coordinate where it has none), and its indices.
///
/// # Errors
/// The mesh is inconsistent ([`Mesh::validate`]).
pub fn vertex_streams(mesh: &Mesh) -> Result<(Vec<Stream>, Vec<u32>)> {
    mesh.validate()?;
    let mesh = mesh.completed();
    let mut streams = Vec::new();
    streams.push((
        AttributeSemantic::Position,
        mesh.positions.iter().map(|p| p.extend(1.0)).collect(),
    ));
    if let Some(n) = &mesh.normals {
        streams.push((
            AttributeSemantic::Normal,
            n.iter().map(|v| v.extend(0.0)).collect(),
        ));
    }
    let uv4 =
        |t: &[Vec2]| -> Vec<Vec4> { t.iter().map(|v| Vec4::new(v.x, v.y, 0.0, 1.0)).collect() };
    if let Some(t) = &mesh.texcoords {
        let uv = uv4(t);
        // GL's gl_MultiTexCoord2–7 read the mesh's first set too; set 1 reads the light-map
        // layout where the mesh has one.
        let own_set1 = mesh
            .texcoords1
            .as_ref()
            .is_some_and(|t| t.len() == mesh.positions.len());
        for set in 1..8 {
            if let Some(s) = AttributeSemantic::tex_coord(set)
                && !(set == 1 && own_set1)
            {
                streams.push((s, uv.clone()));
            }
        }
        streams.push((AttributeSemantic::TexCoord, uv));
    }
    if let Some(t) = &mesh.texcoords1
        && t.len() == mesh.positions.len()
    {
        streams.push((AttributeSemantic::TexCoord1, uv4(t)));
    }
    if let Some(t) = &mesh.tangents {
        streams.push((AttributeSemantic::Tangent, t.clone()));
    }
    let n = mesh.positions.len();
    streams.push((AttributeSemantic::Color, vec![Vec4::ONE; n]));
    // GL's initial current secondary colour and fog coordinate.
    streams.push((AttributeSemantic::SecondaryColor, vec![Vec4::W; n]));
    streams.push((AttributeSemantic::FogCoord, vec![Vec4::ZERO; n]));
    Ok((streams, mesh.indices))
}

/// Turns each triangle's indices `(a, b, c)` into `(c, a, b)`: the same triangle, wound the same
/// way, whose first vertex is the one OpenGL takes a `flat` varying from (its provoking vertex
/// is a triangle's last, WebGPU's its first). The WebGPU draws use it, so a flat varying that
/// differs per vertex has OpenGL's value; OpenGL itself draws the mesh's own order.
pub fn last_vertex_provokes(indices: &mut [u32]) {
    for t in indices.chunks_exact_mut(3) {
        t.rotate_right(1);
    }
}
