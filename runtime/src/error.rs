//! The runtime's errors: one enum, each variant naming the effect, object, unit or file it is
//! about, so a message read in a CI log says where to look without a debugger.

use std::path::PathBuf;

/// Why the runtime could not load, bind or draw something.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    #[error("no {backend} adapter found{hint}")]
    NoAdapter { backend: String, hint: String },
    #[error("cannot open a device on `{adapter}`: {message}")]
    Device { adapter: String, message: String },
    #[error("the device was lost: {message}")]
    DeviceLost { message: String },
    #[error("out of memory while {doing}")]
    OutOfMemory { doing: String },
    #[error("wgpu rejected {what} of effect `{effect}`: {message}")]
    Wgpu {
        effect: String,
        what: String,
        message: String,
    },
    #[error("the GPU did not finish {doing} within {seconds} s")]
    Timeout { doing: String, seconds: u64 },
    /// Errors wgpu raised outside any error scope (so not tied to one object), found when the
    /// GPU was next waited for.
    #[error("wgpu reported {} outside any error scope before {doing}: {}", count_errors(messages.len()), messages.join("; "))]
    Uncaptured {
        doing: String,
        messages: Vec<String>,
    },

    #[error("cannot read `{path}`: {message}")]
    Read { path: PathBuf, message: String },
    /// A path in a scene, effect or bundle that leaves its root folder (see
    /// [`effectc_compiler::confine`]); nothing was opened.
    #[error("{0} (an input reads only files below its root folder; --allow-outside lifts this)")]
    Outside(effectc_compiler::confine::Violation),
    #[error("cannot write `{path}`: {message}")]
    Write { path: PathBuf, message: String },
    #[error("`{path}` is not an effectc bundle: {message}")]
    BundleFormat { path: PathBuf, message: String },
    /// `diagnostics` as rustc-like text; `json` the same as `effectc check --message-format
    /// json` prints them (an array of objects with code, message, file, line and column).
    #[error("effect `{path}` does not compile:\n{diagnostics}")]
    Compile {
        path: PathBuf,
        diagnostics: String,
        json: serde_json::Value,
    },
    /// A compiled bundle where the effect had to be compiled with other options (`needs`, such
    /// as affine varyings): its shaders are fixed, so nothing was loaded.
    #[error(
        "`{path}` is a precompiled bundle and cannot be recompiled {needs}; name its effect file (`NAME.ron`) instead"
    )]
    Precompiled { path: PathBuf, needs: String },
    #[error("`{path}`:{line}:{column}: {message}")]
    SceneFormat {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("cannot decode image `{path}`: {message}")]
    Image { path: PathBuf, message: String },
    #[error("cube map from `{path}`: {message}")]
    CubeMap { path: PathBuf, message: String },
    #[error("texture from `{path}`: {message}")]
    Texture { path: PathBuf, message: String },
    #[error("mesh `{mesh}`: {message}")]
    Mesh { mesh: String, message: String },

    #[error(
        "effect `{effect}` has no texture unit {unit} (its units: {available}); nothing samples what is bound there"
    )]
    NoSuchUnit {
        effect: String,
        unit: u32,
        available: String,
    },
    #[error(
        "effect `{effect}`: unit {unit} (`{uniform}`) is a {expected} unit, but a {found} texture is bound to it"
    )]
    WrongTextureKind {
        effect: String,
        unit: u32,
        uniform: String,
        expected: String,
        found: String,
    },
    #[error("effect `{effect}`: nothing is bound to unit {unit} (`{uniform}`)")]
    UnboundUnit {
        effect: String,
        unit: u32,
        uniform: String,
    },
    #[error("unit {unit} is out of range: there are {max} texture units (0..{max})")]
    UnitOutOfRange { unit: u32, max: u32 },
    #[error("effect `{effect}` has no uniform `{name}`{hint}")]
    UnknownUniform {
        effect: String,
        name: String,
        hint: String,
    },
    #[error("effect `{effect}`: uniform `{name}` is a {expected}, but a {found} was given")]
    UniformType {
        effect: String,
        name: String,
        expected: String,
        found: String,
    },
    #[error("effect `{effect}`: vertex input `{input}` {message}")]
    VertexInput {
        effect: String,
        input: String,
        message: String,
    },
    #[error("object `{object}`: {source}")]
    Object {
        object: String,
        #[source]
        source: Box<Error>,
    },
    #[error("{message}")]
    Invalid { message: String },
}

impl Error {
    /// Wraps the error with the name of the scene object it happened in.
    /// The compiler's diagnostics behind this error, as JSON (see [`Error::Compile`]); an
    /// empty array when it is no compile error.
    pub fn diagnostics_json(&self) -> serde_json::Value {
        match self {
            Error::Compile { json, .. } => json.clone(),
            Error::Object { source, .. } => source.diagnostics_json(),
            _ => serde_json::Value::Array(Vec::new()),
        }
    }

    pub fn in_object(self, object: &str) -> Error {
        Error::Object {
            object: object.to_string(),
            source: Box::new(self),
        }
    }

    pub(crate) fn outside(v: effectc_compiler::confine::Violation) -> Error {
        Error::Outside(v)
    }

    pub(crate) fn read(path: impl Into<PathBuf>, e: impl std::fmt::Display) -> Error {
        Error::Read {
            path: path.into(),
            message: e.to_string(),
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// `1 error`, `3 errors`.
fn count_errors(n: usize) -> String {
    if n == 1 {
        "1 error".into()
    } else {
        format!("{n} errors")
    }
}
