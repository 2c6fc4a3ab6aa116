//! Rendered textures and the passes that draw them: a dynamic environment map
//! ([`Rendered::CubeFrom`]) is a cube texture whose six faces are drawn from an object's
//! centre, with the sky box and the scene's other objects, before the objects that sample it; a
//! view ([`Rendered::View`]) is a 2D texture drawn by a camera of its own; a shadow map
//! ([`Rendered::DepthFrom`]) the depth seen from a light; a light map ([`Rendered::LightMap`])
//! an object's lighting baked in its light-map layout.
//!
//! Only what the frame calls for is drawn: a map no visible object samples (an object outside
//! the camera's view, or seen only in maps that are themselves not drawn) gets no pass; a map
//! whose inputs did not change since it was last drawn is kept, not drawn again. Passes run in
//! the order of their dependencies (a map before the maps and the frame that show an object
//! sampling it); maps that see each other form a cycle, drawn `depth + 1` times in turn.
//!
//! Consumes the loaded draws; produces the rendered textures' contents each frame, and says
//! which passes it drew.

use std::collections::BTreeSet;
use std::sync::Arc;

use glam::{DVec3, Mat4, Vec3, Vec4};

use super::file::{Camera, Rendered};
use crate::Gpu;
use crate::error::Result;
use crate::render::{
    self, BakeDraw, DepthDraw, DepthPipeline, Draw, LightBaker, Lighting, MipGenerator,
};
use crate::texture::Texture;
use crate::uniforms;

/// A rendered texture on the GPU: the texture the objects sample, a view of each face to draw
/// into, and a depth buffer of the face size.
pub struct RenderTarget {
    pub source: Rendered,
    pub texture: Arc<Texture>,
    faces: Vec<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

impl RenderTarget {
    /// Makes the texture of a rendered source: an RGBA8 cube map of `size`² faces or a 2D texture,
    /// with a full mip chain (made after each pass), or a shadow map.
    ///
    /// # Errors
    /// wgpu rejected the texture (too large for the device).
    pub fn new(gpu: &Gpu, source: &Rendered) -> Result<RenderTarget> {
        let (width, height, layers) = match source {
            Rendered::CubeFrom { size, .. } => (*size, *size, 6),
            Rendered::View { size, .. } => (size.0, size.1, 1),
            Rendered::LightMap { size, .. } => (*size, *size, 1),
            Rendered::DepthFrom { size, .. } => {
                return RenderTarget::shadow_map(gpu, source, *size);
            }
        };
        let kind = if layers == 6 {
            effectc_compiler::effect::TextureKind::Cube
        } else {
            effectc_compiler::effect::TextureKind::Tex2D
        };
        let label = source_label(source);
        gpu.scoped(&label, "a rendered texture", || {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(&label),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: layers,
                },
                mip_level_count: render::mip_levels(width, height),
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                // GL_RGBA8, as a GL program's render target: what is drawn is stored.
                format: wgpu::TextureFormat::Rgba8Unorm,
                // COPY_SRC: `effectc web` reads rendered textures back into its draw plan.
                usage: wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let faces = (0..layers)
                .map(|layer| {
                    texture.create_view(&wgpu::TextureViewDescriptor {
                        dimension: Some(wgpu::TextureViewDimension::D2),
                        base_array_layer: layer,
                        array_layer_count: Some(1),
                        mip_level_count: Some(1),
                        ..Default::default()
                    })
                })
                .collect();
            let view = texture.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(if layers == 6 {
                    wgpu::TextureViewDimension::Cube
                } else {
                    wgpu::TextureViewDimension::D2
                }),
                ..Default::default()
            });
            let depth = gpu
                .device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(&label),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Depth32Float,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&Default::default());
            RenderTarget {
                source: source.clone(),
                texture: Arc::new(Texture {
                    kind,
                    width,
                    height,
                    mip_levels: render::mip_levels(width, height),
                    // A chain adds a third of the base level.
                    bytes: width as usize * height as usize * 4 * layers as usize * 4 / 3,
                    texture,
                    view,
                }),
                faces,
                depth,
            }
        })
    }

    /// A shadow map: a depth texture of `size`², drawn into as the depth attachment and sampled
    /// with a comparison sampler.
    fn shadow_map(gpu: &Gpu, source: &Rendered, size: u32) -> Result<RenderTarget> {
        gpu.scoped("shadow map", "a rendered texture", || {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("shadow map"),
                size: wgpu::Extent3d {
                    width: size,
                    height: size,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: render::SHADOW_FORMAT,
                // COPY_SRC: `effectc web` reads rendered textures back into its draw plan.
                usage: wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = texture.create_view(&Default::default());
            let depth = texture.create_view(&Default::default());
            RenderTarget {
                source: source.clone(),
                texture: Arc::new(Texture {
                    kind: effectc_compiler::effect::TextureKind::Depth2D,
                    width: size,
                    height: size,
                    mip_levels: 1,
                    bytes: size as usize * size as usize * 4,
                    texture,
                    view,
                }),
                faces: Vec::new(),
                depth,
            }
        })
    }

    /// `ball cube map 6 × 256²`, `view 320×240`, `shadow map 1024²`.
    pub fn describe(&self) -> String {
        match &self.source {
            Rendered::CubeFrom { object, size, .. } => format!("{object} cube map 6 × {size}²"),
            Rendered::View { size, .. } => format!("view {}×{}", size.0, size.1),
            Rendered::DepthFrom { size, .. } => format!("shadow map {size}²"),
            Rendered::LightMap { object, size, .. } => format!("{object} light map {size}²"),
        }
    }
}

fn source_label(source: &Rendered) -> String {
    match source {
        Rendered::CubeFrom { object, .. } => format!("{object} cube map"),
        Rendered::View { .. } => "view".into(),
        Rendered::DepthFrom { .. } => "shadow map".into(),
        Rendered::LightMap { object, .. } => format!("{object} light map"),
    }
}

/// One rendered texture's pass: its target, where it is seen from, and the scene's objects
/// drawn into it (with pipelines for its faces).
pub struct Pass {
    pub target: RenderTarget,
    /// The object a cube map is rendered from (its index among the scene's draws).
    pub from: Option<usize>,
    /// The passes whose textures the draws here sample.
    pub reads: BTreeSet<usize>,
    pub draws: Vec<Draw>,
    /// A shadow map's casters, drawn depth-only, and its pipeline.
    pub casters: Vec<DepthDraw>,
    pub depth_pipeline: Option<Arc<DepthPipeline>>,
    /// A light map's object and the bake pipelines.
    pub baked: Option<(BakeDraw, Arc<LightBaker>)>,
    /// A shadow map's camera, at its light (a view keeps its own in its source).
    pub camera: Option<Camera>,
    /// What makes a cube map's or a view's mip chain after it is drawn.
    pub mips: Option<Arc<MipGenerator>>,
    /// The inputs it was last drawn with; `None` before it is first drawn.
    drawn_with: Option<Vec<u8>>,
}

impl Pass {
    pub fn new(
        target: RenderTarget,
        from: Option<usize>,
        reads: BTreeSet<usize>,
        draws: Vec<Draw>,
    ) -> Pass {
        Pass {
            target,
            from,
            reads,
            draws,
            casters: Vec::new(),
            depth_pipeline: None,
            baked: None,
            camera: None,
            mips: None,
            drawn_with: None,
        }
    }

    /// A shadow map's pass: its casters, drawn depth-only from `camera`.
    pub fn shadow(
        target: RenderTarget,
        camera: Camera,
        casters: Vec<DepthDraw>,
        pipeline: Arc<DepthPipeline>,
    ) -> Pass {
        Pass {
            casters,
            depth_pipeline: Some(pipeline),
            camera: Some(camera),
            ..Pass::new(target, None, BTreeSet::new(), Vec::new())
        }
    }

    /// A light map's pass: `draw`'s object baked by `baker`.
    pub fn light_map(target: RenderTarget, draw: BakeDraw, baker: Arc<LightBaker>) -> Pass {
        Pass {
            baked: Some((draw, baker)),
            ..Pass::new(target, None, BTreeSet::new(), Vec::new())
        }
    }

    /// Whether its draws run pipelines of the runtime's own (a shadow map's, a light map's),
    /// which sample no texture.
    pub fn samples_nothing(&self) -> bool {
        self.depth_pipeline.is_some() || self.baked.is_some()
    }

    /// Moves the `k`th object it shows (or casts, or bakes) to `model_to_world`.
    pub fn set_model(&mut self, k: usize, model_to_world: Mat4) {
        if let Some((b, _)) = &mut self.baked {
            b.model_to_world = model_to_world;
        } else if let Some(d) = self.draws.get_mut(k) {
            d.model_to_world = model_to_world;
        } else if let Some(c) = self.casters.get_mut(k) {
            c.model_to_world = model_to_world;
        }
    }

    /// Forgets what it was last drawn with, so the next frame that needs it draws it again.
    pub fn forget(&mut self) {
        self.drawn_with = None;
    }

    /// A shadow map's light and the world-to-clip of its view, as effects read it (WebGPU's
    /// depth range, not flipped).
    pub fn light_view(&self) -> Option<(u32, Mat4)> {
        let Rendered::DepthFrom { light, .. } = self.target.source else {
            return None;
        };
        let c = self.camera?;
        Some((light, c.view_to_clip(1.0) * c.world_to_view()))
    }

    fn depth(&self) -> u32 {
        match self.target.source {
            Rendered::CubeFrom { depth, .. } => depth,
            Rendered::View { .. } | Rendered::DepthFrom { .. } | Rendered::LightMap { .. } => 0,
        }
    }

    /// A view's world to clip, for which objects it sees; `None` for a cube map, which sees
    /// every direction.
    pub fn world_to_clip(&self) -> Option<Mat4> {
        match &self.target.source {
            Rendered::CubeFrom { .. } | Rendered::LightMap { .. } => None,
            Rendered::View { camera, size } => {
                Some(camera.view_to_clip(size.0 as f32 / size.1 as f32) * camera.world_to_view())
            }
            Rendered::DepthFrom { .. } => self.light_view().map(|(_, m)| m),
        }
    }
}

/// A world-space bounding sphere: (centre, radius).
pub type Sphere = (Vec3, f32);

/// Whether a sphere is at least partly inside the frustum of `world_to_clip` (WebGPU's depth
/// range), by the six planes read off the matrix (Gribb and Hartmann).
pub fn in_view(world_to_clip: Mat4, (centre, radius): Sphere) -> bool {
    let m = world_to_clip.transpose();
    let (r0, r1, r2, r3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    let planes = [r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2];
    let p = centre.extend(1.0);
    planes.iter().all(|plane: &Vec4| {
        let n = plane.truncate().length();
        n == 0.0 || plane.dot(p) >= -radius * n
    })
}

/// The passes a frame needs: those whose maps a visible draw samples, and then those whose maps
/// an object drawn in a needed pass samples (a cube map sees every direction). `samples[i]` are
/// the passes draw `i` of the frame samples; `visible[i]` whether it is in the camera's view;
/// `pass_draws[p]` the frame draws pass `p` draws.
pub fn needed(
    samples: &[BTreeSet<usize>],
    visible: &[bool],
    pass_draws: &[Vec<usize>],
) -> BTreeSet<usize> {
    let mut needed: BTreeSet<usize> = samples
        .iter()
        .zip(visible)
        .filter(|(_, v)| **v)
        .flat_map(|(s, _)| s.iter().copied())
        .collect();
    loop {
        let more: BTreeSet<usize> = needed
            .iter()
            .flat_map(|p| pass_draws.get(*p).into_iter().flatten())
            .flat_map(|d| samples.get(*d).into_iter().flatten().copied())
            .filter(|p| !needed.contains(p))
            .collect();
        if more.is_empty() {
            return needed;
        }
        needed.extend(more);
    }
}

/// The order to draw the passes in: each after the passes it reads, where it can be (Kahn's
/// algorithm over `reads`); passes on a cycle follow, in their order, and are the ones
/// [`render`] draws in bounces.
pub fn order(reads: &[BTreeSet<usize>], of: &BTreeSet<usize>) -> (Vec<usize>, BTreeSet<usize>) {
    let mut done: Vec<usize> = Vec::new();
    let mut left: Vec<usize> = of.iter().copied().collect();
    loop {
        let ready: Vec<usize> = left
            .iter()
            .copied()
            .filter(|p| {
                reads[*p]
                    .iter()
                    .all(|r| !of.contains(r) || done.contains(r) || r == p)
            })
            .collect();
        if ready.is_empty() {
            break;
        }
        left.retain(|p| !ready.contains(p));
        done.extend(ready);
    }
    let cyclic: BTreeSet<usize> = left.iter().copied().collect();
    done.extend(left);
    (done, cyclic)
}

/// The camera of cube face `face` (GL's order +X −X +Y −Y +Z −Z) at `centre`: world to view,
/// such that view direction (x, y) on the face is its (s, t) as [`crate::cube::face_coords`]
/// reads it, row t = 0 first. The view is mirrored (GL's cube faces are left-handed).
pub fn face_view(face: usize, centre: Vec3) -> Mat4 {
    let f = crate::cube::face_direction(face, 0.5, 0.5).normalize();
    let right = (crate::cube::face_direction(face, 1.0, 0.5) - f).normalize();
    // WebGPU's first row is at the top of the view (y = +1); t = 0 is the face's first row.
    let up = (crate::cube::face_direction(face, 0.5, 0.0) - f).normalize();
    let c = centre.as_dvec3();
    let row = |v: DVec3| v.as_vec3();
    let (r, u, b) = (row(right), row(up), row(-f));
    Mat4::from_cols(
        Vec4::new(r.x, u.x, b.x, 0.0),
        Vec4::new(r.y, u.y, b.y, 0.0),
        Vec4::new(r.z, u.z, b.z, 0.0),
        Vec4::new(
            -right.dot(c) as f32,
            -up.dot(c) as f32,
            f.dot(c) as f32,
            1.0,
        ),
    )
}

/// What a pass was drawn with: the frame state that reaches its draws (lights, the clear
/// colour, the time where an effect reads it), its centre and each draw's transform, material
/// and uniform values.
fn inputs(pass: &Pass, centre: Option<Vec3>, state: &uniforms::Frame, clear: [f64; 4]) -> Vec<u8> {
    let mut out = Vec::new();
    let put = |out: &mut Vec<u8>, v: &[f32]| out.extend(v.iter().flat_map(|x| x.to_le_bytes()));
    for (p, c) in &state.lights {
        put(&mut out, &p.to_array());
        put(&mut out, &c.to_array());
    }
    let reads_time = pass.draws.iter().any(|d| {
        d.effect()
            .bundle
            .uniform_block
            .iter()
            .flat_map(|b| &b.members)
            .any(|m| m.semantic == Some(effectc_compiler::effect::UniformSemantic::Time))
    });
    if reads_time {
        put(&mut out, &[state.time]);
    }
    put(&mut out, &clear.map(|c| c as f32));
    if let Some(c) = centre {
        put(&mut out, &c.to_array());
    }
    for c in &pass.casters {
        put(&mut out, &c.model_to_world.to_cols_array());
    }
    if let Some((b, _)) = &pass.baked {
        put(&mut out, &b.model_to_world.to_cols_array());
    }
    for d in &pass.draws {
        put(&mut out, &d.model_to_world.to_cols_array());
        let m = &d.material;
        for c in [m.ambient, m.diffuse, m.specular, m.emission] {
            put(&mut out, &[c.0, c.1, c.2, c.3]);
        }
        put(&mut out, &[m.shininess]);
        out.extend_from_slice(d.uniforms.bytes());
    }
    out
}

/// Draws the passes of `needed` that the frame calls for, in order; a pass on a cycle is
/// drawn once per bounce (its `depth + 1` times), each bounce seeing the others' maps of the
/// bounce before. A pass whose inputs (and whose maps it reads) are unchanged since it was last
/// drawn is kept. Returns the passes drawn, in the order drawn (a bounce counts once per pass).
///
/// # Errors
/// wgpu reported an error, or the device was lost.
pub fn render(
    gpu: &Gpu,
    passes: &mut [Pass],
    needed: &BTreeSet<usize>,
    centres: &[Vec3],
    state: &uniforms::Frame,
    clear: [f64; 4],
    near_far: (f32, f32),
) -> Result<Vec<usize>> {
    let reads: Vec<BTreeSet<usize>> = passes.iter().map(|p| p.reads.clone()).collect();
    let (order, cyclic) = order(&reads, needed);
    let mut drawn: Vec<usize> = Vec::new();
    let mut changed: BTreeSet<usize> = BTreeSet::new();
    let stale = |p: usize, passes: &[Pass], changed: &BTreeSet<usize>| {
        let pass = &passes[p];
        let now = inputs(pass, pass.from.map(|f| centres[f]), state, clear);
        (
            pass.drawn_with.as_ref() != Some(&now)
                || pass.reads.iter().any(|r| changed.contains(r)),
            now,
        )
    };
    // Passes off any cycle: once, in order.
    for &p in order.iter().filter(|p| !cyclic.contains(p)) {
        if stale(p, passes, &changed).0 {
            draw(gpu, &mut passes[p], centres, state, clear, near_far)?;
            // Read after drawing: the uniform values are the ones just written.
            passes[p].drawn_with = Some(stale(p, passes, &BTreeSet::new()).1);
            changed.insert(p);
            drawn.push(p);
        }
    }
    // A cycle: all of it again when any of it is stale, from cleared maps.
    let cycle: Vec<usize> = order
        .iter()
        .copied()
        .filter(|p| cyclic.contains(p))
        .collect();
    let any_stale = cycle.iter().any(|p| stale(*p, passes, &changed).0);
    if any_stale {
        for &p in &cycle {
            clear_faces(gpu, &passes[p], clear, state)?;
        }
        let bounces = cycle.iter().map(|p| passes[*p].depth()).max().unwrap_or(0);
        for bounce in 0..=bounces {
            for &p in &cycle {
                if passes[p].depth() >= bounce {
                    draw(gpu, &mut passes[p], centres, state, clear, near_far)?;
                    drawn.push(p);
                }
            }
        }
        for &p in &cycle {
            passes[p].drawn_with = Some(stale(p, passes, &BTreeSet::new()).1);
        }
    }
    Ok(drawn)
}

/// A pass's faces: a cube map's six, each from its centre with a 90° square view; a view's
/// one, by its camera.
fn draw(
    gpu: &Gpu,
    pass: &mut Pass,
    centres: &[Vec3],
    state: &uniforms::Frame,
    clear: [f64; 4],
    (near, far): (f32, f32),
) -> Result<()> {
    if let (Some(pipeline), Some((_, world_to_clip))) = (&pass.depth_pipeline, pass.light_view()) {
        // Upside down as GL's rows run, as a view is: the map's first row is its bottom.
        let flipped = Mat4::from_scale(Vec3::new(1.0, -1.0, 1.0)) * world_to_clip;
        return pipeline.render(gpu, &pass.target.depth, &pass.casters, flipped);
    }
    if let (Some((draw, baker)), Rendered::LightMap { size, ambient, .. }) =
        (&pass.baked, &pass.target.source)
    {
        let lighting = Lighting {
            ambient: Vec3::from(*ambient),
            lights: state.lights,
        };
        baker.render(gpu, &pass.target.faces[0], *size, draw, &lighting)?;
        if let Some(mips) = &pass.mips {
            mips.generate(gpu, &pass.target.texture.texture)?;
        }
        return Ok(());
    }
    let views: Vec<(Mat4, Mat4, Vec3, (u32, u32))> = match &pass.target.source {
        Rendered::CubeFrom { size, .. } => {
            let centre = pass.from.map_or(Vec3::ZERO, |f| centres[f]);
            let proj = Mat4::perspective_rh(std::f32::consts::FRAC_PI_2, 1.0, near, far);
            (0..6)
                .map(|face| (face_view(face, centre), proj, centre, (*size, *size)))
                .collect()
        }
        // Drawn upside down, as GL's framebuffer rows run: the texture's first row is the
        // bottom of the view, where a 2D image's is (v = 0 at the bottom).
        Rendered::View { camera, size } => vec![(
            camera.world_to_view(),
            Mat4::from_scale(Vec3::new(1.0, -1.0, 1.0))
                * camera.view_to_clip(size.0 as f32 / size.1 as f32),
            camera.position.into(),
            *size,
        )],
        Rendered::DepthFrom { .. } | Rendered::LightMap { .. } => Vec::new(),
    };
    for (face, (world_to_view, view_to_clip, eye, size)) in views.into_iter().enumerate() {
        let mut face_state = *state;
        face_state.world_to_view = world_to_view;
        face_state.view_to_clip = view_to_clip;
        face_state.camera_position = eye;
        face_state.viewport = (size.0 as f32, size.1 as f32);
        render::render_into(
            gpu,
            &pass.target.faces[face],
            &pass.target.depth,
            clear,
            &mut pass.draws,
            &face_state,
        )?;
    }
    if let Some(mips) = &pass.mips {
        mips.generate(gpu, &pass.target.texture.texture)?;
    }
    Ok(())
}

/// Clears a map's faces to the clear colour (a cycle's maps before their first bounce).
fn clear_faces(gpu: &Gpu, pass: &Pass, clear: [f64; 4], state: &uniforms::Frame) -> Result<()> {
    for face in &pass.target.faces {
        render::render_into(gpu, face, &pass.target.depth, clear, &mut [], state)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_views_see_what_face_coords_reads() {
        for face in 0..6 {
            let view = face_view(face, Vec3::new(1.0, 2.0, 3.0));
            let proj = Mat4::perspective_rh(std::f32::consts::FRAC_PI_2, 1.0, 0.1, 100.0);
            for (s, t) in [(0.25, 0.25), (0.8, 0.3), (0.5, 0.9)] {
                let d = crate::cube::face_direction(face, s, t).as_vec3();
                let clip = proj * view * (Vec3::new(1.0, 2.0, 3.0) + d * 5.0).extend(1.0);
                let ndc = clip.truncate() / clip.w;
                let (x, y) = (ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
                assert!(
                    (x - s as f32).abs() < 1e-4 && (y - t as f32).abs() < 1e-4,
                    "face {face}: ({s}, {t}) lands at ({x}, {y})"
                );
            }
        }
    }

    #[test]
    fn an_orbit_turns_about_its_centre_and_a_spin_about_the_origin() {
        let text = r#"(name: "o", mesh: Cube(size: 1.0), effect: "e.ron",
            transform: (translation: (2.0, 0.0, 0.0)),
            motion: Some(Orbit(centre: (1.0, 0.0, 0.0), axis: (0.0, 1.0, 0.0), period: 4.0)))"#;
        let parsed: Result<super::super::Object, _> = ron::from_str(text);
        assert!(parsed.is_ok(), "{parsed:?}");
        let Ok(mut o) = parsed else { return };
        let at = |o: &super::super::Object, t: f32| o.model_at(t).transform_point3(Vec3::ZERO);
        // A quarter turn about +y takes (1, 0, 0) from the centre to (0, 0, −1).
        assert!(
            (at(&o, 1.0) - Vec3::new(1.0, 0.0, -1.0)).length() < 1e-5,
            "{}",
            at(&o, 1.0)
        );
        assert!((at(&o, 4.0) - Vec3::new(2.0, 0.0, 0.0)).length() < 1e-5);
        o.motion = Some(super::super::Motion::Spin {
            axis: (0.0, 1.0, 0.0),
            period: 4.0,
        });
        // A spin keeps the origin where it is and turns the object.
        assert!((at(&o, 1.0) - Vec3::new(2.0, 0.0, 0.0)).length() < 1e-5);
        let x = o.model_at(1.0).transform_vector3(Vec3::X);
        assert!((x - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-5, "{x}");
    }

    #[test]
    fn passes_are_ordered_by_what_they_read_and_cycles_found() {
        // 0 reads 1, 1 reads nothing, 2 and 3 read each other.
        let reads = vec![
            BTreeSet::from([1]),
            BTreeSet::new(),
            BTreeSet::from([3]),
            BTreeSet::from([2]),
        ];
        let (order, cyclic) = order(&reads, &BTreeSet::from([0, 1, 2, 3]));
        assert_eq!(order, [1, 0, 2, 3]);
        assert_eq!(cyclic, BTreeSet::from([2, 3]));
    }

    #[test]
    fn only_maps_a_visible_draw_reaches_are_needed() {
        // Draw 0 (visible) samples pass 0, whose map shows draw 1, which samples pass 1; draw 2
        // is out of view and samples pass 2.
        let samples = vec![
            BTreeSet::from([0]),
            BTreeSet::from([1]),
            BTreeSet::from([2]),
        ];
        let visible = [true, false, false];
        let pass_draws = vec![vec![1], vec![0], vec![0, 1]];
        assert_eq!(
            needed(&samples, &visible, &pass_draws),
            BTreeSet::from([0, 1])
        );
    }
}
