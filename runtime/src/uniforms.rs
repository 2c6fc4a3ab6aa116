//! Uniform values, set by name and checked against the bundle's reflected std140 layout, and
//! the semantics the runtime fills from the scene (camera, model, lights).
//!
//! Consumes the bundle's [`UniformBlock`] and values; produces the bytes of the uniform buffer.

use effectc_compiler::bundle::{UniformBlock, UniformMember};
use effectc_compiler::effect::{
    FogField, LightField, LightProductField, MaterialField, UniformSemantic, Value,
};
use glam::{Mat3, Mat4, Vec3, Vec4};

use crate::error::{Error, Result};

/// What the scene knows that semantics are filled from.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub model_to_world: Mat4,
    /// Already rotation-only where the effect asks for it.
    pub world_to_view: Mat4,
    pub view_to_clip: Mat4,
    pub camera_position: Vec3,
    pub lights: [(Vec3, Vec3); 2],
    /// World to the clip space of each light's shadow map (`LightWorldToClip(n)`).
    pub light_world_to_clip: [Mat4; 2],
    pub time: f32,
    pub viewport: (f32, f32),
    /// The drawn object's material, for GL's `gl_FrontMaterial`.
    pub material: Material,
}

/// An object's material as GL's fixed function kept it (`glMaterial`): RGBA colours and the
/// specular exponent. The default is GL's initial material.
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct Material {
    pub ambient: (f32, f32, f32, f32),
    pub diffuse: (f32, f32, f32, f32),
    pub specular: (f32, f32, f32, f32),
    pub emission: (f32, f32, f32, f32),
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: (0.2, 0.2, 0.2, 1.0),
            diffuse: (0.8, 0.8, 0.8, 1.0),
            specular: (0.0, 0.0, 0.0, 1.0),
            emission: (0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

/// WebGPU's clip depth (0 ≤ z ≤ w) to GL's (−w ≤ z ≤ w): z ↦ 2z − w.
pub const GL_FROM_WEBGPU_DEPTH: glam::Mat4 = glam::Mat4::from_cols(
    glam::Vec4::X,
    glam::Vec4::Y,
    glam::Vec4::new(0.0, 0.0, 2.0, 0.0),
    glam::Vec4::new(0.0, 0.0, -1.0, 1.0),
);

/// The state one draw's semantics are filled from: the frame's, with the draw's own model
/// matrix and material, a rotation-only view for a sky box, and GL's clip depth where its
/// vertex stage expects it.
pub fn draw_state(
    frame_state: &Frame,
    bundle: &effectc_compiler::Bundle,
    model_to_world: glam::Mat4,
    material: Material,
) -> Frame {
    let mut state = *frame_state;
    state.model_to_world = model_to_world;
    state.material = material;
    if bundle.view == effectc_compiler::effect::ViewMode::RotationOnly {
        state.world_to_view.w_axis = glam::Vec4::W;
    }
    if bundle.clip_depth == effectc_compiler::effect::ClipDepth::Gl {
        // z_gl = 2 z − w: the GL-style projection a ported program would build; the vertex
        // stage maps it back to WebGPU's range.
        state.view_to_clip = GL_FROM_WEBGPU_DEPTH * state.view_to_clip;
        state.light_world_to_clip = state.light_world_to_clip.map(|m| GL_FROM_WEBGPU_DEPTH * m);
    }
    state
}

/// GL's `gl_LightModel.ambient` default.
const LIGHT_MODEL_AMBIENT: Vec4 = Vec4::new(0.2, 0.2, 0.2, 1.0);

impl Frame {
    /// Light `i` as GL's `gl_LightSource[i]` holds it: a scene light is a point light of its
    /// colour (diffuse and specular), at its position in eye space; a light the scene lacks has
    /// GL's defaults for lights 1–7 (black, directional along +z).
    fn gl_light(&self, i: usize, field: LightField) -> Value {
        let scene = self.lights.get(i).filter(|l| l.1 != Vec3::ZERO);
        let (position, color) = match scene {
            Some((p, c)) => (self.world_to_view * p.extend(1.0), c.extend(1.0)),
            None => (Vec4::new(0.0, 0.0, 1.0, 0.0), Vec4::new(0.0, 0.0, 0.0, 1.0)),
        };
        let v4 = |v: Vec4| Value::Vec4(v.into());
        match field {
            LightField::Ambient => v4(Vec4::new(0.0, 0.0, 0.0, 1.0)),
            LightField::Diffuse | LightField::Specular => v4(color),
            LightField::Position => v4(position),
            // GL's half vector for an infinite viewer: the light direction plus +z, normalised.
            LightField::HalfVector => {
                let to_light = position.truncate().normalize_or_zero();
                v4((to_light + Vec3::Z).normalize_or_zero().extend(1.0))
            }
            LightField::SpotDirection => Value::Vec3((0.0, 0.0, -1.0)),
            LightField::SpotExponent => Value::Float(0.0),
            LightField::SpotCutoff => Value::Float(180.0),
            LightField::SpotCosCutoff => Value::Float(-1.0),
            LightField::ConstantAttenuation => Value::Float(1.0),
            LightField::LinearAttenuation | LightField::QuadraticAttenuation => Value::Float(0.0),
        }
    }

    fn gl_material(&self, field: MaterialField) -> Value {
        let m = &self.material;
        match field {
            MaterialField::Emission => Value::Vec4(m.emission),
            MaterialField::Ambient => Value::Vec4(m.ambient),
            MaterialField::Diffuse => Value::Vec4(m.diffuse),
            MaterialField::Specular => Value::Vec4(m.specular),
            MaterialField::Shininess => Value::Float(m.shininess),
        }
    }

    fn gl_light_product(&self, i: usize, field: LightProductField) -> Value {
        let vec = |v: Value| match v {
            Value::Vec4(t) => Vec4::from(t),
            _ => Vec4::ZERO,
        };
        let (material, light) = match field {
            LightProductField::Ambient => (MaterialField::Ambient, LightField::Ambient),
            LightProductField::Diffuse => (MaterialField::Diffuse, LightField::Diffuse),
            LightProductField::Specular => (MaterialField::Specular, LightField::Specular),
        };
        let product = vec(self.gl_material(material)) * vec(self.gl_light(i, light));
        Value::Vec4(product.into())
    }
}

/// The uniform block of one draw: bytes laid out as the bundle says.
#[derive(Clone, Debug)]
pub struct Uniforms {
    effect: String,
    members: Vec<UniformMember>,
    bytes: Vec<u8>,
}

impl Uniforms {
    /// A block holding every member's default (zero where none is given).
    pub fn new(effect: &str, block: Option<&UniformBlock>) -> Uniforms {
        let mut u = Uniforms {
            effect: effect.into(),
            members: block.map(|b| b.members.clone()).unwrap_or_default(),
            bytes: vec![0; block.map_or(0, |b| b.size as usize)],
        };
        for m in u.members.clone() {
            if let Some(v) = &m.default {
                // A default of the wrong type was already rejected by the compiler.
                let _ = u.write(&m, v);
            }
        }
        u
    }

    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// Whether the effect has a uniform of this name.
    pub fn has(&self, name: &str) -> bool {
        self.members.iter().any(|m| m.name == name)
    }

    /// Sets a uniform by its GLSL name (`frequency`, `light.color`, `weights[2]`).
    ///
    /// # Errors
    /// The effect has no such uniform, or it has another type.
    pub fn set(&mut self, name: &str, value: &Value) -> Result<()> {
        let (base, index) = split_index(name);
        let Some(m) = self.members.iter().find(|m| m.name == base).cloned() else {
            let names: Vec<&str> = self.members.iter().map(|m| m.name.as_str()).collect();
            return Err(Error::UnknownUniform {
                effect: self.effect.clone(),
                name: name.into(),
                hint: if names.is_empty() {
                    " (it has no uniforms)".into()
                } else {
                    format!(" (it has: {})", names.join(", "))
                },
            });
        };
        let mut m = m;
        match (index, m.array) {
            (Some(i), Some(a)) if i < a.count => {
                m.offset += i * a.stride;
                m.array = None;
            }
            (Some(i), Some(a)) => {
                return Err(Error::UnknownUniform {
                    effect: self.effect.clone(),
                    name: name.into(),
                    hint: format!(
                        " (`{base}` has {} elements; index {i} is past the end)",
                        a.count
                    ),
                });
            }
            (Some(_), None) => {
                return Err(Error::UniformType {
                    effect: self.effect.clone(),
                    name: name.into(),
                    expected: format!("{} (not an array)", m.ty),
                    found: "an index".into(),
                });
            }
            (None, Some(a)) => {
                return Err(Error::UniformType {
                    effect: self.effect.clone(),
                    name: name.into(),
                    expected: format!("{}[{}] (set its elements as `{base}[i]`)", m.ty, a.count),
                    found: value.glsl_type().into(),
                });
            }
            (None, None) => {}
        }
        self.write(&m, value)
    }

    fn write(&mut self, m: &UniformMember, value: &Value) -> Result<()> {
        write(&mut self.bytes, &self.effect, m, value)
    }

    /// Fills every member that has a semantic from the frame's state.
    pub fn fill_semantics(&mut self, f: &Frame) {
        let normal = Mat3::from_mat4(f.model_to_world).inverse().transpose();
        for m in &self.members {
            let Some(s) = m.semantic else { continue };
            let mat4 = |x: Mat4| Value::Mat4(x.to_cols_array());
            // Semantics over GL's arrays fill every element.
            let per_element: Option<Box<dyn Fn(usize) -> Value>> = match s {
                UniformSemantic::TextureMatrix => Some(Box::new(|_| mat4(Mat4::IDENTITY))),
                UniformSemantic::GlLight(field) => Some(Box::new(move |i| f.gl_light(i, field))),
                UniformSemantic::GlLightProduct(field) => {
                    Some(Box::new(move |i| f.gl_light_product(i, field)))
                }
                _ => None,
            };
            if let Some(element) = per_element {
                let (count, stride) = m.array.map_or((1, 0), |a| (a.count, a.stride));
                for i in 0..count {
                    let mut at = m.clone();
                    at.offset = m.offset + i * stride;
                    let _ = write(&mut self.bytes, &self.effect, &at, &element(i as usize));
                }
                continue;
            }
            let v = match s {
                UniformSemantic::ViewNormalMatrix => {
                    let model_to_view = f.world_to_view * f.model_to_world;
                    Value::Mat3(
                        Mat3::from_mat4(model_to_view)
                            .inverse()
                            .transpose()
                            .to_cols_array(),
                    )
                }
                UniformSemantic::GlLightModelAmbient => Value::Vec4(LIGHT_MODEL_AMBIENT.into()),
                UniformSemantic::GlMaterial(field) => f.gl_material(field),
                // GL's initial fog state (scenes set no fog).
                UniformSemantic::GlFog(field) => match field {
                    FogField::Color => Value::Vec4((0.0, 0.0, 0.0, 0.0)),
                    FogField::Density | FogField::End | FogField::Scale => Value::Float(1.0),
                    FogField::Start => Value::Float(0.0),
                },
                UniformSemantic::GlLightModelProduct => {
                    let m = &f.material;
                    let scene =
                        Vec4::from(m.emission) + Vec4::from(m.ambient) * LIGHT_MODEL_AMBIENT;
                    Value::Vec4((scene.x, scene.y, scene.z, m.diffuse.3))
                }
                UniformSemantic::TextureMatrix
                | UniformSemantic::GlLight(_)
                | UniformSemantic::GlLightProduct(_) => continue,
                UniformSemantic::ModelToWorld => mat4(f.model_to_world),
                UniformSemantic::WorldToView => mat4(f.world_to_view),
                UniformSemantic::ViewToClip => mat4(f.view_to_clip),
                UniformSemantic::ModelToView => mat4(f.world_to_view * f.model_to_world),
                UniformSemantic::ModelToClip => {
                    mat4(f.view_to_clip * f.world_to_view * f.model_to_world)
                }
                UniformSemantic::WorldToClip => mat4(f.view_to_clip * f.world_to_view),
                UniformSemantic::NormalMatrix if m.ty == "mat4" => mat4(Mat4::from_mat3(normal)),
                UniformSemantic::NormalMatrix => Value::Mat3(normal.to_cols_array()),
                UniformSemantic::CameraPosition => Value::Vec3(f.camera_position.into()),
                UniformSemantic::LightPosition(i) => {
                    Value::Vec3(f.lights.get(i as usize).map_or(Vec3::ZERO, |l| l.0).into())
                }
                UniformSemantic::LightColor(i) => {
                    Value::Vec3(f.lights.get(i as usize).map_or(Vec3::ZERO, |l| l.1).into())
                }
                UniformSemantic::LightWorldToClip(i) => Value::Mat4(
                    f.light_world_to_clip
                        .get(i as usize)
                        .copied()
                        .unwrap_or(Mat4::IDENTITY)
                        .to_cols_array(),
                ),
                UniformSemantic::Time => Value::Float(f.time),
                UniformSemantic::Viewport if m.ty == "vec4" => {
                    Value::Vec4((0.0, 0.0, f.viewport.0, f.viewport.1))
                }
                UniformSemantic::Viewport => Value::Vec2(f.viewport),
            };
            // The compiler checked each semantic's type; a mismatch leaves the default.
            let _ = write(&mut self.bytes, &self.effect, m, &v);
        }
    }
}

/// Stores `value` at the member's offset, if it has the member's type.
fn write(bytes: &mut [u8], effect: &str, m: &UniformMember, value: &Value) -> Result<()> {
    let mismatch = || Error::UniformType {
        effect: effect.into(),
        name: m.name.clone(),
        expected: m.ty.clone(),
        found: value.glsl_type().into(),
    };
    // Matrices are stored column by column, each column padded
    // to 16 bytes (std140).
    let words: Vec<u32> = match (m.ty.as_str(), value) {
        ("float", Value::Float(f)) => vec![f.to_bits()],
        ("int", Value::Int(i)) => vec![*i as u32],
        ("uint", Value::UInt(u)) => vec![*u],
        ("bool", Value::Bool(b)) => vec![u32::from(*b)],
        ("vec2", Value::Vec2((a, b))) => [*a, *b].map(f32::to_bits).to_vec(),
        ("vec3", Value::Vec3((a, b, c))) => [*a, *b, *c].map(f32::to_bits).to_vec(),
        ("vec4", Value::Vec4((a, b, c, d))) => [*a, *b, *c, *d].map(f32::to_bits).to_vec(),
        ("mat3", Value::Mat3(cols)) => {
            let mut w = Vec::with_capacity(12);
            for c in cols.chunks_exact(3) {
                w.extend([c[0], c[1], c[2], 0.0].map(f32::to_bits));
            }
            w.truncate(11);
            w
        }
        ("mat4", Value::Mat4(cols)) => cols.map(f32::to_bits).to_vec(),
        _ => return Err(mismatch()),
    };
    let len = bytes.len();
    let start = m.offset as usize;
    let end = start + words.len() * 4;
    let Some(dst) = bytes.get_mut(start..end) else {
        return Err(Error::Invalid {
            message: format!(
                "effect `{}`: uniform `{}` at {start}..{end} lies outside its {}-byte block",
                effect, m.name, len
            ),
        });
    };
    for (chunk, w) in dst.chunks_exact_mut(4).zip(words) {
        chunk.copy_from_slice(&w.to_le_bytes());
    }
    Ok(())
}

/// `weights[2]` → (`weights`, Some(2)); a struct path (`lights[1].color`) is a member name of
/// its own and stays whole.
fn split_index(name: &str) -> (&str, Option<u32>) {
    if let Some(open) = name.rfind('[')
        && name.ends_with(']')
        && !name[open..].contains('.')
        && let Ok(i) = name[open + 1..name.len() - 1].parse()
    {
        return (&name[..open], Some(i));
    }
    (name, None)
}
