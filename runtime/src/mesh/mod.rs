//! Meshes: built-in shapes, OBJ files, and what a mesh lacks computed on the CPU — texture
//! coordinates by planar, cylindrical or spherical generation with the seam fix ([`texgen`]),
//! normals and tangents.
//!
//! Consumes a [`MeshSource`] (a shape or an OBJ file); produces a [`Mesh`] of indexed triangles.
//! Conventions are OpenGL's: counter-clockwise front faces, v = 0 at the bottom of the texture.
//! The round shapes have their axis (and the sphere its poles) along z, which is the axis the
//! texgen effects of the library use; a scene turns them upright with its transform.

mod streams;
mod texgen;

use std::f32::consts::{PI, TAU};
use std::path::Path;

use glam::{Vec2, Vec3, Vec4};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

pub use streams::{
    ATTRIBUTE_STRIDE, MAX_VERTEX_BUFFERS, input_semantic, interleaved, last_vertex_provokes,
    vertex_streams,
};
pub use texgen::{TexGen, texgen_uv};

/// Largest vertex (and index) count of one mesh.
pub const MAX_MESH_VERTICES: usize = 1 << 22;
/// Largest OBJ file, in bytes (read whole before it is parsed).
pub const MAX_OBJ_BYTES: u64 = 512 << 20;

/// Indexed triangles with optional attributes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    pub normals: Option<Vec<Vec3>>,
    pub texcoords: Option<Vec<Vec2>>,
    /// A second coordinate set (`TexCoord1`) where no two triangles share a point: the light-map
    /// layout. The built-in shapes lay their faces out in [0, 1]² with gutters between them; a
    /// mesh without one reads `texcoords` there.
    pub texcoords1: Option<Vec<Vec2>>,
    /// xyz the tangent along +u, w the handedness of (normal, tangent, bitangent along +v).
    pub tangents: Option<Vec<Vec4>>,
    pub indices: Vec<u32>,
}

/// A built-in shape, or an OBJ file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum MeshSource {
    /// An OBJ file, relative to the scene file.
    Obj(String),
    /// Axis-aligned cube centred on the origin, each face mapped 0..1.
    Cube { size: f32 },
    /// Square in the xy plane facing +z; `repeat` copies of the texture across it, made of
    /// `segments × segments` cells (default 1).
    Plane {
        size: f32,
        repeat: f32,
        #[serde(default = "one_segment")]
        segments: u32,
    },
    /// Latitude/longitude sphere with poles on ±z.
    Sphere {
        radius: f32,
        segments: u32,
        rings: u32,
    },
    /// Open-ended tube around z, with caps when `caps` is true.
    Cylinder {
        radius: f32,
        height: f32,
        segments: u32,
        caps: bool,
    },
    /// Ring around z: `major` radius to the tube's centre, `minor` the tube's radius.
    Torus {
        major: f32,
        minor: f32,
        segments: u32,
        sides: u32,
    },
    /// A six-sided barrel: a hexagonal prism around z with flat sides and caps.
    Barrel { radius: f32, height: f32 },
}

impl MeshSource {
    /// Builds the shape, or reads the OBJ file relative to `dir`.
    ///
    /// # Errors
    /// Non-positive sizes, too few or too many segments; an OBJ file that cannot be read.
    pub fn build(&self, dir: &Path) -> Result<Mesh> {
        let bad = |message: String| Error::Mesh {
            mesh: format!("{self:?}"),
            message,
        };
        let check = |v: f32, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(bad(format!("{what} must be positive and finite, not {v}")))
            }
        };
        let check_n = |n: u32, min: u32, what: &str| {
            if (min..=4096).contains(&n) {
                Ok(())
            } else {
                Err(bad(format!("{what} must be in {min}..=4096, not {n}")))
            }
        };
        // Vertices the shape will have, checked before anything is allocated.
        let grid = |c: u32, r: u32| (u64::from(c) + 1) * (u64::from(r) + 1);
        let vertices = match *self {
            MeshSource::Obj(_) | MeshSource::Cube { .. } | MeshSource::Barrel { .. } => 0,
            MeshSource::Plane { segments, .. } => grid(segments, segments),
            MeshSource::Sphere {
                segments, rings, ..
            } => grid(segments, rings),
            MeshSource::Cylinder { segments, .. } => {
                grid(segments, 1) + 2 * (u64::from(segments) + 2)
            }
            MeshSource::Torus {
                segments, sides, ..
            } => grid(segments, sides),
        };
        if vertices > MAX_MESH_VERTICES as u64 {
            return Err(bad(format!(
                "{vertices} vertices; a mesh has at most {MAX_MESH_VERTICES} (MAX_MESH_VERTICES)"
            )));
        }
        let mut b = Builder::default();
        match *self {
            MeshSource::Obj(ref file) => return Mesh::load_obj(&dir.join(file)),
            MeshSource::Cube { size } => {
                check(size, "size")?;
                let h = size * 0.5;
                // (normal, u axis, v axis) per face; u × v = normal keeps the winding CCW.
                let faces = [
                    (Vec3::X, Vec3::NEG_Z, Vec3::Y),
                    (Vec3::NEG_X, Vec3::Z, Vec3::Y),
                    (Vec3::Y, Vec3::X, Vec3::NEG_Z),
                    (Vec3::NEG_Y, Vec3::X, Vec3::Z),
                    (Vec3::Z, Vec3::X, Vec3::Y),
                    (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
                ];
                for (i, (n, u, v)) in faces.into_iter().enumerate() {
                    b.chart = Chart::cell(i as u32 % 3, i as u32 / 3, (3, 2));
                    b.quad(
                        [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(s, t)| {
                            let p = (n + u * (2.0 * s - 1.0) + v * (2.0 * t - 1.0)) * h;
                            (p, n, Vec2::new(s, t))
                        }),
                    );
                }
            }
            MeshSource::Plane {
                size,
                repeat,
                segments,
            } => {
                check(size, "size")?;
                check(repeat, "repeat")?;
                check_n(segments, 1, "segments")?;
                let h = size * 0.5;
                b.chart.repeat = repeat;
                b.grid(segments, segments, |s, t| {
                    (
                        Vec3::new((2.0 * s - 1.0) * h, (2.0 * t - 1.0) * h, 0.0),
                        Vec3::Z,
                        Vec2::new(s, t) * repeat,
                    )
                });
            }
            MeshSource::Sphere {
                radius,
                segments,
                rings,
            } => {
                check(radius, "radius")?;
                check_n(segments, 3, "segments")?;
                check_n(rings, 2, "rings")?;
                b.grid(segments, rings, |u, v| {
                    let (phi, theta) = (u * TAU - PI, v * PI - PI * 0.5);
                    let n = Vec3::new(
                        theta.cos() * phi.cos(),
                        theta.cos() * phi.sin(),
                        theta.sin(),
                    );
                    (n * radius, n, Vec2::new(u, v))
                });
            }
            MeshSource::Cylinder {
                radius,
                height,
                segments,
                caps,
            } => {
                check(radius, "radius")?;
                check(height, "height")?;
                check_n(segments, 3, "segments")?;
                b.chart = Chart::SIDES;
                b.grid(segments, 1, |u, v| {
                    let phi = u * TAU - PI;
                    let n = Vec3::new(phi.cos(), phi.sin(), 0.0);
                    (
                        n * radius + Vec3::Z * (v - 0.5) * height,
                        n,
                        Vec2::new(u, v),
                    )
                });
                if caps {
                    b.caps(radius, height, segments);
                }
            }
            MeshSource::Torus {
                major,
                minor,
                segments,
                sides,
            } => {
                check(major, "major")?;
                check(minor, "minor")?;
                check_n(segments, 3, "segments")?;
                check_n(sides, 3, "sides")?;
                b.grid(segments, sides, |u, v| {
                    let (phi, theta) = (u * TAU - PI, v * TAU - PI);
                    let ring = Vec3::new(phi.cos(), phi.sin(), 0.0);
                    let n = ring * -theta.cos() + Vec3::Z * -theta.sin();
                    (ring * major + n * minor, n, Vec2::new(u, v))
                });
            }
            MeshSource::Barrel { radius, height } => {
                check(radius, "radius")?;
                check(height, "height")?;
                // Six flat sides, each its own quad so that normals stay flat.
                b.chart = Chart::SIDES;
                for i in 0..6 {
                    let (u0, u1) = (i as f32 / 6.0, (i + 1) as f32 / 6.0);
                    let at = |u: f32| {
                        let phi = u * TAU - PI;
                        Vec3::new(phi.cos(), phi.sin(), 0.0) * radius
                    };
                    let n = ((at(u0) + at(u1)) * 0.5).normalize_or(Vec3::X);
                    let z = Vec3::Z * height * 0.5;
                    b.quad([
                        (at(u0) - z, n, Vec2::new(u0, 0.0)),
                        (at(u1) - z, n, Vec2::new(u1, 0.0)),
                        (at(u1) + z, n, Vec2::new(u1, 1.0)),
                        (at(u0) + z, n, Vec2::new(u0, 1.0)),
                    ]);
                }
                b.caps(radius, height, 6);
            }
        }
        let mut mesh = b.mesh;
        mesh.compute_tangents();
        Ok(mesh)
    }
}

fn one_segment() -> u32 {
    1
}

#[derive(Default)]
struct Builder {
    mesh: Mesh,
    /// Where the faces pushed now go in the light-map layout.
    chart: Chart,
}

/// A rectangle of the light-map layout ([`Mesh::texcoords1`]) that a face's texture
/// coordinates, divided by `repeat`, are mapped into.
#[derive(Clone, Copy)]
struct Chart {
    origin: Vec2,
    size: Vec2,
    repeat: f32,
}

impl Default for Chart {
    fn default() -> Chart {
        Chart {
            origin: Vec2::ZERO,
            size: Vec2::ONE,
            repeat: 1.0,
        }
    }
}

impl Chart {
    /// Gutter around each cell, as a share of the layout: texels a light map's filtering and
    /// its dilation may fill without reaching another face.
    const GUTTER: f32 = 1.0 / 64.0;
    /// A round shape's sides: the upper two thirds (its caps share the third below).
    const SIDES: Chart = Chart {
        origin: Vec2::new(0.0, 1.0 / 3.0 + Chart::GUTTER),
        size: Vec2::new(1.0, 2.0 / 3.0 - Chart::GUTTER),
        repeat: 1.0,
    };

    /// Cell (column, row) of a `grid` of equal cells, inside its gutter.
    fn cell(column: u32, row: u32, grid: (u32, u32)) -> Chart {
        let cell = Vec2::new(1.0 / grid.0 as f32, 1.0 / grid.1 as f32);
        Chart {
            origin: Vec2::new(column as f32, row as f32) * cell + Vec2::splat(Chart::GUTTER),
            size: cell - Vec2::splat(2.0 * Chart::GUTTER),
            repeat: 1.0,
        }
    }

    fn place(&self, uv: Vec2) -> Vec2 {
        self.origin + self.size * (uv / self.repeat)
    }
}

impl Builder {
    fn push(&mut self, (p, n, uv): (Vec3, Vec3, Vec2)) -> u32 {
        let m = &mut self.mesh;
        m.positions.push(p);
        m.normals.get_or_insert_with(Vec::new).push(n);
        m.texcoords.get_or_insert_with(Vec::new).push(uv);
        m.texcoords1
            .get_or_insert_with(Vec::new)
            .push(self.chart.place(uv));
        (m.positions.len() - 1) as u32
    }

    /// Two triangles from four corners in counter-clockwise order.
    fn quad(&mut self, corners: [(Vec3, Vec3, Vec2); 4]) {
        let i = corners.map(|c| self.push(c));
        self.mesh
            .indices
            .extend([i[0], i[1], i[2], i[0], i[2], i[3]]);
    }

    /// A `(columns + 1) × (rows + 1)` vertex grid over (u, v) ∈ [0, 1]²; the u = 0 and u = 1
    /// columns are separate vertices (the authored seam), as are the pole rows.
    fn grid(&mut self, columns: u32, rows: u32, f: impl Fn(f32, f32) -> (Vec3, Vec3, Vec2)) {
        let base = self.mesh.positions.len() as u32;
        for r in 0..=rows {
            for c in 0..=columns {
                self.push(f(c as f32 / columns as f32, r as f32 / rows as f32));
            }
        }
        let w = columns + 1;
        for r in 0..rows {
            for c in 0..columns {
                let a = base + r * w + c;
                self.mesh
                    .indices
                    .extend([a, a + 1, a + w + 1, a, a + w + 1, a + w]);
            }
        }
    }

    /// Flat caps at z = ±height/2, mapped planarly.
    fn caps(&mut self, radius: f32, height: f32, segments: u32) {
        for (cap, (z, n)) in [(-0.5 * height, Vec3::NEG_Z), (0.5 * height, Vec3::Z)]
            .into_iter()
            .enumerate()
        {
            self.chart = Chart::cell(cap as u32, 0, (2, 3));
            let centre = self.push((Vec3::new(0.0, 0.0, z), n, Vec2::splat(0.5)));
            let ring: Vec<u32> = (0..=segments)
                .map(|i| {
                    let phi = i as f32 / segments as f32 * TAU - PI;
                    let (c, s) = (phi.cos(), phi.sin());
                    self.push((
                        Vec3::new(c * radius, s * radius, z),
                        n,
                        Vec2::new(0.5 + 0.5 * c, 0.5 + 0.5 * s),
                    ))
                })
                .collect();
            for w in ring.windows(2) {
                if n.z > 0.0 {
                    self.mesh.indices.extend([centre, w[0], w[1]]);
                } else {
                    self.mesh.indices.extend([centre, w[1], w[0]]);
                }
            }
        }
    }
}

impl Mesh {
    /// Reads an OBJ file (all its objects, triangulated, one index per vertex).
    ///
    /// # Errors
    /// The file cannot be read or parsed, or has more than [`MAX_MESH_VERTICES`] vertices.
    pub fn load_obj(path: &Path) -> Result<Mesh> {
        let bytes = effectc_compiler::confine::read_file(path, MAX_OBJ_BYTES)
            .map_err(|e| Error::read(path, e))?;
        let mut reader = std::io::BufReader::new(bytes.as_slice());
        let options = tobj::LoadOptions {
            single_index: true,
            triangulate: true,
            ignore_points: true,
            ignore_lines: true,
        };
        let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| {
            // Materials are not used: the effect decides how the surface looks.
            Err(tobj::LoadError::OpenFileFailed)
        })
        .map_err(|e| Error::Mesh {
            mesh: path.display().to_string(),
            message: e.to_string(),
        })?;
        let mut mesh = Mesh::default();
        let (mut has_n, mut has_uv) = (true, true);
        for m in &models {
            let m = &m.mesh;
            has_n &= m.normals.len() == m.positions.len();
            has_uv &= m.texcoords.len() / 2 == m.positions.len() / 3;
        }
        for m in &models {
            let m = &m.mesh;
            let all = [&m.positions, &m.normals, &m.texcoords];
            if let Some(bad) = all.iter().flat_map(|v| v.iter()).find(|x| !x.is_finite()) {
                return Err(Error::Mesh {
                    mesh: path.display().to_string(),
                    message: format!("a vertex has the value {bad}; every value must be finite"),
                });
            }
            let base = mesh.positions.len() as u32;
            let count = m.positions.len() / 3;
            if mesh.positions.len() + count > MAX_MESH_VERTICES {
                return Err(Error::Mesh {
                    mesh: path.display().to_string(),
                    message: format!("more than {MAX_MESH_VERTICES} vertices (MAX_MESH_VERTICES)"),
                });
            }
            for p in m.positions.chunks_exact(3) {
                mesh.positions.push(Vec3::new(p[0], p[1], p[2]));
            }
            if has_n {
                let n = mesh.normals.get_or_insert_with(Vec::new);
                n.extend(
                    m.normals
                        .chunks_exact(3)
                        .map(|c| Vec3::new(c[0], c[1], c[2])),
                );
            }
            if has_uv {
                let t = mesh.texcoords.get_or_insert_with(Vec::new);
                t.extend(m.texcoords.chunks_exact(2).map(|c| Vec2::new(c[0], c[1])));
            }
            for &i in &m.indices {
                if i as usize >= count {
                    return Err(Error::Mesh {
                        mesh: path.display().to_string(),
                        message: format!("index {i} is past the {count} vertices"),
                    });
                }
                mesh.indices.push(base + i);
            }
        }
        if mesh.indices.is_empty() {
            return Err(Error::Mesh {
                mesh: path.display().to_string(),
                message: "no triangles".into(),
            });
        }
        Ok(mesh)
    }

    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Computes per-vertex normals as the area-weighted mean of the faces around each vertex.
    /// A vertex whose faces are all degenerate gets +z rather than a zero or NaN normal.
    /// Whether a triangle's indices are all vertices of the mesh.
    fn in_range(&self, t: &[u32]) -> bool {
        t.iter().all(|i| (*i as usize) < self.positions.len())
    }

    /// Checks what the public fields allow to be inconsistent: whole triangles, every index a
    /// vertex, and every attribute one value per vertex. Uploads and exports call it, so a mesh
    /// built by hand fails with a message instead of drawing garbage.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the first problem.
    pub fn validate(&self) -> Result<()> {
        let n = self.positions.len();
        let invalid = |message: String| Err(Error::Invalid { message });
        if !self.indices.len().is_multiple_of(3) {
            return invalid(format!(
                "a mesh has {} indices, not a whole number of triangles",
                self.indices.len()
            ));
        }
        if let Some((at, i)) = self
            .indices
            .iter()
            .enumerate()
            .find(|(_, i)| **i as usize >= n)
        {
            return invalid(format!("a mesh's index {at} is {i}, past its {n} vertices"));
        }
        let lengths = [
            ("normals", self.normals.as_ref().map(Vec::len)),
            ("texcoords", self.texcoords.as_ref().map(Vec::len)),
            ("texcoords1", self.texcoords1.as_ref().map(Vec::len)),
            ("tangents", self.tangents.as_ref().map(Vec::len)),
        ];
        for (name, len) in lengths {
            if let Some(len) = len.filter(|l| *l != n) {
                return invalid(format!("a mesh has {len} {name} for its {n} vertices"));
            }
        }
        Ok(())
    }

    /// The mesh with normals and tangents computed where it lacks them: what the GPU's
    /// streams and the reference's triangles are made from.
    pub fn completed(&self) -> Mesh {
        let mut mesh = self.clone();
        if mesh.normals.is_none() {
            mesh.compute_normals();
        }
        if mesh.tangents.is_none() {
            mesh.compute_tangents();
        }
        mesh
    }

    pub fn compute_normals(&mut self) {
        let mut n = vec![Vec3::ZERO; self.positions.len()];
        // A triangle with an index past the vertices is left out ([`Mesh::validate`] names it).
        for t in self.indices.chunks_exact(3).filter(|t| self.in_range(t)) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| self.positions[i as usize]);
            let face = (b - a).cross(c - a); // length = twice the area
            if face.is_finite() {
                for &i in t {
                    n[i as usize] += face;
                }
            }
        }
        self.normals = Some(n.into_iter().map(|v| v.normalize_or(Vec3::Z)).collect());
    }

    /// Computes tangents from the texture coordinates (Lengyel's method), orthogonalised
    /// against the normal, with the handedness in w. Needs normals and texture coordinates;
    /// does nothing without them.
    pub fn compute_tangents(&mut self) {
        let (Some(normals), Some(uvs)) = (&self.normals, &self.texcoords) else {
            return;
        };
        let n = self.positions.len();
        if normals.len() != n || uvs.len() != n {
            return;
        }
        let mut tan = vec![Vec3::ZERO; n];
        let mut bit = vec![Vec3::ZERO; n];
        for t in self.indices.chunks_exact(3).filter(|t| self.in_range(t)) {
            let [i0, i1, i2] = [t[0], t[1], t[2]].map(|i| i as usize);
            let (e1, e2) = (
                self.positions[i1] - self.positions[i0],
                self.positions[i2] - self.positions[i0],
            );
            let (d1, d2) = (uvs[i1] - uvs[i0], uvs[i2] - uvs[i0]);
            let det = d1.x * d2.y - d2.x * d1.y;
            if det.abs() < 1e-12 || !det.is_finite() {
                continue;
            }
            let r = 1.0 / det;
            let sdir = (e1 * d2.y - e2 * d1.y) * r;
            let tdir = (e2 * d1.x - e1 * d2.x) * r;
            for i in [i0, i1, i2] {
                tan[i] += sdir;
                bit[i] += tdir;
            }
        }
        let tangents = (0..self.positions.len())
            .map(|i| {
                let n = normals[i];
                let t = (tan[i] - n * n.dot(tan[i])).normalize_or(n.any_orthonormal_vector());
                let w = if n.cross(t).dot(bit[i]) < 0.0 {
                    -1.0
                } else {
                    1.0
                };
                t.extend(w)
            })
            .collect();
        self.tangents = Some(tangents);
    }

    /// Moves each triangle's texture coordinates by whole repeats so that the smallest is in
    /// [0, 1) (copying vertices shared with triangles that move differently). Under `Repeat`
    /// the texels are the same, and the derivatives too, but the values the rasterizer
    /// interpolates stay small: at 10⁴ repeats an f32 coordinate has only about 10 bits left
    /// for the position inside a repeat, and the texture visibly snaps to a coarse lattice.
    /// It fixes nothing within a triangle that itself spans many repeats: subdivide first.
    pub fn reduce_texcoords(&mut self) {
        let Some(mut uvs) = self.texcoords.take() else {
            return;
        };
        let mut copies: std::collections::HashMap<(u32, i64, i64), u32> = Default::default();
        let mut indices = std::mem::take(&mut self.indices);
        for t in indices.chunks_exact_mut(3) {
            let lo = t
                .iter()
                .fold(Vec2::splat(f32::MAX), |m, &i| m.min(uvs[i as usize]));
            if !lo.is_finite() {
                continue;
            }
            let shift = lo.floor();
            if shift == Vec2::ZERO {
                continue;
            }
            let key = |i: u32| (i, shift.x as i64, shift.y as i64);
            for k in t.iter_mut() {
                let i = *k;
                *k = match copies.get(&key(i)) {
                    Some(&c) => c,
                    None => {
                        let uv = uvs[i as usize] - shift;
                        let c = self.duplicate_vertex(i, &mut uvs, uv);
                        copies.insert(key(i), c);
                        c
                    }
                };
            }
        }
        self.indices = indices;
        self.texcoords = Some(uvs);
    }

    /// Appends a copy of vertex `i` with texture coordinate `uv`; returns its index.
    fn duplicate_vertex(&mut self, i: u32, uvs: &mut Vec<Vec2>, uv: Vec2) -> u32 {
        let i = i as usize;
        self.positions.push(self.positions[i]);
        if let Some(n) = &mut self.normals {
            let v = n[i];
            n.push(v);
        }
        if let Some(t) = &mut self.tangents {
            let v = t[i];
            t.push(v);
        }
        if let Some(t) = &mut self.texcoords1 {
            let v = t[i];
            t.push(v);
        }
        uvs.push(uv);
        (self.positions.len() - 1) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The light-map layout of every built-in shape lies in [0, 1]², and no two triangles of a
    /// cube (or of a cylinder's sides and caps) share a point of it.
    #[test]
    fn built_in_shapes_lay_their_faces_apart_in_the_light_map() {
        let shapes = [
            MeshSource::Cube { size: 1.0 },
            MeshSource::Plane {
                size: 2.0,
                repeat: 4.0,
                segments: 2,
            },
            MeshSource::Cylinder {
                radius: 1.0,
                height: 2.0,
                segments: 8,
                caps: true,
            },
            MeshSource::Barrel {
                radius: 1.0,
                height: 2.0,
            },
        ];
        for shape in shapes {
            let mesh = shape.build(Path::new("."));
            assert!(mesh.is_ok(), "{shape:?} builds");
            let Ok(mesh) = mesh else { continue };
            assert!(
                mesh.texcoords1.is_some(),
                "{shape:?} has a light-map layout"
            );
            let Some(layout) = &mesh.texcoords1 else {
                continue;
            };
            assert_eq!(layout.len(), mesh.positions.len());
            assert!(
                layout
                    .iter()
                    .all(|p| (0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y)),
                "{shape:?}"
            );
            // No point of the layout lies strictly inside two triangles.
            let tris: Vec<[Vec2; 3]> = mesh
                .indices
                .chunks_exact(3)
                .map(|t| [0, 1, 2].map(|k| layout[t[k] as usize]))
                .collect();
            let inside = |t: &[Vec2; 3], p: Vec2| {
                let side = |a: Vec2, b: Vec2| (b - a).perp_dot(p - a);
                let s = [side(t[0], t[1]), side(t[1], t[2]), side(t[2], t[0])];
                s.iter().all(|v| *v > 1e-6) || s.iter().all(|v| *v < -1e-6)
            };
            let n = 128;
            for y in 0..n {
                for x in 0..n {
                    let p = Vec2::new((x as f32 + 0.5) / n as f32, (y as f32 + 0.5) / n as f32);
                    let covering = tris.iter().filter(|t| inside(t, p)).count();
                    assert!(covering <= 1, "{shape:?}: {covering} triangles at {p}");
                }
            }
        }
    }
}
