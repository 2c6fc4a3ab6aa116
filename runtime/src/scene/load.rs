//! Loading a scene onto the GPU: the paths it names confined to its root, the effects it names
//! compiled (each (effect, features) variant once, features implied by the units bound, with the
//! compiler options the scene [`Options`] ask for), their pipelines built, textures, samplers
//! and meshes made once per distinct source, and one [`Draw`] bound per object.
//!
//! Consumes a [`SceneFile`] and [`Options`]; produces a [`Scene`] and its [`LoadReport`].

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use effectc_compiler::confine::{Access, Folder};
use effectc_compiler::effect::{LodClamp, MagFilter, MinFilter};

use super::Scene;
use super::file::{Object, Rendered, SceneFile, TextureSource};
use super::objects::{confine_object, objects_of};
use super::passes::{Pass, RenderTarget, Sphere};
use crate::Gpu;
use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::render::{
    Attachments, BakeDraw, ColorFormat, DepthDraw, DepthPipeline, Draw, GpuMesh, LightBaker,
    MipGenerator, Pipeline, Samplers, Target, Via,
};
use crate::texture::Texture;
use crate::uniforms::Uniforms;
use crate::units::Units;

/// How a scene is rendered; `None` fields take the scene file's values.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    pub via: Via,
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub msaa: Option<u32>,
    pub format: ColorFormat,
    /// Whether the frame encodes the shaders' output as sRGB, replacing the scene's
    /// `output.srgb`.
    pub srgb: Option<bool>,
    /// Replaces every colour texture's filters (min, mag, anisotropy), keeping wrap and LOD clamp;
    /// mip chains are made for every texture. For accuracy ladders.
    pub filter: Option<(MinFilter, MagFilter, u32)>,
    /// Replaces every colour texture's level-of-detail clamp, making mip chains for every
    /// texture. For accuracy ladders.
    pub lod: Option<LodClamp>,
    /// Interpolates every float varying without perspective correction: each effect is
    /// compiled with [`effectc_compiler::Options::affine_varyings`] (`@interpolate(linear)` in
    /// the WGSL, `NoPerspective` in the SPIR-V). A bundle cannot be recompiled so: an object
    /// naming one fails with [`Error::Precompiled`].
    pub affine: bool,
    /// An object that cannot be loaded (its effect does not compile, a unit is wrong, a file
    /// is missing) is left out and listed in [`LoadReport::failed`] instead of failing the
    /// scene. Off by default: library callers get the error.
    pub lenient: bool,
    /// Lets the scene and its effects read files outside their root folders
    /// (see [`effectc_compiler::confine`]); off, such a path is an [`Error::Outside`].
    pub allow_outside: bool,
}

impl Options {
    /// What the scene's files may reach.
    pub fn access(&self) -> Access {
        Access::allowing_outside(self.allow_outside)
    }
}

/// What loading compiled.
#[derive(Clone, Debug, Default)]
pub struct LoadReport {
    /// Each (effect, features) variant compiled, as `name` or `name[FEATURE,…]`.
    pub variants: Vec<String>,
    /// Distinct effects loaded.
    pub effects: Vec<String>,
    /// Effect files in the folders the scene's effects come from.
    pub library: usize,
    /// Distinct textures made, and their bytes with and without their mip chains.
    pub textures: usize,
    pub texture_bytes: usize,
    pub texture_base_bytes: usize,
    /// Distinct samplers made from the effects' sampler states.
    pub samplers: usize,
    /// Objects left out of a lenient load, with why.
    pub failed: Vec<LeftOut>,
    /// The rendered textures the scene has, each a pass of its own (`ball cube map 6 × 256²`);
    /// a frame draws those it needs ([`Scene::passes_drawn`]).
    pub passes: Vec<String>,
}

/// An object a lenient load left out.
#[derive(Clone, Debug)]
pub struct LeftOut {
    pub object: String,
    /// Why, as one message (a compile error's diagnostics rendered in it).
    pub message: String,
    /// A compile error's diagnostics as JSON ([`Error::diagnostics_json`]); empty otherwise.
    pub diagnostics: serde_json::Value,
}

impl LoadReport {
    /// `2 textures, 341 KiB with mip chains (1.33× their base levels), 2 samplers`.
    pub fn resources(&self) -> String {
        let ratio = if self.texture_base_bytes > 0 {
            self.texture_bytes as f64 / self.texture_base_bytes as f64
        } else {
            1.0
        };
        format!(
            "{} textures, {} KiB with mip chains ({ratio:.2}× their base levels), {} samplers",
            self.textures,
            self.texture_bytes.div_ceil(1024),
            self.samplers
        )
    }
}

impl Scene {
    /// Reads and prepares a scene: compiles the effects it names (once per variant), builds
    /// their pipelines, makes its textures and meshes, binds units and uniforms.
    ///
    /// # Errors
    /// The first problem found, naming the object it belongs to.
    pub fn load(gpu: &Gpu, path: &Path, options: &Options) -> Result<Scene> {
        let file = SceneFile::read(path)?;
        Scene::from_file(gpu, file, path, options)
    }

    /// As [`Scene::load`], for a scene already parsed; `path` locates its relative files.
    ///
    /// # Errors
    /// As [`Scene::load`].
    pub fn from_file(gpu: &Gpu, file: SceneFile, path: &Path, options: &Options) -> Result<Scene> {
        let folder = Folder::of_file(path, &options.access());
        let target = Target {
            width: options.width.unwrap_or(file.output.width),
            height: options.height.unwrap_or(file.output.height),
            format: options.format,
            msaa: options.msaa.unwrap_or(file.output.msaa),
            srgb: options.srgb.unwrap_or(file.output.srgb),
            srgb_switchable: true,
        };
        let attachments = Attachments::new(gpu, target)?;
        let objects = objects_of(&file);

        let mut loader = Loader {
            gpu,
            folder: &folder,
            access: options.access(),
            via: options.via,
            filter: options.filter,
            lod: options.lod,
            affine: options.affine,
            pipelines: HashMap::new(),
            textures: HashMap::new(),
            meshes: HashMap::new(),
            samplers: Samplers::default(),
            targets: Vec::new(),
            depth_pipeline: None,
            light_baker: None,
            mip_generator: None,
            lights: file.lights.clone(),
            report: LoadReport::default(),
        };
        let mut draws = Vec::new();
        let mut kept: Vec<&Object> = Vec::new();
        let mut failed = Vec::new();
        for o in &objects {
            match loader.object(o, target, false) {
                Ok(d) => {
                    draws.push(d);
                    kept.push(o);
                }
                // The device itself failing is never one object's problem.
                Err(e @ (Error::DeviceLost { .. } | Error::Timeout { .. })) => return Err(e),
                Err(e) if options.lenient => failed.push(LeftOut {
                    object: o.name.clone(),
                    message: e.to_string(),
                    diagnostics: e.diagnostics_json(),
                }),
                Err(e) => return Err(e.in_object(&o.name)),
            }
        }
        let rendered = loader.passes(&kept, &draws)?;
        let mut report = loader.report;
        report.passes = rendered
            .passes
            .iter()
            .map(|p| p.target.describe())
            .collect();
        report.failed = failed;
        report.samplers = loader.samplers.len();
        report.effects.sort();
        report.effects.dedup();
        let mut dirs: Vec<PathBuf> = objects
            .iter()
            .filter_map(|o| folder.dir.join(&o.effect).parent().map(Path::to_path_buf))
            .map(|d| {
                if d.as_os_str().is_empty() {
                    PathBuf::from(".")
                } else {
                    d
                }
            })
            .collect();
        dirs.sort();
        dirs.dedup();
        // At least what was loaded, whatever the folders hold (a bundle, say).
        report.library = dirs
            .iter()
            .map(|d| count_effect_files(d))
            .sum::<usize>()
            .max(report.effects.len());
        let objects: Vec<Object> = kept.into_iter().cloned().collect();
        Ok(Scene {
            file,
            path: path.to_path_buf(),
            report,
            draws,
            attachments,
            rendered,
            passes_drawn: Vec::new(),
            objects,
            time: 0.0,
            every_pass: false,
        })
    }
}

/// The effect files in a folder: `.ron` files (not bundles) whose first item is `Effect(`, so a
/// scene beside its effects is not counted.
fn count_effect_files(dir: &Path) -> usize {
    std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok())
                .filter(|e| {
                    let n = e.file_name().to_string_lossy().into_owned();
                    n.ends_with(".ron") && !n.ends_with(".bundle.ron") && is_effect_file(&e.path())
                })
                .count()
        })
        .unwrap_or(0)
}

fn is_effect_file(path: &Path) -> bool {
    let Ok(bytes) = effectc_compiler::confine::read_file(path, 256 * 1024) else {
        return false;
    };
    let text = String::from_utf8_lossy(&bytes);
    let mut rest = text.as_ref();
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("//") {
            rest = r.split_once('\n').map_or("", |(_, after)| after);
        } else if let Some(r) = rest.strip_prefix("/*") {
            rest = r.split_once("*/").map_or("", |(_, after)| after);
        } else if let Some(r) = rest.strip_prefix("#![") {
            rest = r.split_once(']').map_or("", |(_, after)| after);
        } else {
            break;
        }
    }
    rest.starts_with("Effect")
}

/// A pass as `Loader::passes` makes it, before its target joins it.
enum Made {
    /// A cube map or a view: the object it is rendered from, the passes it reads, its draws.
    Scene(Option<usize>, BTreeSet<usize>, Vec<Draw>),
    /// A shadow map: its light's camera, its casters and the depth-only pipeline.
    Shadow(super::file::Camera, Vec<DepthDraw>, Arc<DepthPipeline>),
    /// A light map: the object it is baked for and the bake pipelines.
    LightMap(BakeDraw, Arc<LightBaker>),
}

struct Loader<'a> {
    gpu: &'a Gpu,
    /// The scene's folder and root.
    folder: &'a Folder,
    /// What the effects may read.
    access: Access,
    via: Via,
    filter: Option<(MinFilter, MagFilter, u32)>,
    lod: Option<LodClamp>,
    affine: bool,
    /// By (effect, features, target, mirrored view).
    pipelines: HashMap<(PathBuf, Vec<String>, Target, bool), Arc<Pipeline>>,
    textures: HashMap<(String, bool, bool), Arc<Texture>>,
    /// Each mesh, with the radius of its bounding sphere about its origin.
    meshes: HashMap<String, (Arc<GpuMesh>, f32)>,
    samplers: Samplers,
    /// The rendered textures made so far, one pass each.
    targets: Vec<RenderTarget>,
    /// The shadow maps' depth-only pipeline, made for the first.
    depth_pipeline: Option<Arc<DepthPipeline>>,
    light_baker: Option<Arc<LightBaker>>,
    /// The rendered textures' mip-chain pipeline, made for the first.
    mip_generator: Option<Arc<MipGenerator>>,
    /// The scene's lights, where shadow maps look from.
    lights: Vec<super::file::Light>,
    report: LoadReport,
}

impl Loader<'_> {
    /// An object's draw into `target` (`mirrored`: a cube-map face).
    fn object(&mut self, o: &Object, target: Target, mirrored: bool) -> Result<Draw> {
        confine_object(self.folder, o)?;
        let features = o.variant_features(&self.folder.dir);
        let pipeline = self.pipeline(&o.effect, &features, target, mirrored)?;
        let effect = pipeline.effect.clone();
        let name = effect.name().to_string();

        let mut units = Units::new();
        for (unit, source) in &o.textures {
            let binding = effect.bundle.textures.iter().find(|t| t.unit == *unit);
            let wants_mips = binding.is_none_or(|t| t.mipmaps);
            // The effect's space for the unit; the scene's `Srgb`/`Stored` overrides it.
            let srgb = binding.is_some_and(|t| t.srgb);
            let texture = self.texture(source, wants_mips, srgb)?;
            units.bind(*unit, texture)?;
        }
        units.check_all_used(&name, &effect.bundle.textures)?;

        let mut uniforms = Uniforms::new(&name, effect.bundle.uniform_block.as_ref());
        for (uniform, value) in &o.uniforms {
            uniforms.set(uniform, value)?;
        }
        let model = o.model_at(0.0);
        let mesh = if pipeline.packed {
            self.packed_mesh(o, &pipeline.inputs)?
        } else {
            self.mesh(o)?.0
        };
        let mut draw = Draw::new(
            self.gpu,
            &self.samplers,
            &o.name,
            pipeline,
            mesh,
            &units,
            uniforms,
        )?;
        draw.model_to_world = model;
        draw.material = o.material;
        Ok(draw)
    }

    fn pipeline(
        &mut self,
        effect: &str,
        features: &[String],
        target: Target,
        mirrored: bool,
    ) -> Result<Arc<Pipeline>> {
        let path = self.folder.dir.join(effect);
        let mut features = features.to_vec();
        features.sort();
        features.dedup();
        let key = (path.clone(), features.clone(), target, mirrored);
        if let Some(p) = self.pipelines.get(&key) {
            return Ok(p.clone());
        }
        // One compile per variant, whatever targets it is drawn into.
        let compiled_already = self
            .pipelines
            .iter()
            .find(|((p, f, _, _), _)| *p == path && *f == features)
            .map(|(_, p)| p.effect.clone());
        if let Some(effect) = compiled_already {
            let p = Arc::new(Pipeline::viewed(
                self.gpu, effect, self.via, &target, mirrored,
            )?);
            self.pipelines.insert(key, p.clone());
            return Ok(p);
        }
        let options = effectc_compiler::Options {
            features: features.clone(),
            access: self.access.clone(),
            affine_varyings: self.affine,
            // The ladder's EWA rungs are in the shader: the compile filters every 2D texture.
            ewa: self.filter.and_then(|(min, _, _)| min.ewa_samples()),
            ..Default::default()
        };
        let mut compiled = Effect::open_with_options(&path, &options)?;
        // The ladder's overrides. A depth texture's comparison sampler belongs to its technique
        // (a shadow map's PCF), not to texture filtering: it keeps its state.
        for t in compiled
            .bundle
            .textures
            .iter_mut()
            .filter(|t| !t.kind.is_depth())
        {
            if let Some((min, mag, anisotropy)) = self.filter {
                t.sampler_state.min = min;
                t.sampler_state.mag = mag;
                t.sampler_state.anisotropy = anisotropy;
                t.mipmaps = true;
            }
            if let Some(lod) = self.lod {
                t.sampler_state.lod = lod;
                t.mipmaps = true;
            }
        }
        let compiled = Arc::new(compiled);
        let name = compiled.name().to_string();
        let pipeline = Arc::new(Pipeline::viewed(
            self.gpu, compiled, self.via, &target, mirrored,
        )?);
        self.report.variants.push(if features.is_empty() {
            name.clone()
        } else {
            format!("{name}[{}]", features.join(","))
        });
        self.report.effects.push(name);
        self.pipelines.insert(key, pipeline.clone());
        Ok(pipeline)
    }

    fn texture(
        &mut self,
        source: &TextureSource,
        mipmaps: bool,
        srgb: bool,
    ) -> Result<Arc<Texture>> {
        if let TextureSource::Rendered(r) = source.undeclared() {
            return self.rendered(r).map(|i| self.targets[i].texture.clone());
        }
        let key = (format!("{source:?}"), mipmaps, srgb);
        if let Some(t) = self.textures.get(&key) {
            return Ok(t.clone());
        }
        let texels = source.load_in(&self.folder.dir, srgb)?;
        let texels = if mipmaps {
            texels.with_mipmaps()
        } else {
            texels
        };
        let label = match source.undeclared() {
            TextureSource::File(f) | TextureSource::CubeCross(f) => f.clone(),
            TextureSource::CubeFaces(f) => f[0].clone(),
            TextureSource::Procedural(p) => format!("{p:?}"),
            TextureSource::Layers(l) => format!("{} layers", l.len()),
            TextureSource::Depth(_) => "depth".into(),
            TextureSource::Rendered(_) => "rendered".into(),
            TextureSource::Srgb(_) | TextureSource::Stored(_) => "texture".into(),
        };
        let t = Arc::new(Texture::upload(self.gpu, &texels, &label)?);
        self.report.textures += 1;
        self.report.texture_bytes += texels.bytes();
        self.report.texture_base_bytes += texels.base_bytes();
        self.textures.insert(key, t.clone());
        Ok(t)
    }

    /// An object's mesh on the GPU, and the radius of its bounding sphere about its origin.
    fn mesh(&mut self, o: &Object) -> Result<(Arc<GpuMesh>, f32)> {
        let key = o.mesh_key();
        if let Some(m) = self.meshes.get(&key) {
            return Ok(m.clone());
        }
        let mesh = o.build_mesh(&self.folder.dir)?;
        let radius = mesh
            .positions
            .iter()
            .map(|p| p.length())
            .fold(0.0, f32::max);
        let m = Arc::new(GpuMesh::upload(self.gpu, &mesh, &o.name)?);
        self.meshes.insert(key, (m.clone(), radius));
        Ok((m, radius))
    }

    /// The object's mesh with the streams `inputs` names interleaved (a pipeline with more
    /// inputs than WebGPU has vertex buffers), made once per mesh and input order.
    fn packed_mesh(
        &mut self,
        o: &Object,
        inputs: &[effectc_compiler::effect::AttributeSemantic],
    ) -> Result<Arc<GpuMesh>> {
        let key = format!("{}|{inputs:?}", o.mesh_key());
        if let Some((m, _)) = self.meshes.get(&key) {
            return Ok(m.clone());
        }
        let mesh = o.build_mesh(&self.folder.dir)?;
        let m = Arc::new(GpuMesh::upload_for(self.gpu, &mesh, Some(inputs), &o.name)?);
        self.meshes.insert(key, (m.clone(), 0.0));
        Ok(m)
    }

    fn mip_generator(&mut self) -> Result<Arc<MipGenerator>> {
        if let Some(m) = &self.mip_generator {
            return Ok(m.clone());
        }
        let m = Arc::new(MipGenerator::new(self.gpu)?);
        self.mip_generator = Some(m.clone());
        Ok(m)
    }

    /// The index of the pass drawing a rendered texture, made on first use.
    fn rendered(&mut self, r: &Rendered) -> Result<usize> {
        if let Some(i) = self.targets.iter().position(|t| &t.source == r) {
            return Ok(i);
        }
        let t = RenderTarget::new(self.gpu, r)?;
        self.report.textures += 1;
        self.report.texture_bytes += t.texture.bytes;
        self.report.texture_base_bytes += t.texture.bytes;
        self.targets.push(t);
        Ok(self.targets.len() - 1)
    }

    /// The scene's passes, once every object is loaded: for each rendered texture, the draws
    /// of the objects it shows (all but the one it is rendered from, where `exclude_self`),
    /// with pipelines for its faces; and what the frame needs to decide which passes to draw.
    fn passes(
        &mut self,
        kept: &[&Object],
        draws: &[Draw],
    ) -> Result<super::loaded::RenderedTextures> {
        let samples_of = |o: &Object, targets: &[RenderTarget]| -> BTreeSet<usize> {
            o.textures
                .values()
                .filter_map(|t| match t {
                    TextureSource::Rendered(r) => targets.iter().position(|x| &x.source == r),
                    _ => None,
                })
                .collect()
        };
        let samples: Vec<BTreeSet<usize>> =
            kept.iter().map(|o| samples_of(o, &self.targets)).collect();
        let mut spheres: Vec<Option<Sphere>> = Vec::new();
        let mut centres = Vec::new();
        for (o, d) in kept.iter().zip(draws) {
            let centre = d.model_to_world.transform_point3(glam::Vec3::ZERO);
            centres.push(centre);
            // A rotation-only draw (a sky box) is at infinity: always in view.
            let sky = d.effect().bundle.view == effectc_compiler::effect::ViewMode::RotationOnly;
            let (_, radius) = self.mesh(o)?;
            let (scale, _, _) = d.model_to_world.to_scale_rotation_translation();
            spheres.push((!sky).then_some((centre, radius * scale.abs().max_element())));
        }
        let mut passes = Vec::new();
        let mut pass_draws = Vec::new();
        // The objects drawn into a map sample the same rendered textures as in the frame.
        let sources: Vec<Rendered> = self.targets.iter().map(|t| t.source.clone()).collect();
        let mut made = Vec::new();
        let frame = FrameObjects {
            kept,
            draws,
            samples: &samples,
        };
        for (index, source) in sources.iter().enumerate() {
            // Cube maps and views both draw mirrored: GL's cube faces are left-handed, and a
            // view is drawn upside down (GL's rows).
            let (pass, shown) = match source {
                Rendered::DepthFrom { .. } => self.shadow_pass(source, &frame, &spheres)?,
                Rendered::LightMap { object, .. } => self.light_map_pass(object, &frame)?,
                Rendered::CubeFrom {
                    object,
                    size,
                    exclude_self,
                    ..
                } => {
                    let Some(from) = kept.iter().position(|o| &o.name == object) else {
                        return Err(Error::Invalid {
                            message: format!(
                                "the cube map rendered from `{object}` has no centre: `{object}` was left out"
                            ),
                        });
                    };
                    // All but the object it is rendered from, with `exclude_self`.
                    let shows = |i: usize| !(*exclude_self && i == from);
                    self.scene_pass(Some(from), Target::new(*size, *size), &frame, shows)?
                }
                // All but the objects that sample it.
                Rendered::View { size, .. } => {
                    let shows = |i: usize| !samples[i].contains(&index);
                    self.scene_pass(None, Target::new(size.0, size.1), &frame, shows)?
                }
            };
            pass_draws.push(shown);
            made.push(pass);
        }
        if self.targets.len() != sources.len() {
            return Err(Error::Invalid {
                message: "a rendered texture is sampled only by objects drawn into another one"
                    .into(),
            });
        }
        for (made, target) in made.into_iter().zip(std::mem::take(&mut self.targets)) {
            passes.push(match made {
                Made::Scene(from, reads, these) => {
                    let mut pass = Pass::new(target, from, reads, these);
                    pass.mips = Some(self.mip_generator()?);
                    pass
                }
                Made::Shadow(camera, casters, pipeline) => {
                    Pass::shadow(target, camera, casters, pipeline)
                }
                Made::LightMap(draw, baker) => {
                    let mut pass = Pass::light_map(target, draw, baker);
                    pass.mips = Some(self.mip_generator()?);
                    pass
                }
            });
        }
        Ok(super::loaded::RenderedTextures {
            passes,
            samples,
            spheres,
            centres,
            pass_draws,
        })
    }

    /// A cube map's or a view's pass: the objects it `shows` drawn into a `face`-sized target
    /// with mirrored pipelines, and the passes their textures read. Also the frame draws shown.
    fn scene_pass(
        &mut self,
        from: Option<usize>,
        face: Target,
        frame: &FrameObjects,
        shows: impl Fn(usize) -> bool,
    ) -> Result<(Made, Vec<usize>)> {
        let mut shown = Vec::new();
        let mut these = Vec::new();
        let mut reads = BTreeSet::new();
        for (i, o) in frame.kept.iter().enumerate().filter(|(i, _)| shows(*i)) {
            let mut d = self
                .object(o, face, true)
                .map_err(|e| e.in_object(&o.name))?;
            d.model_to_world = frame.draws[i].model_to_world;
            these.push(d);
            shown.push(i);
            reads.extend(frame.samples[i].iter().copied());
        }
        Ok((Made::Scene(from, reads, these), shown))
    }

    /// A shadow map's pass: every object but a sky box (`spheres[i]` is `None` for one) cast
    /// depth-only from the light's camera. Also the frame draws cast.
    fn shadow_pass(
        &mut self,
        source: &Rendered,
        frame: &FrameObjects,
        spheres: &[Option<Sphere>],
    ) -> Result<(Made, Vec<usize>)> {
        let Some(camera) = source.camera(&self.lights) else {
            return Err(Error::Invalid {
                message: "a shadow map names a light the scene does not have".into(),
            });
        };
        let pipeline = match &self.depth_pipeline {
            Some(p) => p.clone(),
            None => {
                let p = Arc::new(DepthPipeline::new(self.gpu)?);
                self.depth_pipeline = Some(p.clone());
                p
            }
        };
        let mut casters = Vec::new();
        let mut shown = Vec::new();
        for (i, o) in frame.kept.iter().enumerate() {
            if spheres[i].is_none() {
                continue;
            }
            let (mesh, _) = self.mesh(o)?;
            let mut c = pipeline.draw(self.gpu, mesh, &o.name)?;
            c.model_to_world = frame.draws[i].model_to_world;
            casters.push(c);
            shown.push(i);
        }
        Ok((Made::Shadow(camera, casters, pipeline), shown))
    }
}

impl Loader<'_> {
    /// A light map's pass: `object`'s mesh baked in its light-map layout. Also the frame draw
    /// it follows (its transform).
    fn light_map_pass(&mut self, object: &str, frame: &FrameObjects) -> Result<(Made, Vec<usize>)> {
        let Some(i) = frame.kept.iter().position(|o| o.name == object) else {
            return Err(Error::Invalid {
                message: format!(
                    "the light map of `{object}` has no surface: `{object}` was left out"
                ),
            });
        };
        let baker = match &self.light_baker {
            Some(b) => b.clone(),
            None => {
                let b = Arc::new(LightBaker::new(self.gpu)?);
                self.light_baker = Some(b.clone());
                b
            }
        };
        let (mesh, _) = self.mesh(frame.kept[i])?;
        let mut draw = baker.draw(self.gpu, mesh, object)?;
        draw.model_to_world = frame.draws[i].model_to_world;
        Ok((Made::LightMap(draw, baker), vec![i]))
    }
}

/// The frame's objects as `Loader::passes` reads them: each kept object, its frame draw and the
/// passes it samples, by index.
struct FrameObjects<'f> {
    kept: &'f [&'f Object],
    draws: &'f [Draw],
    samples: &'f [BTreeSet<usize>],
}
