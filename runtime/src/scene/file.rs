//! The scene file format: what a `.ron` scene says (output, clear colour, camera, lights, an
//! optional skybox, objects with their mesh, effect, features, textures per unit, uniform values
//! and transform), how it is read, and the numbers checked before anything is made from it.
//!
//! Consumes a scene file's text; produces a [`SceneFile`], or the line and column of what is
//! wrong. Also resolves a [`TextureSource`] to texels, for the GPU loader and the reference
//! renderer alike.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use effectc_compiler::confine::read_file;
use effectc_compiler::effect::Value;
use glam::{EulerRot, Mat4, Quat};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::mesh::{MeshSource, TexGen};
use crate::texture::{self, Procedural, Texels};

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
    /// Whether the frame encodes the shaders' output as sRGB (an `GL_SRGB8_ALPHA8` frame with
    /// `GL_FRAMEBUFFER_SRGB` enabled). Off by default, as in OpenGL: the frame stores what the
    /// fragment stage writes.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub srgb: bool,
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
    /// A texture the runtime draws every frame that needs it, before the objects that sample
    /// it (a render target).
    Rendered(Rendered),
    /// The source as sRGB-encoded colour (`GL_SRGB8_ALPHA8`): decoded when sampled, its mip
    /// chain filtered in linear light. Overrides the effect's declaration for its unit.
    Srgb(Box<TextureSource>),
    /// The source sampled as stored (`GL_RGBA8`), whatever the effect declares for its unit:
    /// data such as normal, height and gloss maps.
    Stored(Box<TextureSource>),
}

/// What a [`TextureSource::Rendered`] texture holds.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum Rendered {
    /// A dynamic environment map: the six faces of a cube map (`size`² each) rendered from
    /// `object`'s centre, with the sky box and the scene's other objects (and `object` itself
    /// unless `exclude_self`), in GL's cube-face orientations. Mirrors that see each other form
    /// a cycle: each frame their maps are drawn `depth + 1` times in turn (bounces), each time
    /// seeing the others' maps of the bounce before; at depth 0 a mirror seen in another one
    /// shows the scene's clear colour.
    CubeFrom {
        object: String,
        size: u32,
        #[serde(default = "yes")]
        exclude_self: bool,
        #[serde(default)]
        depth: u32,
    },
    /// A 2D render target: the scene as `camera` sees it, `size` (width, height) texels (a
    /// security camera's screen, a planar mirror's view). The objects that sample it are left
    /// out of it (they would read the texture being drawn).
    View { camera: Camera, size: (u32, u32) },
    /// A shadow map: the depth of the scene seen from light `light` (its position in `lights`),
    /// looking at `target` with a `fov_y`° square view, `size`² texels. Every object but the sky
    /// box is drawn into it, with a depth-only pipeline of the runtime's own (so an object may
    /// sample the map it casts into). Effects read the light's view as `LightWorldToClip(n)`.
    DepthFrom {
        light: u32,
        size: u32,
        #[serde(default)]
        target: (f32, f32, f32),
        #[serde(default = "shadow_fov")]
        fov_y: f32,
        #[serde(default = "near")]
        near: f32,
        #[serde(default = "far")]
        far: f32,
    },
    /// A light map: `object`'s diffuse lighting from the scene's lights (plus `ambient`) baked
    /// into `size`² texels of its light-map layout (the mesh's `TexCoord1`), drawn once and kept
    /// while the lights and the object stay where they are. Effects multiply it in
    /// (`light_map`).
    LightMap {
        object: String,
        size: u32,
        #[serde(default)]
        ambient: (f32, f32, f32),
    },
}

fn shadow_fov() -> f32 {
    90.0
}

impl Rendered {
    /// The camera a view or a shadow map is drawn with (a cube map has six).
    pub fn camera(&self, lights: &[Light]) -> Option<Camera> {
        match self {
            Rendered::CubeFrom { .. } | Rendered::LightMap { .. } => None,
            Rendered::View { camera, .. } => Some(*camera),
            Rendered::DepthFrom {
                light,
                target,
                fov_y,
                near,
                far,
                ..
            } => {
                let position = lights.get(*light as usize)?.position;
                let along = glam::Vec3::from(*target) - glam::Vec3::from(position);
                // Straight down (or up) the light looks along y: then z is up.
                let up = if along.normalize_or_zero().y.abs() > 0.999 {
                    (0.0, 0.0, 1.0)
                } else {
                    (0.0, 1.0, 0.0)
                };
                Some(Camera {
                    position,
                    target: *target,
                    direction: None,
                    up,
                    fov_y: *fov_y,
                    near: *near,
                    far: *far,
                })
            }
        }
    }
}

/// Largest side of a rendered texture.
pub const MAX_RENDERED_SIZE: u32 = 4096;
/// Most bounces a cycle of dynamic environment maps takes.
pub const MAX_DEPTH: u32 = 8;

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
            TextureSource::Depth(source)
            | TextureSource::Srgb(source)
            | TextureSource::Stored(source) => source.files(),
            TextureSource::Rendered(_) => Vec::new(),
        }
    }

    /// The source without its colour-space declaration.
    pub fn undeclared(&self) -> &TextureSource {
        match self {
            TextureSource::Srgb(s) | TextureSource::Stored(s) => s.undeclared(),
            s => s,
        }
    }

    /// The base level(s) it describes, sampled as stored; file names are relative to `dir`.
    ///
    /// # Errors
    /// A file cannot be read or decoded, or a procedural size is out of range.
    pub fn load(&self, dir: &Path) -> Result<Texels> {
        self.load_in(dir, false)
    }

    /// The base level(s) it describes in the colour space its declaration gives, `srgb` where
    /// it declares none (the effect's declaration for the unit).
    ///
    /// # Errors
    /// As [`TextureSource::load`].
    pub fn load_in(&self, dir: &Path, srgb: bool) -> Result<Texels> {
        let mut texels = match self {
            TextureSource::Srgb(source) => return source.load_in(dir, true),
            TextureSource::Stored(source) => return source.load_in(dir, false),
            // Procedural texels hold what the shader reads back, in either space.
            TextureSource::Procedural(p) => return p.generate_in(srgb),
            TextureSource::Depth(source) => return Ok(source.load_in(dir, false)?.into_depth()),
            _ => self.load_stored(dir)?,
        };
        texels.srgb = srgb;
        Ok(texels)
    }

    fn load_stored(&self, dir: &Path) -> Result<Texels> {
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
                    .map(|l| l.load_stored(dir))
                    .collect::<Result<Vec<_>>>()?;
                Texels::new_array(loaded, dir)?
            }
            TextureSource::Depth(source)
            | TextureSource::Srgb(source)
            | TextureSource::Stored(source) => source.load_stored(dir)?,
            TextureSource::Rendered(_) => {
                return Err(Error::Invalid {
                    message: "a rendered texture is drawn on the GPU, not loaded (the reference renderer traces what it shows)".into(),
                });
            }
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
    /// How the object moves with the scene's time (`effectc render --frames N --time T`);
    /// applied after `transform`.
    #[serde(default)]
    pub motion: Option<Motion>,
}

fn yes() -> bool {
    true
}

/// An object's movement over time, in seconds: a turn about an axis through a point, once per
/// `period` (negative: the other way).
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum Motion {
    /// About the world axis through `centre`: the object travels round it.
    Orbit {
        centre: (f32, f32, f32),
        axis: (f32, f32, f32),
        period: f32,
    },
    /// About an axis through the object's own origin.
    Spin { axis: (f32, f32, f32), period: f32 },
}

impl Motion {
    fn numbers(&self) -> Vec<f32> {
        match *self {
            Motion::Orbit {
                centre,
                axis,
                period,
            } => vec![centre.0, centre.1, centre.2, axis.0, axis.1, axis.2, period],
            Motion::Spin { axis, period } => vec![axis.0, axis.1, axis.2, period],
        }
    }
}

impl Object {
    /// Model to world at time `t` (seconds): its transform, then its motion.
    pub fn model_at(&self, t: f32) -> Mat4 {
        let m = self.transform.matrix();
        let turn = |axis: (f32, f32, f32), period: f32| {
            let axis = glam::Vec3::from(axis).normalize_or(glam::Vec3::Y);
            // In f64 so that a long sequence does not lose the angle's precision.
            let angle = (f64::from(t) / f64::from(period)).fract() * std::f64::consts::TAU;
            Mat4::from_axis_angle(axis, angle as f32)
        };
        match self.motion {
            None => m,
            Some(Motion::Orbit {
                centre,
                axis,
                period,
            }) => {
                let c = glam::Vec3::from(centre);
                Mat4::from_translation(c) * turn(axis, period) * Mat4::from_translation(-c) * m
            }
            Some(Motion::Spin { axis, period }) => {
                let origin = m.transform_point3(glam::Vec3::ZERO);
                Mat4::from_translation(origin)
                    * turn(axis, period)
                    * Mat4::from_translation(-origin)
                    * m
            }
        }
    }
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
    /// Whether anything samples a rendered texture (a pass), which only a GPU can draw.
    pub fn has_rendered_textures(&self) -> bool {
        let rendered = |t: &TextureSource| matches!(t, TextureSource::Rendered(_));
        self.skybox.as_ref().is_some_and(|s| rendered(&s.texture))
            || self
                .objects
                .iter()
                .any(|o| o.textures.values().any(rendered))
    }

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
        for o in &self.objects {
            for (unit, t) in &o.textures {
                if matches!(t, TextureSource::Srgb(_) | TextureSource::Stored(_))
                    && matches!(
                        t.undeclared(),
                        TextureSource::Rendered(_) | TextureSource::Depth(_)
                    )
                {
                    return Err(format!(
                        "object `{}`, unit {unit}: `Srgb(…)` and `Stored(…)` declare a colour texture's space; a rendered texture is stored as drawn and a depth texture holds numbers",
                        o.name
                    ));
                }
            }
        }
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
            if let Some(m) = &o.motion {
                let n = m.numbers();
                finite(&format!("the motion of object `{}`", o.name), &n)?;
                if n.last().is_some_and(|p| *p == 0.0) {
                    return Err(format!(
                        "the motion of object `{}` has a period of 0",
                        o.name
                    ));
                }
            }
            for (unit, source) in &o.textures {
                if let TextureSource::Rendered(r) = source {
                    self.check_rendered(r)
                        .map_err(|e| format!("object `{}`, unit {unit}: {e}", o.name))?;
                }
            }
        }
        Ok(())
    }

    fn check_rendered(&self, r: &Rendered) -> std::result::Result<(), String> {
        match r {
            Rendered::CubeFrom {
                object,
                size,
                exclude_self,
                depth,
            } => {
                let Some(from) = self.objects.iter().find(|o| &o.name == object) else {
                    return Err(format!(
                        "`CubeFrom` names the object `{object}`, which the scene does not have"
                    ));
                };
                if !(1..=MAX_RENDERED_SIZE).contains(size) {
                    return Err(format!(
                        "a cube map of {size}² faces; sizes are 1 to {MAX_RENDERED_SIZE}"
                    ));
                }
                if *depth > MAX_DEPTH {
                    return Err(format!("depth {depth}; at most {MAX_DEPTH} bounces"));
                }
                if !exclude_self
                    && from
                        .textures
                        .values()
                        .any(|t| t == &TextureSource::Rendered(r.clone()))
                {
                    return Err(format!(
                        "`{object}` samples the cube map rendered from it while it is drawn into it: set `exclude_self: true`"
                    ));
                }
                Ok(())
            }
            Rendered::DepthFrom { light, size, .. } => {
                if *light as usize >= self.lights.len() {
                    return Err(format!(
                        "`DepthFrom` names light {light}; the scene has {}",
                        self.lights.len()
                    ));
                }
                if !(1..=MAX_RENDERED_SIZE).contains(size) {
                    return Err(format!(
                        "a shadow map of {size}²; sizes are 1 to {MAX_RENDERED_SIZE}"
                    ));
                }
                let Some(camera) = r.camera(&self.lights) else {
                    return Err("the shadow map's light has no position".into());
                };
                let probe = SceneFile {
                    camera,
                    objects: Vec::new(),
                    ..self.clone()
                };
                probe
                    .validate()
                    .map_err(|e| format!("the shadow map's {e}"))
            }
            Rendered::View { camera, size } => {
                let (w, h) = *size;
                let sizes = 1..=MAX_RENDERED_SIZE;
                if !sizes.contains(&w) || !sizes.contains(&h) {
                    return Err(format!(
                        "a view of {w}×{h}; sizes are 1 to {MAX_RENDERED_SIZE}"
                    ));
                }
                // The rules of the scene's own camera.
                let probe = SceneFile {
                    camera: *camera,
                    objects: Vec::new(),
                    ..self.clone()
                };
                probe.validate().map_err(|e| format!("the view's {e}"))
            }
            Rendered::LightMap {
                object,
                size,
                ambient,
            } => {
                if !self.objects.iter().any(|o| &o.name == object) {
                    return Err(format!(
                        "`LightMap` names the object `{object}`, which the scene does not have"
                    ));
                }
                if !(1..=MAX_RENDERED_SIZE).contains(size) {
                    return Err(format!(
                        "a light map of {size}²; sizes are 1 to {MAX_RENDERED_SIZE}"
                    ));
                }
                let a = [ambient.0, ambient.1, ambient.2];
                if a.iter().all(|x| x.is_finite()) {
                    Ok(())
                } else {
                    Err(format!("the light map's ambient must be finite, not {a:?}"))
                }
            }
        }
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
