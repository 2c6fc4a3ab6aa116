//! A scene drawn through OpenGL: its objects read and compiled, their textures uploaded, its
//! rendered textures drawn first (as a GL program draws its render targets), then the frame.
//!
//! Consumes a scene file; produces its frame read back with `glReadPixels`. The rendered
//! textures follow the scene format's rules, each drawn the way a GL program draws it: a
//! dynamic cube map's six faces from its object's centre (90° square views, GL's face
//! orientations: row 0 of a face is its t = 0), a view from its camera, a shadow map's depth
//! from its light (every object but a sky box, depth only, both faces), a light map's ambient
//! and diffuse light baked in its object's light-map layout and dilated into the gutters.
//! Maps that see each other (a cycle) are drawn from cleared maps, `depth + 1` times in turn.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use effectc_compiler::confine::{Access, Folder};
use effectc_compiler::effect::ViewMode;
use effectc_runtime::Effect;
use effectc_runtime::mesh::vertex_streams;
use effectc_runtime::scene::{self, Object as SceneObject, Rendered, SceneFile, TextureSource};
use effectc_runtime::texture::Texels;
use effectc_runtime::uniforms::{self, Uniforms};
use glam::{Mat4, Vec3};
use glow::HasContext;

use crate::context::Context;
use crate::draw::{self, Bound, Object, check};
use crate::error::{Error, Result};
use crate::target::{Framebuffer, Holds, RenderTexture};

/// How a scene is drawn; `None` fields take the scene file's values.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub msaa: Option<u32>,
    /// Lets the scene and its effects read files outside their root folders.
    pub allow_outside: bool,
}

/// A frame OpenGL drew, and which OpenGL drew it.
#[derive(Clone, Debug)]
pub struct Drawn {
    /// RGBA8, top row first (as the runtime's frames).
    pub frame: effectc_runtime::Frame,
    /// `GL_RENDERER`, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub renderer: String,
    /// `GL_VERSION`, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
    pub version: String,
}

/// Draws the scene file at `path` through OpenGL.
///
/// # Errors
/// No GL context ([`Error::NoContext`]); the scene, an effect, a mesh or a texture fails to
/// load as it would in the runtime; an effect has a stage that is not GLSL; OpenGL refuses a
/// stage.
pub fn render(path: &Path, options: &Options) -> Result<Drawn> {
    let file = SceneFile::read(path)?;
    render_file(&file, path, options)
}

/// Where a unit's texture comes from.
enum Source {
    /// Loaded texels, and whether the unit's binding has a mip chain.
    Loaded(Texels, bool),
    /// The rendered texture of pass `n`.
    Pass(usize),
}

/// A rendered texture's pass: what it is and which objects it draws.
struct Pass {
    source: Rendered,
    /// The objects drawn into it (for a shadow map its casters, for a light map its object).
    shows: Vec<usize>,
    /// The passes the objects it draws sample.
    reads: BTreeSet<usize>,
}

/// As [`render`], for a scene already parsed; `path` locates its relative files.
///
/// # Errors
/// As [`render`].
pub fn render_file(file: &SceneFile, path: &Path, options: &Options) -> Result<Drawn> {
    let access = Access::allowing_outside(options.allow_outside);
    let folder = Folder::of_file(path, &access);
    let width = options.width.unwrap_or(file.output.width);
    let height = options.height.unwrap_or(file.output.height);
    let msaa = options.msaa.unwrap_or(file.output.msaa);

    // Everything that can fail on input is read before GL is touched.
    let scene_objects = scene::objects_of(file);
    let mut objects = Vec::new();
    let mut sources: Vec<BTreeMap<u32, Source>> = Vec::new();
    let mut rendered: Vec<Rendered> = Vec::new();
    for o in &scene_objects {
        let (object, units) =
            prepare(o, &folder, &access, &mut rendered).map_err(|e| in_object(e, &o.name))?;
        objects.push(object);
        sources.push(units);
    }
    let passes = plan(&rendered, &scene_objects, &objects, &sources)?;

    let ctx = Context::new()?;
    let gl = &ctx.gl;
    let mut programs = Vec::new();
    for o in &objects {
        programs.push(crate::program::link(gl, &o.effect.bundle.name, &o.sources)?);
    }
    // SAFETY: a plain enable on the current context.
    unsafe {
        // WebGPU filters across cube faces; GL does only when asked.
        gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
    }
    let mut targets = Vec::new();
    for p in &passes {
        targets.push(render_texture(gl, &p.source)?);
    }
    // Each object's loaded textures, uploaded once, and its units bound to them or to maps.
    let mut bound: Vec<Vec<Bound>> = Vec::new();
    for units in &sources {
        let mut these = Vec::new();
        for (unit, source) in units {
            these.push(match source {
                Source::Loaded(texels, mips) => {
                    // SAFETY: GL calls on the current context.
                    let texture = unsafe {
                        gl.active_texture(glow::TEXTURE0 + unit);
                        draw::upload(gl, texels, *mips)?
                    };
                    Bound {
                        unit: *unit,
                        texture,
                        target: draw::target_of(texels.kind),
                        mips: *mips && !texels.kind.is_depth(),
                    }
                }
                Source::Pass(p) => Bound {
                    unit: *unit,
                    texture: targets[*p].texture,
                    target: targets[*p].target,
                    mips: targets[*p].holds == Holds::Colour,
                },
            });
        }
        bound.push(these);
    }

    let mut frame_state = scene::frame_state_of(file, width, height);
    for p in &passes {
        if let (Rendered::DepthFrom { light, .. }, Some(camera)) =
            (&p.source, p.source.camera(&file.lights))
            && let Some(slot) = frame_state.light_world_to_clip.get_mut(*light as usize)
        {
            *slot = camera.view_to_clip(1.0) * camera.world_to_view();
        }
    }
    let drawing = Drawing {
        ctx: &ctx,
        objects: &objects,
        programs: &programs,
        bound: &bound,
        clear: file.clear,
        near_far: (file.camera.near, file.camera.far),
    };
    drawing.passes(&passes, &targets, &frame_state, &file.lights)?;

    let frame = Framebuffer::new(gl, width, height, msaa, file.output.srgb)?;
    frame.bind(gl);
    drawing.clear();
    for (i, o) in objects.iter().enumerate() {
        // GL_FRAMEBUFFER_SRGB as the effect switches it (else the scene's).
        frame.encode(
            gl,
            o.effect
                .bundle
                .render
                .framebuffer_srgb
                .encodes(file.output.srgb),
        );
        draw::draw(&ctx, o, programs[i], &frame_state, &bound[i])
            .map_err(|e| in_object(e, &o.name))?;
    }
    frame.encode(gl, file.output.srgb);
    check(gl, "after the draws")?;
    let frame = frame.read(gl)?;
    Ok(Drawn {
        frame,
        renderer: ctx.renderer.clone(),
        version: ctx.version.clone(),
    })
}

fn in_object(e: Error, object: &str) -> Error {
    match e {
        Error::Runtime(e) => Error::Runtime(e.in_object(object)),
        e => e,
    }
}

/// Reads one object: its effect compiled for its reflection, its GLSL, mesh, uniform values and
/// units (a rendered texture named in `rendered`, in order of first use).
fn prepare(
    o: &SceneObject,
    folder: &Folder,
    access: &Access,
    rendered: &mut Vec<Rendered>,
) -> Result<(Object, BTreeMap<u32, Source>)> {
    scene::confine_object(folder, o)?;
    let effect_path = folder.dir.join(&o.effect);
    if effectc_runtime::effect::is_bundle(&effect_path) {
        return Err(Error::Unsupported {
            object: o.name.clone(),
            what: "a compiled bundle (its GLSL is not in it)".into(),
        });
    }
    let options = effectc_compiler::Options {
        features: o.variant_features(&folder.dir),
        access: access.clone(),
        ..Default::default()
    };
    let effect = Effect::open_with_options(&effect_path, &options)?;
    let sources = crate::program::sources(&effect_path, &effect.bundle.features, &o.name)?;

    let mut units = BTreeMap::new();
    for (unit, source) in &o.textures {
        let binding = effect.bundle.textures.iter().find(|t| t.unit == *unit);
        if let TextureSource::Rendered(r) = source.undeclared() {
            let index = match rendered.iter().position(|x| x == r) {
                Some(i) => i,
                None => {
                    rendered.push(r.clone());
                    rendered.len() - 1
                }
            };
            units.insert(*unit, Source::Pass(index));
            continue;
        }
        let mips = binding.is_none_or(|t| t.mipmaps);
        // The effect's space for the unit; the scene's `Srgb`/`Stored` overrides it.
        let srgb = binding.is_some_and(|t| t.srgb);
        units.insert(
            *unit,
            Source::Loaded(source.load_in(&folder.dir, srgb)?, mips),
        );
    }
    let name = effect.name().to_string();
    let mut uniforms = Uniforms::new(&name, effect.bundle.uniform_block.as_ref());
    for (uniform, value) in &o.uniforms {
        uniforms.set(uniform, value)?;
    }
    let mesh = o.build_mesh(&folder.dir)?;
    let (streams, indices) = vertex_streams(&mesh)?;
    Ok((
        Object {
            name: o.name.clone(),
            effect,
            sources,
            streams,
            indices,
            uniforms,
            model: o.model_at(0.0),
            material: o.material,
        },
        units,
    ))
}

/// Each rendered texture's pass: the objects it draws (a cube map all but its own object with
/// `exclude_self`, a view all but those that sample it, a shadow map every object but a sky box,
/// a light map its object) and the passes those sample. An object never draws into a map it
/// samples.
fn plan(
    rendered: &[Rendered],
    scene_objects: &[SceneObject],
    objects: &[Object],
    sources: &[BTreeMap<u32, Source>],
) -> Result<Vec<Pass>> {
    let samples: Vec<BTreeSet<usize>> = sources
        .iter()
        .map(|units| {
            units
                .values()
                .filter_map(|s| match s {
                    Source::Pass(p) => Some(*p),
                    Source::Loaded(..) => None,
                })
                .collect()
        })
        .collect();
    let index_of = |name: &str| scene_objects.iter().position(|o| o.name == name);
    let sky = |i: usize| objects[i].effect.bundle.view == ViewMode::RotationOnly;
    let mut passes = Vec::new();
    for (p, source) in rendered.iter().enumerate() {
        let all = 0..objects.len();
        let shows: Vec<usize> = match source {
            Rendered::CubeFrom {
                object,
                exclude_self,
                ..
            } => {
                let from = index_of(object).ok_or_else(|| no_object(object))?;
                // Never into a map it samples itself.
                let draws_into = |i: usize| !(*exclude_self && i == from);
                all.filter(|&i| draws_into(i) && !samples[i].contains(&p))
                    .collect()
            }
            Rendered::View { .. } => all.filter(|&i| !samples[i].contains(&p)).collect(),
            Rendered::DepthFrom { .. } => all.filter(|&i| !sky(i)).collect(),
            Rendered::LightMap { object, .. } => {
                vec![index_of(object).ok_or_else(|| no_object(object))?]
            }
        };
        let reads = match source {
            Rendered::CubeFrom { .. } | Rendered::View { .. } => shows
                .iter()
                .flat_map(|&i| samples[i].iter().copied())
                .collect(),
            Rendered::DepthFrom { .. } | Rendered::LightMap { .. } => BTreeSet::new(),
        };
        passes.push(Pass {
            source: source.clone(),
            shows,
            reads,
        });
    }
    Ok(passes)
}

fn no_object(name: &str) -> Error {
    Error::Runtime(effectc_runtime::Error::Invalid {
        message: format!("a rendered texture names object `{name}`, which the scene does not have"),
    })
}

/// The GL texture a pass draws into.
fn render_texture(gl: &glow::Context, source: &Rendered) -> Result<RenderTexture> {
    match source {
        Rendered::CubeFrom { size, .. } => {
            RenderTexture::new(gl, glow::TEXTURE_CUBE_MAP, *size, *size, Holds::Colour)
        }
        Rendered::View { size, .. } => {
            RenderTexture::new(gl, glow::TEXTURE_2D, size.0, size.1, Holds::Colour)
        }
        Rendered::DepthFrom { size, .. } => {
            RenderTexture::new(gl, glow::TEXTURE_2D, *size, *size, Holds::Depth)
        }
        Rendered::LightMap { size, .. } => {
            RenderTexture::new(gl, glow::TEXTURE_2D, *size, *size, Holds::Colour)
        }
    }
}

/// What drawing a pass or the frame needs.
struct Drawing<'a> {
    ctx: &'a Context,
    objects: &'a [Object],
    programs: &'a [glow::Program],
    bound: &'a [Vec<Bound>],
    clear: (f32, f32, f32, f32),
    /// The scene camera's near and far planes, a cube map's too.
    near_far: (f32, f32),
}

impl Drawing<'_> {
    /// Clears the bound framebuffer to the scene's clear colour and depth 1.
    fn clear(&self) {
        let gl = &self.ctx.gl;
        let c = self.clear;
        // SAFETY: GL calls on the current context.
        unsafe {
            gl.clear_color(c.0, c.1, c.2, c.3);
            gl.clear_depth(1.0);
            gl.depth_mask(true);
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
        }
    }

    /// Every pass, each after the passes it reads; passes on a cycle from cleared maps, each
    /// drawn `depth + 1` times in turn.
    fn passes(
        &self,
        passes: &[Pass],
        targets: &[RenderTexture],
        frame_state: &uniforms::Frame,
        lights: &[scene::Light],
    ) -> Result<()> {
        // The scene format's order: each pass after those it reads, cycles last.
        let reads: Vec<BTreeSet<usize>> = passes.iter().map(|p| p.reads.clone()).collect();
        let (order, cyclic) = scene::pass_order(&reads, &(0..passes.len()).collect());
        for &p in order.iter().filter(|p| !cyclic.contains(p)) {
            self.pass(&passes[p], &targets[p], frame_state, lights)?;
        }
        let cycle: Vec<usize> = order
            .iter()
            .copied()
            .filter(|p| cyclic.contains(p))
            .collect();
        for &p in &cycle {
            for face in 0..faces(&targets[p]) {
                targets[p].bind(&self.ctx.gl, face)?;
                self.clear();
            }
        }
        let depth = |p: usize| match passes[p].source {
            Rendered::CubeFrom { depth, .. } => depth,
            _ => 0,
        };
        let bounces = cycle.iter().map(|&p| depth(p)).max().unwrap_or(0);
        for bounce in 0..=bounces {
            for &p in cycle.iter().filter(|&&p| depth(p) >= bounce) {
                self.pass(&passes[p], &targets[p], frame_state, lights)?;
            }
        }
        Ok(())
    }

    /// One pass into its texture.
    fn pass(
        &self,
        pass: &Pass,
        target: &RenderTexture,
        frame_state: &uniforms::Frame,
        lights: &[scene::Light],
    ) -> Result<()> {
        let gl = &self.ctx.gl;
        match &pass.source {
            Rendered::CubeFrom { object, size, .. } => {
                let from = self.objects.iter().position(|o| &o.name == object);
                let centre = from.map_or(Vec3::ZERO, |f| {
                    self.objects[f].model.transform_point3(Vec3::ZERO)
                });
                let (near, far) = self.near_far;
                // GL's framebuffer rows run bottom to top, and row 0 of a face is its t = 0:
                // the runtime's face view with y turned over (which also makes the faces'
                // winding counter-clockwise again).
                let proj = Mat4::from_scale(Vec3::new(1.0, -1.0, 1.0))
                    * Mat4::perspective_rh(std::f32::consts::FRAC_PI_2, 1.0, near, far);
                for face in 0..6 {
                    let mut state = *frame_state;
                    state.world_to_view = scene::face_view(face, centre);
                    state.view_to_clip = proj;
                    state.camera_position = centre;
                    state.viewport = (*size as f32, *size as f32);
                    target.bind(gl, face as u32)?;
                    self.clear();
                    self.draw_all(&pass.shows, &state)?;
                }
            }
            Rendered::View { camera, size } => {
                let mut state = *frame_state;
                state.world_to_view = camera.world_to_view();
                state.view_to_clip = camera.view_to_clip(size.0 as f32 / size.1 as f32);
                state.camera_position = camera.position.into();
                state.viewport = (size.0 as f32, size.1 as f32);
                target.bind(gl, 0)?;
                self.clear();
                self.draw_all(&pass.shows, &state)?;
            }
            Rendered::DepthFrom { .. } => {
                let Some(camera) = pass.source.camera(lights) else {
                    return Err(no_object("(a shadow map's light)"));
                };
                let world_to_clip = camera.view_to_clip(1.0) * camera.world_to_view();
                target.bind(gl, 0)?;
                crate::bake::shadow_map(self.ctx, &pass.shows, self.objects, world_to_clip)?;
            }
            Rendered::LightMap { ambient, .. } => {
                let Some(&object) = pass.shows.first() else {
                    return Ok(());
                };
                crate::bake::light_map(
                    self.ctx,
                    &self.objects[object],
                    target,
                    Vec3::from(*ambient),
                    &frame_state.lights,
                )?;
            }
        }
        target.generate_mips(gl);
        check(gl, "drawing a rendered texture")
    }

    fn draw_all(&self, shows: &[usize], state: &uniforms::Frame) -> Result<()> {
        for &i in shows {
            let o = &self.objects[i];
            draw::draw(self.ctx, o, self.programs[i], state, &self.bound[i])
                .map_err(|e| in_object(e, &o.name))?;
        }
        Ok(())
    }
}

fn faces(t: &RenderTexture) -> u32 {
    if t.target == glow::TEXTURE_CUBE_MAP {
        6
    } else {
        1
    }
}
