//! Every diagnostic code effectc reports: its name in the code, the code users see, its class
//! and what it means. The README's diagnostics table is this table (a test compares them), and
//! `effectc explain CODE` prints an entry.

use std::fmt;

/// What kind of problem a code reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Class {
    /// The input files themselves: reading, RON, size limits, confinement, the stage's name.
    Input,
    /// A rule of the effect: units, samplers, the stage interface, uniforms, attributes, features.
    Effect,
    /// A construct the shader language has but WebGPU has no equivalent for.
    Unsupported,
    /// Found by naga's frontend or validator, or by a target's writer.
    Naga,
    /// A warning about a domain pitfall (depth, wrapping, lighting, filtering, numerics).
    Lint,
    /// A bug in effectc or a dependency.
    Internal,
}

impl Class {
    pub fn describe(self) -> &'static str {
        match self {
            Class::Input => "input",
            Class::Effect => "effect rule",
            Class::Unsupported => "unsupported construct",
            Class::Naga => "naga",
            Class::Lint => "lint",
            Class::Internal => "internal",
        }
    }
}

macro_rules! codes {
    ($($name:ident = $code:literal, $class:ident, $doc:literal;)*) => {
        /// A diagnostic code (`E0101`, `W0002`, …).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum Code {
            $(#[doc = $doc] $name,)*
        }

        impl Code {
            /// Every code, in the README's order.
            pub const ALL: &'static [Code] = &[$(Code::$name,)*];

            /// The code as users see it: `E0101`.
            pub fn as_str(self) -> &'static str {
                match self { $(Code::$name => $code,)* }
            }

            pub fn class(self) -> Class {
                match self { $(Code::$name => Class::$class,)* }
            }

            /// What the code means, one line.
            pub fn doc(self) -> &'static str {
                match self { $(Code::$name => $doc,)* }
            }
        }
    };
}

codes! {
    InvalidEffect = "E0001", Input, "the effect file is not valid RON, has an unknown or misspelled field, a wrong value type, or a key given twice";
    Unreadable = "E0002", Input, "a file cannot be read (missing, not UTF-8, a missing `#include`)";
    UnknownStage = "E0003", Input, "a single shader's stage cannot be told from its file name";
    NoSuchStage = "E0004", Input, "a geometry, tessellation or compute shader";
    WrongStageFile = "E0005", Input, "a stage file named like the other stage";
    NoEntryPoint = "E0006", Input, "a WGSL or SPIR-V stage with no entry point of its stage, several and none chosen (`entry_points`), or the chosen one missing";
    Syntax = "E0010", Input, "GLSL syntax or preprocessor error (unterminated `#if` too)";
    TooLarge = "E0011", Input, "a file over its size limit";
    Limit = "E0012", Input, "a limit exceeded: nesting, tokens, a macro's expansion, `#include` expansions";
    InvalidSpirv = "E0013", Input, "a SPIR-V stage that is no SPIR-V module (truncated, a wrong magic number), or a combined image-sampler used in a way effectc cannot split";
    Outside = "E0030", Input, "a path outside the input's root folder (absolute, `..` above the root, a symlink leading out); nothing is opened";
    SamplerWithoutTexture = "E0101", Effect, "a sampler uniform with no texture in the effect file";
    TextureNotSampled = "E0102", Effect, "a texture declared in the effect that no stage samples";
    KindMismatch = "E0103", Effect, "texture kind vs sampler type (`Cube` sampled as `sampler2D`)";
    UnitTaken = "E0104", Effect, "two textures on one unit";
    TooManyUnits = "E0105", Effect, "a unit beyond WebGPU's 16 textures per stage, or a 17th texture in a shader alone";
    MipmapsMissing = "E0106", Effect, "a mipmapped min filter on a texture declared without mipmaps";
    AnisotropyRange = "E0107", Effect, "anisotropy outside 1–16";
    AnisotropyFilters = "E0108", Effect, "anisotropy above 1 with non-linear filters (WebGPU forbids it)";
    LodClamp = "E0109", Effect, "an LOD clamp outside 0 ≤ min ≤ max";
    CompareOnColor = "E0110", Effect, "a sampler comparison (`compare`) on a texture that is not a depth kind";
    EwaSampler = "E0111", Effect, "`min: Ewa(samples: N)` with N outside 2–32, on a texture that is not `Tex2D`, or with anisotropy above 1";
    VaryingNotWritten = "E0120", Effect, "a fragment input the vertex stage does not write";
    VaryingType = "E0121", Effect, "a varying whose type differs between the stages";
    VaryingInterpolation = "E0122", Effect, "a varying whose interpolation (`flat`, `smooth`, `noperspective`) differs";
    AttributeWithoutSemantic = "E0130", Effect, "a vertex input without a semantic in `attributes`";
    UniformType = "E0140", Effect, "a uniform whose default or semantic does not fit its GLSL type";
    UniformTwoTypes = "E0141", Effect, "a uniform declared with two types in the two stages";
    StructTwoDefinitions = "E0142", Effect, "a struct defined differently in the two stages";
    UniformsTooLarge = "E0143", Effect, "uniforms larger than WebGPU's guaranteed 64 KiB uniform buffer";
    TooManyUniforms = "E0144", Effect, "more than 1024 loose uniforms (MAX_UNIFORMS; an array or struct counts as one)";
    UniformBuffers = "E0145", Effect, "a WGSL or SPIR-V stage whose uniforms are not one uniform buffer of struct type (an effect's uniforms share one block)";
    SlotsDisagree = "E0146", Effect, "with `bindings: AsWritten`, a texture at different slots in the two stages, or two resources at one slot";
    UnknownFeature = "E0150", Effect, "a texture or uniform in the effect file names a feature the effect does not have";
    NoSuchFeature = "E0151", Effect, "a feature asked for on the command line that the effect does not have";
    UnsetOverride = "E0152", Effect, "a WGSL or SPIR-V `override` with no default that is no feature of the effect (effectc sets overrides only for features)";
    ArraySize = "E0203", Unsupported, "an array size of a uniform or varying that is not a positive integer constant expression";
    DynamicFragData = "E0204", Unsupported, "`gl_FragData` indexed by a value that is not a constant";
    StorageBuffer = "E0205", Unsupported, "storage buffers and shared memory";
    SamplerType = "E0206", Unsupported, "a sampler type WebGPU has no texture for (3D, rectangle, buffer, multisample, integer…)";
    SamplerArray = "E0207", Unsupported, "arrays of textures or samplers (declare one per texture unit)";
    ArrayedBlock = "E0208", Unsupported, "arrayed interface blocks (they belong to geometry and tessellation stages)";
    MatrixArrayVarying = "E0209", Unsupported, "an array of matrices as a stage input or output";
    BlockArray = "E0210", Unsupported, "arrays of uniform blocks";
    PaddedArrayWhole = "E0211", Unsupported, "a padded uniform array (float, int, vec2 elements) used as a whole";
    SamplerOnTwoUnits = "E0216", Effect, "a separate sampler used with textures on two units (each unit has its own sampler state)";
    DynamicTexCoord = "E0217", Unsupported, "`gl_TexCoord` indexed by a value that is not a constant";
    FallThrough = "E0218", Unsupported, "a `switch` case that falls through to the next (WGSL has no fall-through; a `break` inside the case's braces is fine)";
    Frontend = "E0300", Naga, "an error found by naga's frontend (undefined names, wrong calls), shown at the user's line with the legalized line beside it";
    Validation = "E0301", Naga, "a naga validation error (a vec3 stored into a vec4…), at the user's statement";
    WgslRoundTrip = "E0302", Naga, "the WGSL written does not parse or validate again (a compiler bug; read back by `effectc check`, `compile --verify` and every library compile)";
    TooDeep = "E0303", Naga, "an expression nested deeper than naga's (and wgpu's) WGSL parser accepts (200 levels)";
    TargetUnsupported = "E0304", Naga, "a requested extra target (GLSL, MSL, HLSL) that naga's writer cannot express, at the call it stops on (naga 30's MSL writer has no `inverse`; MSL is written for Metal 2.1)";
    Internal = "E0900", Internal, "an internal error: effectc produced something naga or effectc itself rejects";
    Panicked = "E0901", Internal, "a panic inside a dependency, caught and named with the file";
    SkyboxDepth = "W0001", Lint, "a RotationOnly (skybox) effect with depth test and depth write on";
    SkyboxRepeat = "W0002", Lint, "a skybox texture wrapping with Repeat (seams at the cube edges)";
    SkyboxLit = "W0003", Lint, "a skybox with lighting inputs (normals, tangents, light uniforms)";
    CubeNotClamped = "W0004", Lint, "a cube map not clamped to edge";
    NoMipmaps = "W0005", Lint, "a texture minified without mipmaps (aliasing)";
    AttributeNotInput = "W0010", Lint, "an attribute in the effect file that is not a vertex input";
    UniformNotDeclared = "W0011", Lint, "a uniform in the effect file that no stage declares";
    UnclampedAsin = "W0020", Lint, "`asin`/`acos` of a value not clamped to [−1, 1] (rounding makes `z / length(p)` 1 + ε at a pole: NaN)";
    AtanQuotient = "W0021", Lint, "`atan(y / x)` where `atan(y, x)` is meant (the quadrant is lost; infinite at x = 0)";
    ReflectUnnormalized = "W0022", Lint, "`reflect(I, N)` with an `N` that is not normalised (function parameters are not judged)";
    VaryingNotRenormalized = "W0023", Lint, "a varying normalised per vertex and used by `dot`/`reflect`/`refract`/`faceforward`/`length` per fragment without normalising it again (a cube-map lookup direction is not flagged: its length does not matter)";
    NonUniformDerivative = "W0030", Lint, "implicit-derivative texture sampling, a bias or `dFdx`/`dFdy`/`fwidth` in control flow that may differ between neighbouring pixels (WebGPU forbids it; see [Derivative uniformity](#derivative-uniformity)); an error with `uniformity: Strict` or `--strict-uniformity`";
}

impl Code {
    /// The code for `E0101`-style text, if there is one.
    pub fn parse(text: &str) -> Option<Code> {
        Code::ALL
            .iter()
            .copied()
            .find(|c| c.as_str().eq_ignore_ascii_case(text))
    }

    /// The README's diagnostics table, one row a code.
    pub fn markdown_table() -> String {
        let mut out = String::from("| code | class | meaning |\n|---|---|---|\n");
        for c in Code::ALL {
            out.push_str(&format!(
                "| {} | {} | {} |\n",
                c.as_str(),
                c.class().describe(),
                c.doc()
            ));
        }
        out
    }
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl PartialEq<&str> for Code {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

impl serde::Serialize for Code {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}
