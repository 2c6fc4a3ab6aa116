//! The effect file: what an effect declares besides its GLSL — texture units and sampler state,
//! uniform defaults and semantics, vertex attribute semantics, render state and view mode.
//!
//! Consumes the RON text of `NAME.ron`; produces an [`Effect`] plus a [`Locator`] that finds the
//! byte span of any declared entry, so later stages can point their diagnostics into the file.
//! Unknown or misspelled fields are errors with line and column (`deny_unknown_fields`).

mod locate;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

pub use locate::Locator;

use crate::diag::{Code, Diagnostic, FileId, Span};

/// A whole effect file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Effect {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub vertex: StageSource,
    pub fragment: StageSource,
    /// Keyed by the sampler uniform's name (`"material.diffuse"` for a sampler in a struct).
    #[serde(default)]
    pub textures: BTreeMap<String, TextureDecl>,
    #[serde(default)]
    pub uniforms: BTreeMap<String, UniformDecl>,
    /// Vertex input name → semantic.
    #[serde(default)]
    pub attributes: BTreeMap<String, AttributeSemantic>,
    #[serde(default)]
    pub render: RenderState,
    #[serde(default)]
    pub view: ViewMode,
    /// Optional features: name → description. An enabled feature is `#define NAME 1`.
    #[serde(default)]
    pub features: BTreeMap<String, String>,
    /// What to do with a derivative operation in non-uniform control flow.
    #[serde(default)]
    pub uniformity: Uniformity,
    /// The clip-space depth range the vertex stage writes; by default GL's for a GLSL vertex
    /// stage, WebGPU's for a WGSL one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clip_depth: Option<ClipDepth>,
    /// The entry point of a WGSL or SPIR-V stage whose module holds several of its stage.
    #[serde(default, skip_serializing_if = "EntryPoints::is_empty")]
    pub entry_points: EntryPoints,
    /// Where a WGSL or SPIR-V stage's textures, samplers and uniform buffer are bound.
    #[serde(default)]
    pub bindings: Bindings,
}

/// Where a WGSL or SPIR-V stage's resources are bound (a GLSL stage's always follow the model).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum Bindings {
    /// Moved to effectc's binding model: the block at group 0, binding 0; unit *u*'s texture
    /// and sampler at group 1, bindings 2*u* and 2*u* + 1.
    #[default]
    Model,
    /// Kept as the stage writes them (`@group`/`@binding`, `set`/`binding`), and described so in
    /// the bundle; the stages must agree, and no two resources may share a slot (E0146).
    AsWritten,
}

/// Entry point names, by stage.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EntryPoints {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertex: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fragment: Option<String>,
}

impl EntryPoints {
    pub fn is_empty(&self) -> bool {
        self.vertex.is_none() && self.fragment.is_none()
    }

    pub fn of(&self, stage: crate::Stage) -> Option<&str> {
        match stage {
            crate::Stage::Vertex => self.vertex.as_deref(),
            crate::Stage::Fragment => self.fragment.as_deref(),
        }
    }
}

/// The depth range of clip space that a vertex stage writes and its projection uniforms hold.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum ClipDepth {
    /// OpenGL's: −w ≤ z ≤ w. The GLSL vertex stage ends with `z = (z + w) / 2` (as ANGLE does),
    /// and the runtime's `ViewToClip`, `ModelToClip` and `WorldToClip` hold GL-style matrices, so
    /// a ported program's own projection matrices work unchanged.
    Gl,
    /// WebGPU's: 0 ≤ z ≤ w. Written as is.
    #[default]
    WebGpu,
}

/// What to do with a derivative operation (implicit-level texture sampling, `dFdx`) that may run
/// in non-uniform control flow, which WebGPU forbids and classic GLSL allows.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum Uniformity {
    /// Warn (W0030) and write `diagnostic(off, derivative_uniformity);` into the stage's WGSL.
    #[default]
    Relaxed,
    /// Refuse the effect (W0030 as an error).
    Strict,
}

/// Where a stage's source comes from.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub enum StageSource {
    /// A file relative to the effect file; `.wgsl` files are WGSL, `.spv` files SPIR-V, anything
    /// else GLSL.
    File(String),
    /// Inline GLSL.
    Glsl(String),
    /// Inline WGSL.
    Wgsl(String),
    /// A SPIR-V file relative to the effect file (whatever its extension).
    Spirv(String),
}

/// The shading language of a stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    Glsl,
    Wgsl,
    Spirv,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TextureDecl {
    /// The texture unit, as given to `glUniform1i`.
    pub unit: u32,
    #[serde(default)]
    pub kind: TextureKind,
    /// Whether the bound texture has a full mip chain.
    #[serde(default = "yes")]
    pub mipmaps: bool,
    #[serde(default)]
    pub sampler: SamplerState,
    /// Whether the texture holds sRGB-encoded colour, decoded to linear when sampled and
    /// filtered in linear light (GL's `GL_SRGB8_ALPHA8`). Off by default, as in OpenGL: a
    /// `GL_RGBA8` texture is sampled as stored, which is what classic shaders expect and what
    /// data (normal, height, gloss and light maps) must always be. A scene may override it
    /// per texture (`Srgb(…)`, `Stored(…)`).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub srgb: bool,
    /// Present only in variants with this feature enabled (`"!NAME"`: disabled).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feature: Option<String>,
    /// The globals a WGSL or SPIR-V stage binds this texture with, when they are not called
    /// `NAME_texture` and `NAME_sampler`.
    #[serde(default, skip_serializing_if = "TextureNames::is_empty")]
    pub names: TextureNames,
}

/// A texture's global variables in a WGSL or SPIR-V stage.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TextureNames {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub texture: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sampler: Option<String>,
}

impl TextureNames {
    pub fn is_empty(&self) -> bool {
        self.texture.is_none() && self.sampler.is_none()
    }
}

/// Whether an entry tagged `feature` (`"NAME"` or `"!NAME"`) is present with these features.
pub fn feature_active(
    feature: &Option<String>,
    enabled: &std::collections::BTreeSet<String>,
) -> bool {
    match feature.as_deref() {
        None => true,
        Some(f) => match f.strip_prefix('!') {
            Some(name) => !enabled.contains(name),
            None => enabled.contains(f),
        },
    }
}

/// The feature name of a tag, without its `!`.
pub fn feature_name(feature: &str) -> &str {
    feature.strip_prefix('!').unwrap_or(feature)
}

fn yes() -> bool {
    true
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum TextureKind {
    #[default]
    Tex2D,
    Cube,
    /// A 2D array texture (`sampler2DArray`; the runtime loads its layers from a list).
    Tex2DArray,
    /// Depth textures, sampled with a comparison (`sampler2DShadow`, `samplerCubeShadow`,
    /// `sampler2DArrayShadow`).
    Depth2D,
    DepthCube,
    Depth2DArray,
}

impl TextureKind {
    /// Whether the kind holds depth, sampled with a comparison.
    pub fn is_depth(self) -> bool {
        matches!(
            self,
            TextureKind::Depth2D | TextureKind::DepthCube | TextureKind::Depth2DArray
        )
    }

    /// The GLSL sampler type that samples this kind.
    pub fn glsl_sampler(self) -> &'static str {
        match self {
            TextureKind::Tex2D => "sampler2D",
            TextureKind::Cube => "samplerCube",
            TextureKind::Tex2DArray => "sampler2DArray",
            TextureKind::Depth2D => "sampler2DShadow",
            TextureKind::DepthCube => "samplerCubeShadow",
            TextureKind::Depth2DArray => "sampler2DArrayShadow",
        }
    }
}

/// OpenGL sampler state (glTexParameter).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SamplerState {
    pub wrap: Wrap,
    pub mag: MagFilter,
    pub min: MinFilter,
    /// Maximum anisotropy, 1 (off) to 16.
    pub anisotropy: u32,
    pub lod: LodClamp,
    /// The depth comparison of a depth texture's sampler (GL's `GL_TEXTURE_COMPARE_FUNC`);
    /// `LessEqual`, GL's default, when a depth kind gives none. Only depth kinds take one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compare: Option<CompareFunction>,
}

impl SamplerState {
    /// The comparison a sampler of this kind makes, if any.
    pub fn comparison(&self, kind: TextureKind) -> Option<CompareFunction> {
        kind.is_depth()
            .then(|| self.compare.unwrap_or(CompareFunction::LessEqual))
    }
}

impl Default for SamplerState {
    fn default() -> Self {
        SamplerState {
            wrap: Wrap::default(),
            mag: MagFilter::Linear,
            min: MinFilter::LinearMipmapLinear,
            anisotropy: 1,
            lod: LodClamp::default(),
            compare: None,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(deny_unknown_fields, default)]
pub struct Wrap {
    pub s: WrapMode,
    pub t: WrapMode,
    pub r: WrapMode,
}

impl Wrap {
    pub fn all(self, mode: WrapMode) -> bool {
        self.s == mode && self.t == mode && self.r == mode
    }
    pub fn any(self, mode: WrapMode) -> bool {
        self.s == mode || self.t == mode || self.r == mode
    }
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum WrapMode {
    #[default]
    Repeat,
    MirroredRepeat,
    ClampToEdge,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum MagFilter {
    Nearest,
    #[default]
    Linear,
}

/// The six GL minification filters, and elliptical weighted average filtering.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum MinFilter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    #[default]
    LinearMipmapLinear,
    /// Elliptical weighted average over the pixel's footprint (Heckbert 1989; Mavridis and
    /// Papaioannou 2011), in the shader: the compiler replaces the texture's implicit-derivative
    /// lookups with an injected function that takes `samples` trilinear probes along the
    /// footprint's major axis, Gaussian-weighted, at the level of its minor axis
    /// ([`MIN_EWA_SAMPLES`] to [`MAX_EWA_SAMPLES`]). The sampler itself is trilinear.
    Ewa {
        samples: u32,
    },
}

/// The fewest probes an [`MinFilter::Ewa`] takes.
pub const MIN_EWA_SAMPLES: u32 = 2;
/// The most probes an [`MinFilter::Ewa`] takes.
pub const MAX_EWA_SAMPLES: u32 = 32;

impl MinFilter {
    /// Whether the filter reads mip levels other than the base.
    pub fn uses_mipmaps(self) -> bool {
        !matches!(self, MinFilter::Nearest | MinFilter::Linear)
    }

    /// The probes of an elliptical weighted average; `None` for the hardware's filters.
    pub fn ewa_samples(self) -> Option<u32> {
        match self {
            MinFilter::Ewa { samples } => Some(samples),
            _ => None,
        }
    }

    /// The filter within a level.
    pub fn texel_filter(self) -> MagFilter {
        match self {
            MinFilter::Nearest
            | MinFilter::NearestMipmapNearest
            | MinFilter::NearestMipmapLinear => MagFilter::Nearest,
            _ => MagFilter::Linear,
        }
    }
}

impl TextureDecl {
    /// Whether every lookup reads the base level with one filter, whatever the level of detail:
    /// then sampling level 0 explicitly gives exactly what an implicit level would.
    pub fn reads_base_level_only(&self) -> bool {
        let s = &self.sampler;
        (!self.mipmaps || !s.min.uses_mipmaps())
            && s.min.texel_filter() == s.mag
            && s.anisotropy <= 1
            && s.lod.min <= 0.0
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct LodClamp {
    pub min: f32,
    pub max: f32,
}

impl Default for LodClamp {
    fn default() -> Self {
        // GL's defaults are -1000 and 1000; WebGPU clamps to [0, 32].
        LodClamp {
            min: 0.0,
            max: 32.0,
        }
    }
}

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct UniformDecl {
    /// The runtime fills the uniform from the scene (camera, model, lights).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub semantic: Option<UniformSemantic>,
    /// The value the uniform starts with.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default: Option<Value>,
    /// Present only in variants with this feature enabled (`"!NAME"`: disabled).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feature: Option<String>,
}

/// What the runtime fills a uniform with.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord)]
pub enum UniformSemantic {
    ModelToWorld,
    WorldToView,
    ViewToClip,
    ModelToView,
    ModelToClip,
    /// View-projection (`viewProjection`, `worldToProj` in ported code).
    WorldToClip,
    /// mat3: GL's `gl_NormalMatrix`, the inverse transpose of model-to-view's upper 3 × 3.
    ViewNormalMatrix,
    /// mat4 array: GL's `gl_TextureMatrix[n]`, identity (scenes set no texture matrix).
    TextureMatrix,
    /// Array over GL's 8 lights: a field of `gl_LightSource[n]`, from the scene's lights (eye
    /// space, as GL keeps them) and GL's defaults for the rest.
    GlLight(LightField),
    /// vec4: `gl_LightModel.ambient`, GL's default (0.2, 0.2, 0.2, 1).
    GlLightModelAmbient,
    /// A field of `gl_FrontMaterial` / `gl_BackMaterial`, from the object's material.
    GlMaterial(MaterialField),
    /// Array over GL's 8 lights: `gl_FrontLightProduct[n].field` (material × light).
    GlLightProduct(LightProductField),
    /// vec4: `gl_FrontLightModelProduct.sceneColor` (emission + ambient × model ambient).
    GlLightModelProduct,
    /// A field of `gl_Fog`: GL's defaults (colour 0, density 1, start 0, end 1, scale 1).
    GlFog(FogField),
    /// mat3: inverse transpose of the model-to-world rotation part.
    NormalMatrix,
    CameraPosition,
    LightPosition(u32),
    LightColor(u32),
    /// mat4: world to the clip space of light N's shadow map (a scene's
    /// `Rendered(DepthFrom(light: N, …))`), GL-style depth for a GL-clip-depth effect as
    /// `ViewToClip` is; identity where the scene has no such map.
    LightWorldToClip(u32),
    Time,
    Viewport,
}

/// A field of GL's `gl_LightSourceParameters`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord)]
pub enum LightField {
    Ambient,
    Diffuse,
    Specular,
    Position,
    HalfVector,
    SpotDirection,
    SpotExponent,
    SpotCutoff,
    SpotCosCutoff,
    ConstantAttenuation,
    LinearAttenuation,
    QuadraticAttenuation,
}

/// A field of GL's `gl_MaterialParameters`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord)]
pub enum MaterialField {
    Emission,
    Ambient,
    Diffuse,
    Specular,
    Shininess,
}

/// A field of GL's `gl_FogParameters`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord)]
pub enum FogField {
    Color,
    Density,
    Start,
    End,
    Scale,
}

/// A field of GL's `gl_LightProducts`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord)]
pub enum LightProductField {
    Ambient,
    Diffuse,
    Specular,
}

impl UniformSemantic {
    /// The GLSL type the semantic fills.
    pub fn glsl_type(self) -> &'static str {
        use UniformSemantic::*;
        match self {
            ViewNormalMatrix => "mat3",
            TextureMatrix => "mat4",
            GlLight(LightField::SpotDirection) => "vec3",
            GlLight(
                LightField::Ambient
                | LightField::Diffuse
                | LightField::Specular
                | LightField::Position
                | LightField::HalfVector,
            ) => "vec4",
            GlLight(_) => "float",
            GlMaterial(MaterialField::Shininess) => "float",
            GlFog(FogField::Color) => "vec4",
            GlFog(_) => "float",
            GlMaterial(_) | GlLightModelAmbient | GlLightProduct(_) | GlLightModelProduct => "vec4",
            ModelToWorld | WorldToView | ViewToClip | ModelToView | ModelToClip | WorldToClip
            | LightWorldToClip(_) => "mat4",
            NormalMatrix => "mat3",
            CameraPosition | LightPosition(_) | LightColor(_) => "vec3",
            Time => "float",
            Viewport => "vec2",
        }
    }

    pub fn is_lighting(self) -> bool {
        matches!(
            self,
            UniformSemantic::LightPosition(_) | UniformSemantic::LightColor(_)
        )
    }
}

/// A typed uniform value.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub enum Value {
    Float(f32),
    Int(i32),
    UInt(u32),
    Bool(bool),
    Vec2((f32, f32)),
    Vec3((f32, f32, f32)),
    Vec4((f32, f32, f32, f32)),
    /// Column-major; written `Mat3((…))` or `Mat3([…])`.
    Mat3(#[serde(deserialize_with = "floats")] [f32; 9]),
    /// Column-major; written `Mat4((…))` or `Mat4([…])`.
    Mat4(#[serde(deserialize_with = "floats")] [f32; 16]),
}

/// N floats from a RON tuple `(…)` (what serde makes of an array) or a list `[…]` (what people
/// write for a matrix).
fn floats<'de, D, const N: usize>(d: D) -> Result<[f32; N], D::Error>
where
    D: serde::Deserializer<'de>,
{
    struct Floats<const N: usize>;
    impl<'de, const N: usize> serde::de::Visitor<'de> for Floats<N> {
        type Value = [f32; N];
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            write!(f, "{N} numbers, as (…) or […]")
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<[f32; N], A::Error> {
            let mut out = [0.0; N];
            for (i, slot) in out.iter_mut().enumerate() {
                *slot = seq
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(i, &self))?;
            }
            if seq.next_element::<f32>()?.is_some() {
                return Err(serde::de::Error::invalid_length(N + 1, &self));
            }
            Ok(out)
        }
    }
    d.deserialize_any(Floats::<N>)
}

impl Value {
    pub fn glsl_type(&self) -> &'static str {
        match self {
            Value::Float(_) => "float",
            Value::Int(_) => "int",
            Value::UInt(_) => "uint",
            Value::Bool(_) => "bool",
            Value::Vec2(_) => "vec2",
            Value::Vec3(_) => "vec3",
            Value::Vec4(_) => "vec4",
            Value::Mat3(_) => "mat3",
            Value::Mat4(_) => "mat4",
        }
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum AttributeSemantic {
    Position,
    Normal,
    TexCoord,
    /// The mesh's second set: its light-map layout (its first set where it has none).
    TexCoord1,
    Tangent,
    Color,
    /// GL's `gl_MultiTexCoord2`–`7` (the mesh's first set of coordinates).
    TexCoord2,
    TexCoord3,
    TexCoord4,
    TexCoord5,
    TexCoord6,
    TexCoord7,
    /// GL's `gl_SecondaryColor`: (0, 0, 0, 1) unless a mesh has one.
    SecondaryColor,
    /// GL's `gl_FogCoord`: 0 unless a mesh has one.
    FogCoord,
}

impl AttributeSemantic {
    /// The semantic of texture coordinate set `n` (`gl_MultiTexCoordN`).
    pub fn tex_coord(n: u32) -> Option<AttributeSemantic> {
        use AttributeSemantic::*;
        Some(match n {
            0 => TexCoord,
            1 => TexCoord1,
            2 => TexCoord2,
            3 => TexCoord3,
            4 => TexCoord4,
            5 => TexCoord5,
            6 => TexCoord6,
            7 => TexCoord7,
            _ => return None,
        })
    }

    pub fn is_lighting(self) -> bool {
        matches!(self, AttributeSemantic::Normal | AttributeSemantic::Tangent)
    }
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RenderState {
    pub depth_test: bool,
    pub depth_compare: CompareFunction,
    pub depth_write: bool,
    pub cull: CullMode,
    pub blend: BlendMode,
    /// `GL_FRAMEBUFFER_SRGB` while this effect draws into the frame: whether its output is
    /// sRGB-encoded when stored. Unset, it is the scene's (`output: (srgb: …)`, off unless
    /// declared). The frame is sRGB-capable, as a GL default framebuffer usually is; rendered
    /// textures are RGBA8, where GL's switch does nothing, and ignore it.
    #[serde(skip_serializing_if = "FramebufferSrgb::is_scene")]
    pub framebuffer_srgb: FramebufferSrgb,
}

/// An effect's `GL_FRAMEBUFFER_SRGB`: the scene's, or switched on or off for its draws.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq, Hash)]
pub enum FramebufferSrgb {
    /// As the scene's frame is set (`output: (srgb: …)`).
    #[default]
    Scene,
    /// `glEnable(GL_FRAMEBUFFER_SRGB)`: the output is sRGB-encoded when stored.
    Enabled,
    /// `glDisable(GL_FRAMEBUFFER_SRGB)`: the output is stored as written.
    Disabled,
}

impl FramebufferSrgb {
    fn is_scene(&self) -> bool {
        *self == FramebufferSrgb::Scene
    }

    /// Whether a draw into the frame encodes, where the scene's frame encodes when `scene`.
    pub fn encodes(self, scene: bool) -> bool {
        match self {
            FramebufferSrgb::Scene => scene,
            FramebufferSrgb::Enabled => true,
            FramebufferSrgb::Disabled => false,
        }
    }
}

impl Default for RenderState {
    fn default() -> Self {
        RenderState {
            depth_test: true,
            depth_compare: CompareFunction::Less,
            depth_write: true,
            cull: CullMode::Back,
            blend: BlendMode::Opaque,
            framebuffer_srgb: FramebufferSrgb::Scene,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum CompareFunction {
    Never,
    #[default]
    Less,
    Equal,
    LessEqual,
    Greater,
    NotEqual,
    GreaterEqual,
    Always,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum CullMode {
    None,
    Front,
    #[default]
    Back,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum BlendMode {
    #[default]
    Opaque,
    Alpha,
    Additive,
    Premultiplied,
}

/// How the runtime builds the world-to-view matrix for this effect.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
pub enum ViewMode {
    #[default]
    Normal,
    /// The translation of world-to-view is zeroed (skyboxes: the sky never comes closer).
    RotationOnly,
}

/// Parses an effect file. `file` is the id of `text` in the diagnostics' sources.
///
/// # Errors
/// A RON syntax error, an unknown field or a wrong value type, with its position.
pub fn parse(text: &str, file: FileId) -> Result<Effect, Diagnostic> {
    // `implicit_some`: `semantic: WorldToView` rather than `semantic: Some(WorldToView)`.
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str::<Effect>(text)
        .map_err(|e| {
            let offset = offset_of(text, e.position.line, e.position.col);
            let end = offset + 1;
            Diagnostic::error(
                Code::InvalidEffect,
                format!("invalid effect file: {}", e.code),
            )
            .with_primary(Some(Span::new(file, offset..end.min(text.len()))), "here")
        })
}

/// Byte offset of a 1-based line and column (columns count characters).
fn offset_of(text: &str, line: usize, col: usize) -> usize {
    let mut offset = 0;
    for (i, l) in text.split_inclusive('\n').enumerate() {
        if i + 1 == line {
            let within: usize = l
                .chars()
                .take(col.saturating_sub(1))
                .map(char::len_utf8)
                .sum();
            return offset + within;
        }
        offset += l.len();
    }
    text.len()
}
