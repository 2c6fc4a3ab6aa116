//! Scenes: a RON file naming a camera, lights, an optional skybox and objects (mesh, effect,
//! textures per unit, uniform values, transform), the output size and the clear colour.
//!
//! Consumes a scene file; produces a [`Scene`] ready to render. Loading compiles only the
//! effects the scene names — each (effect, features) pair once, its pipeline shared by every
//! object that uses it — so an effect of the library that is broken but unused cannot stop a
//! scene. Textures and meshes are likewise made once per distinct source.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use effectc_compiler::confine::{Access, Folder, read_file};
use effectc_compiler::effect::{MagFilter, MinFilter, Value};
use glam::{EulerRot, Mat4, Quat, Vec3};
use serde::{Deserialize, Serialize};

use crate::Gpu;
use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::frame::Frame;
use crate::mesh::{MeshSource, TexGen};
use crate::render::{
    self, Attachments, ColorFormat, Draw, GpuMesh, Pipeline, Samplers, Target, Via,
};
use crate::texture::{self, Procedural, Texels, Texture};
use crate::uniforms::{self, Uniforms};
use crate::units::Units;

/// Largest number of objects in one scene.
pub const MAX_OBJECTS: usize = 4096;
/// The most layers a 2D array texture takes (WebGPU's guaranteed maxTextureArrayLayers).
pub const MAX_ARRAY_LAYERS: usize = 256;
/// Largest scene file, in bytes.
pub const MAX_SCENE_BYTES: u64 = 4 << 20;

/// A scene file as written.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, rename = "Scene")]
pub struct SceneFile {
    #[serde(default)]
    pub description: String,
    pub output: Output,
    /// Linear RGBA.
    #[serde(default = "default_clear")]
    pub clear: (f32, f32, f32, f32),
    pub camera: Camera,
    /// Light 0 and light 1 (`lightPosition0`, `lightColor0`, …).
    #[serde(default)]
    pub lights: Vec<Light>,
    /// A sky drawn first, behind everything.
    #[serde(default)]
    pub skybox: Option<Skybox>,
    #[serde(default)]
    pub objects: Vec<Object>,
}

fn default_clear() -> (f32, f32, f32, f32) {
    (0.0, 0.0, 0.0, 1.0)
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Output {
    pub width: u32,
    pub height: u32,
    /// 1 or 4.
    #[serde(default = "one")]
    pub msaa: u32,
}

fn one() -> u32 {
    1
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    pub position: (f32, f32, f32),
    /// The point looked at (default: the origin).
    #[serde(default)]
    pub target: (f32, f32, f32),
    /// The direction looked along, instead of `target`. Far from the origin a target cannot
    /// say a direction precisely (at 10⁶ an f32 is only good to 0.06), a direction can.
    #[serde(default)]
    pub direction: Option<(f32, f32, f32)>,
    #[serde(default = "y_up")]
    pub up: (f32, f32, f32),
    /// Vertical field of view in degrees.
    #[serde(default = "fov")]
    pub fov_y: f32,
    #[serde(default = "near")]
    pub near: f32,
    #[serde(default = "far")]
    pub far: f32,
}

fn y_up() -> (f32, f32, f32) {
    (0.0, 1.0, 0.0)
}
fn fov() -> f32 {
    60.0
}
fn near() -> f32 {
    0.1
}
fn far() -> f32 {
    100.0
}

impl Camera {
    /// World to view: a right-handed look-at, the camera looking down its −z; computed in
    /// f64, so that the rotation part does not lose precision far from the origin.
    pub fn world_to_view(&self) -> Mat4 {
        self.world_to_view_f64().as_mat4()
    }

    /// [`Camera::world_to_view`] in f64 (the reference renderer's).
    pub fn world_to_view_f64(&self) -> glam::DMat4 {
        let d =
            |v: (f32, f32, f32)| glam::DVec3::new(f64::from(v.0), f64::from(v.1), f64::from(v.2));
        let eye = d(self.position);
        let dir = match self.direction {
            Some(v) => d(v),
            None => d(self.target) - eye,
        };
        glam::DMat4::look_to_rh(eye, dir.normalize_or(glam::DVec3::NEG_Z), d(self.up))
    }

    /// View to clip for WebGPU's depth range [0, 1] (OpenGL's is [−1, 1]; classic shaders
    /// take the matrix as a uniform and never see the difference).
    pub fn view_to_clip(&self, aspect: f32) -> Mat4 {
        Mat4::perspective_rh(self.fov_y.to_radians(), aspect, self.near, self.far)
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Light {
    pub position: (f32, f32, f32),
    #[serde(default = "white")]
    pub color: (f32, f32, f32),
}

fn white() -> (f32, f32, f32) {
    (1.0, 1.0, 1.0)
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Skybox {
    /// The skybox effect file, relative to the scene.
    pub effect: String,
    /// The cube map on its unit 0.
    pub texture: TextureSource,
}

/// Where a texture comes from; file paths are relative to the scene file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum TextureSource {
    /// A 2D texture from a PNG or JPEG.
    File(String),
    /// A cube map from six images in GL order: +X −X +Y −Y +Z −Z.
    CubeFaces([String; 6]),
    /// A cube map from one horizontal-cross image.
    CubeCross(String),
    /// A generated texture.
    Procedural(Procedural),
    /// A 2D array texture (`sampler2DArray`), one source per layer, all 2D and of one size.
    Layers(Vec<TextureSource>),
    /// A depth texture (for `sampler2DShadow` and the other shadow samplers): the red channel
    /// of a 2D, cube or array source, 0 to 1.
    Depth(Box<TextureSource>),
}

impl Skybox {
    /// The files it names, as written: its effect and its texture's files.
    pub fn files(&self) -> Vec<&str> {
        let mut names = vec![self.effect.as_str()];
        names.extend(self.texture.files());
        names
    }
}

impl Object {
    /// The files it names, as written: its effect, its textures' files, its OBJ mesh.
    pub fn files(&self) -> Vec<&str> {
        let mut names = vec![self.effect.as_str()];
        for t in self.textures.values() {
            names.extend(t.files());
        }
        if let MeshSource::Obj(f) = &self.mesh {
            names.push(f);
        }
        names
    }
}

impl TextureSource {
    /// The file names it reads, as written.
    pub fn files(&self) -> Vec<&str> {
        match self {
            TextureSource::File(f) | TextureSource::CubeCross(f) => vec![f.as_str()],
            TextureSource::CubeFaces(faces) => faces.iter().map(String::as_str).collect(),
            TextureSource::Procedural(_) => Vec::new(),
            TextureSource::Layers(layers) => layers.iter().flat_map(|l| l.files()).collect(),
            TextureSource::Depth(source) => source.files(),
        }
    }

    /// The base level(s) it describes; file names are relative to `dir`.
    ///
    /// # Errors
    /// A file cannot be read or decoded, or a procedural size is out of range.
    pub fn load(&self, dir: &Path) -> Result<Texels> {
        Ok(match self {
            TextureSource::File(f) => texture::load_2d(&dir.join(f))?,
            TextureSource::CubeFaces(faces) => {
                let paths = faces.clone().map(|f| dir.join(f));
                texture::load_cube_faces(&paths.each_ref().map(PathBuf::as_path))?
            }
            TextureSource::CubeCross(f) => texture::load_cube_cross(&dir.join(f))?,
            TextureSource::Procedural(p) => p.generate()?,
            TextureSource::Layers(layers) => {
                if layers.len() > MAX_ARRAY_LAYERS {
                    return Err(Error::Texture {
                        path: dir.to_path_buf(),
                        message: format!(
                            "{} layers; at most {MAX_ARRAY_LAYERS} (MAX_ARRAY_LAYERS)",
                            layers.len()
                        ),
                    });
                }
                let loaded = layers
                    .iter()
                    .map(|l| l.load(dir))
                    .collect::<Result<Vec<_>>>()?;
                Texels::new_array(loaded, dir)?
            }
            TextureSource::Depth(source) => source.load(dir)?.into_depth(),
        })
    }
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Object {
    pub name: String,
    pub mesh: MeshSource,
    /// The effect file (`NAME.ron`) or a compiled bundle (`NAME.bundle.ron`), relative to the
    /// scene file.
    pub effect: String,
    /// Effect features to enable.
    #[serde(default)]
    pub features: Vec<String>,
    /// Texture unit → texture.
    #[serde(default)]
    pub textures: BTreeMap<u32, TextureSource>,
    /// Uniform values by GLSL name; uniforms with a semantic are filled automatically.
    #[serde(default)]
    pub uniforms: BTreeMap<String, Value>,
    #[serde(default)]
    pub transform: Transform,
    /// Replace the mesh's texture coordinates by generated ones.
    #[serde(default)]
    pub texgen: Option<TexGen>,
    /// Duplicate vertices along the texgen seam (off: shows the artifact).
    #[serde(default = "yes")]
    pub seam_fix: bool,
    /// Shift each triangle's texture coordinates by whole repeats to keep them small
    /// (precision at many repeats; see `Mesh::reduce_texcoords`).
    #[serde(default)]
    pub reduce_texcoords: bool,
    /// GL's fixed-function material, read by `gl_FrontMaterial` and the light products.
    #[serde(default)]
    pub material: crate::uniforms::Material,
}

fn yes() -> bool {
    true
}

/// Model to world: scale, then rotate (Euler angles in degrees, x then y then z), then
/// translate.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Transform {
    pub translation: (f32, f32, f32),
    pub rotation: (f32, f32, f32),
    pub scale: (f32, f32, f32),
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            translation: (0.0, 0.0, 0.0),
            rotation: (0.0, 0.0, 0.0),
            scale: (1.0, 1.0, 1.0),
        }
    }
}

impl Transform {
    pub fn matrix(&self) -> Mat4 {
        let (x, y, z) = self.rotation;
        let r = Quat::from_euler(
            EulerRot::ZYX,
            z.to_radians(),
            y.to_radians(),
            x.to_radians(),
        );
        Mat4::from_scale_rotation_translation(self.scale.into(), r, self.translation.into())
    }
}

impl SceneFile {
    /// Numbers that would make a frame of NaNs or no frame at all: anything not finite, a
    /// camera looking nowhere or along its up vector, a field of view or depth range that
    /// cannot be projected.
    ///
    /// # Errors
    /// What is wrong, naming the field.
    pub fn validate(&self) -> std::result::Result<(), String> {
        let finite = |what: &str, v: &[f32]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(format!("{what} must be finite, not {v:?}"))
            }
        };
        let v3 = |v: (f32, f32, f32)| [v.0, v.1, v.2];
        let c = &self.camera;
        finite("camera.position", &v3(c.position))?;
        finite("camera.target", &v3(c.target))?;
        finite("camera.up", &v3(c.up))?;
        if let Some(d) = c.direction {
            finite("camera.direction", &v3(d))?;
        }
        finite("camera.fov_y, near, far", &[c.fov_y, c.near, c.far])?;
        finite(
            "clear",
            &[self.clear.0, self.clear.1, self.clear.2, self.clear.3],
        )?;
        let d =
            |v: (f32, f32, f32)| glam::DVec3::new(f64::from(v.0), f64::from(v.1), f64::from(v.2));
        let dir = c.direction.map_or(d(c.target) - d(c.position), d);
        if dir.length() == 0.0 {
            return Err(
                "the camera looks nowhere: its position is its target (or its direction is zero)"
                    .into(),
            );
        }
        let up = d(c.up);
        if up.cross(dir).length() <= 1e-9 * up.length() * dir.length() {
            return Err("the camera looks along its `up` vector (or `up` is zero): give an `up` across the view".into());
        }
        if !(c.fov_y > 0.0 && c.fov_y < 180.0) {
            return Err(format!(
                "camera.fov_y is {} degrees; it must be between 0 and 180",
                c.fov_y
            ));
        }
        if !(c.near > 0.0 && c.far > c.near) {
            return Err(format!(
                "camera near {} and far {}: need 0 < near < far",
                c.near, c.far
            ));
        }
        for (i, l) in self.lights.iter().enumerate() {
            finite(
                &format!("lights[{i}]"),
                &[v3(l.position), v3(l.color)].concat(),
            )?;
        }
        for o in &self.objects {
            let t = &o.transform;
            let all = [v3(t.translation), v3(t.rotation), v3(t.scale)].concat();
            finite(&format!("the transform of object `{}`", o.name), &all)?;
        }
        Ok(())
    }

    /// Parses a scene file.
    ///
    /// # Errors
    /// Not readable, or not a scene (with the line and column of the problem).
    pub fn read(path: &Path) -> Result<SceneFile> {
        let bytes = read_file(path, MAX_SCENE_BYTES).map_err(|e| Error::read(path, e))?;
        let text = String::from_utf8(bytes).map_err(|e| Error::SceneFormat {
            path: path.to_path_buf(),
            line: 1,
            column: 1,
            message: format!("not UTF-8: {e}"),
        })?;
        let scene: SceneFile = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
            .from_str(&text)
            .map_err(|e| Error::SceneFormat {
                path: path.to_path_buf(),
                line: e.position.line,
                column: e.position.col,
                message: e.code.to_string(),
            })?;
        if scene.objects.len() > MAX_OBJECTS {
            return Err(Error::SceneFormat {
                path: path.to_path_buf(),
                line: 1,
                column: 1,
                message: format!(
                    "{} objects; a scene holds at most {MAX_OBJECTS} (MAX_OBJECTS)",
                    scene.objects.len()
                ),
            });
        }
        if let Err(message) = scene.validate() {
            return Err(Error::Invalid {
                message: format!("scene `{}`: {message}", path.display()),
            });
        }
        Ok(scene)
    }
}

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

/// A scene with everything made on the GPU, ready to render any number of frames.
pub struct Scene {
    pub file: SceneFile,
    pub path: PathBuf,
    pub report: LoadReport,
    draws: Vec<Draw>,
    attachments: Attachments,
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

    pub fn target(&self) -> Target {
        self.attachments.target()
    }

    /// The per-frame state the semantics are filled from.
    pub fn frame_state(&self) -> uniforms::Frame {
        let t = self.target();
        let cam = &self.file.camera;
        let mut lights = [(Vec3::ZERO, Vec3::ZERO); 2];
        for (slot, l) in lights.iter_mut().zip(&self.file.lights) {
            *slot = (l.position.into(), l.color.into());
        }
        uniforms::Frame {
            model_to_world: Mat4::IDENTITY,
            world_to_view: cam.world_to_view(),
            view_to_clip: cam.view_to_clip(t.width as f32 / t.height as f32),
            camera_position: cam.position.into(),
            lights,
            time: 0.0,
            viewport: (t.width as f32, t.height as f32),
            material: Default::default(),
        }
    }

    /// Renders one frame.
    ///
    /// # Errors
    /// wgpu reported an error, the device was lost, or the readback timed out.
    pub fn render(&mut self, gpu: &Gpu) -> Result<Frame> {
        let state = self.frame_state();
        let c = self.file.clear;
        render::render(
            gpu,
            &self.attachments,
            [c.0, c.1, c.2, c.3].map(f64::from),
            &mut self.draws,
            &state,
        )
    }

    /// Points the camera elsewhere (for tests and tools that look around a loaded scene).
    pub fn set_camera(&mut self, camera: Camera) {
        self.file.camera = camera;
    }

    pub fn draws(&self) -> &[Draw] {
        &self.draws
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
