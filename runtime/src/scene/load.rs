//! Loading a scene onto the GPU: the paths it names confined to its root, the effects it names
//! compiled (each (effect, features) variant once, features implied by the units bound, with the
//! compiler options the scene [`Options`] ask for), their pipelines built, textures, samplers
//! and meshes made once per distinct source, and one [`Draw`] bound per object.
//!
//! Consumes a [`SceneFile`] and [`Options`]; produces a [`Scene`] and its [`LoadReport`].

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use effectc_compiler::confine::{Access, Folder, read_file};
use effectc_compiler::effect::{MagFilter, MinFilter};

use super::Scene;
use super::file::{Object, SceneFile, TextureSource, Transform};
use crate::Gpu;
use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::mesh::MeshSource;
use crate::render::{Attachments, ColorFormat, Draw, GpuMesh, Pipeline, Samplers, Target, Via};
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
    /// Replaces every texture's filters (min, mag, anisotropy), keeping wrap and LOD clamp;
    /// mip chains are made for every texture. For accuracy ladders.
    pub filter: Option<(MinFilter, MagFilter, u32)>,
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

/// Checks every path an object names (effect, texture files, OBJ mesh) against the scene's
/// root before anything is opened.
///
/// # Errors
/// The first path outside the root, with the rule it breaks.
pub fn confine_object(folder: &Folder, o: &Object) -> Result<()> {
    confine_files(folder, o.files())
}

/// Checks paths as written in a scene against its root.
///
/// # Errors
/// The first path outside the root, with the rule it breaks.
pub fn confine_files<'a>(folder: &Folder, names: impl IntoIterator<Item = &'a str>) -> Result<()> {
    for n in names {
        folder.resolve(n).map_err(Error::outside)?;
    }
    Ok(())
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
    pub failed: Vec<(String, String)>,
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
        };
        let attachments = Attachments::new(gpu, target)?;
        let mut objects = Vec::new();
        if let Some(sky) = &file.skybox {
            objects.push(Object {
                name: "skybox".into(),
                mesh: MeshSource::Cube { size: 2.0 },
                effect: sky.effect.clone(),
                features: vec![],
                textures: BTreeMap::from([(0, sky.texture.clone())]),
                uniforms: BTreeMap::new(),
                transform: Transform::default(),
                texgen: None,
                seam_fix: true,
                reduce_texcoords: false,
                material: Default::default(),
            });
        }
        objects.extend(file.objects.iter().cloned());

        let mut loader = Loader {
            gpu,
            folder: &folder,
            access: options.access(),
            via: options.via,
            filter: options.filter,
            affine: options.affine,
            target,
            pipelines: HashMap::new(),
            textures: HashMap::new(),
            meshes: HashMap::new(),
            samplers: Samplers::default(),
            report: LoadReport::default(),
        };
        let mut draws = Vec::new();
        let mut failed = Vec::new();
        for o in &objects {
            match loader.object(o) {
                Ok(d) => draws.push(d),
                // The device itself failing is never one object's problem.
                Err(e @ (Error::DeviceLost { .. } | Error::Timeout { .. })) => return Err(e),
                Err(e) if options.lenient => failed.push((o.name.clone(), e.to_string())),
                Err(e) => return Err(e.in_object(&o.name)),
            }
        }
        let mut report = loader.report;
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
        Ok(Scene {
            file,
            path: path.to_path_buf(),
            report,
            draws,
            attachments,
        })
    }
}

/// The features an object's bindings call for: a texture bound to a unit that the effect
/// declares only with feature `F` enables `F` (binding a gloss map selects the `GLOSS`
/// variant). Read from the effect file; a bundle, compiled already, implies nothing.
fn implied_features(effect: &Path, o: &Object) -> Vec<String> {
    if crate::effect::is_bundle(effect) {
        return Vec::new();
    }
    let Some(text) = read_file(effect, effectc_compiler::limits::MAX_EFFECT_BYTES as u64)
        .ok()
        .and_then(|b| String::from_utf8(b).ok())
    else {
        return Vec::new();
    };
    let mut sources = effectc_compiler::Sources::new();
    let file = sources.add(effect.display().to_string(), text.clone());
    let Ok(decl) = effectc_compiler::effect::parse(&text, file) else {
        // The compile reports the problem, with its position.
        return Vec::new();
    };
    decl.textures
        .values()
        .filter(|t| o.textures.contains_key(&t.unit))
        .filter_map(|t| t.feature.clone())
        .filter(|f| !f.starts_with('!'))
        .collect()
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

struct Loader<'a> {
    gpu: &'a Gpu,
    /// The scene's folder and root.
    folder: &'a Folder,
    /// What the effects may read.
    access: Access,
    via: Via,
    filter: Option<(MinFilter, MagFilter, u32)>,
    affine: bool,
    target: Target,
    pipelines: HashMap<(PathBuf, Vec<String>), Arc<Pipeline>>,
    textures: HashMap<(String, bool), Arc<Texture>>,
    meshes: HashMap<String, Arc<GpuMesh>>,
    samplers: Samplers,
    report: LoadReport,
}

impl Loader<'_> {
    fn object(&mut self, o: &Object) -> Result<Draw> {
        confine_object(self.folder, o)?;
        let mut features = o.features.clone();
        features.extend(implied_features(&self.folder.dir.join(&o.effect), o));
        let pipeline = self.pipeline(&o.effect, &features)?;
        let effect = pipeline.effect.clone();
        let name = effect.name().to_string();

        let mut units = Units::new();
        for (unit, source) in &o.textures {
            let wants_mips = effect
                .bundle
                .textures
                .iter()
                .find(|t| t.unit == *unit)
                .is_none_or(|t| t.mipmaps);
            let texture = self.texture(source, wants_mips)?;
            units.bind(*unit, texture)?;
        }
        units.check_all_used(&name, &effect.bundle.textures)?;

        let mut uniforms = Uniforms::new(&name, effect.bundle.uniform_block.as_ref());
        for (uniform, value) in &o.uniforms {
            uniforms.set(uniform, value)?;
        }
        let model = o.transform.matrix();
        let mesh = self.mesh(o)?;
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

    fn pipeline(&mut self, effect: &str, features: &[String]) -> Result<Arc<Pipeline>> {
        let path = self.folder.dir.join(effect);
        let mut features = features.to_vec();
        features.sort();
        features.dedup();
        let key = (path.clone(), features.clone());
        if let Some(p) = self.pipelines.get(&key) {
            return Ok(p.clone());
        }
        let options = effectc_compiler::Options {
            features: features.clone(),
            access: self.access.clone(),
            affine_varyings: self.affine,
            ..Default::default()
        };
        let mut compiled = Effect::open_with_options(&path, &options)?;
        if let Some((min, mag, anisotropy)) = self.filter {
            for t in &mut compiled.bundle.textures {
                t.sampler_state.min = min;
                t.sampler_state.mag = mag;
                t.sampler_state.anisotropy = anisotropy;
                t.mipmaps = true;
            }
        }
        let compiled = Arc::new(compiled);
        let name = compiled.name().to_string();
        let pipeline = Arc::new(Pipeline::new(self.gpu, compiled, self.via, &self.target)?);
        self.report.variants.push(if features.is_empty() {
            name.clone()
        } else {
            format!("{name}[{}]", features.join(","))
        });
        self.report.effects.push(name);
        self.pipelines.insert(key, pipeline.clone());
        Ok(pipeline)
    }

    fn texture(&mut self, source: &TextureSource, mipmaps: bool) -> Result<Arc<Texture>> {
        let key = (format!("{source:?}"), mipmaps);
        if let Some(t) = self.textures.get(&key) {
            return Ok(t.clone());
        }
        let texels = source.load(&self.folder.dir)?;
        let texels = if mipmaps {
            texels.with_mipmaps()
        } else {
            texels
        };
        let label = match source {
            TextureSource::File(f) | TextureSource::CubeCross(f) => f.clone(),
            TextureSource::CubeFaces(f) => f[0].clone(),
            TextureSource::Procedural(p) => format!("{p:?}"),
            TextureSource::Layers(l) => format!("{} layers", l.len()),
            TextureSource::Depth(_) => "depth".into(),
        };
        let t = Arc::new(Texture::upload(self.gpu, &texels, &label)?);
        self.report.textures += 1;
        self.report.texture_bytes += texels.bytes();
        self.report.texture_base_bytes += texels.base_bytes();
        self.textures.insert(key, t.clone());
        Ok(t)
    }

    fn mesh(&mut self, o: &Object) -> Result<Arc<GpuMesh>> {
        let key = format!(
            "{:?} {:?} {} {}",
            o.mesh, o.texgen, o.seam_fix, o.reduce_texcoords
        );
        if let Some(m) = self.meshes.get(&key) {
            return Ok(m.clone());
        }
        let mut mesh = o.mesh.build(&self.folder.dir)?;
        if let Some(g) = o.texgen {
            mesh.generate_texcoords(g, o.seam_fix);
        }
        if o.reduce_texcoords {
            mesh.reduce_texcoords();
        }
        let m = Arc::new(GpuMesh::upload(self.gpu, &mesh, &o.name)?);
        self.meshes.insert(key, m.clone());
        Ok(m)
    }
}
