//! The oracle's errors: no OpenGL to be had, a scene it cannot draw, or OpenGL refusing a
//! stage (its info log kept whole, since it is the driver's verdict on the original GLSL).

use std::path::PathBuf;

pub type Result<T> = std::result::Result<T, Error>;

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// No OpenGL 4.5 compatibility context could be made (no libEGL, no Mesa).
    #[error("{message}")]
    NoContext { message: String },
    /// Reading the scene, its meshes, textures or effects failed as it would in the runtime.
    #[error(transparent)]
    Runtime(#[from] effectc_runtime::Error),
    /// The object's effect has a stage that is not GLSL: OpenGL cannot draw it.
    #[error(
        "object `{object}`: effect `{effect}` has a {stage} stage in {language}; only GLSL stages can be drawn through OpenGL"
    )]
    NotGlsl {
        object: String,
        effect: String,
        stage: &'static str,
        language: &'static str,
    },
    /// Something the oracle does not draw yet (it says what).
    #[error("object `{object}`: {what} cannot be drawn through OpenGL yet")]
    Unsupported { object: String, what: String },
    /// A stage's source could not be read or its includes expanded.
    #[error("{}: {message}", path.display())]
    Source { path: PathBuf, message: String },
    /// OpenGL refused a stage or the program: the driver's info log.
    #[error("effect `{effect}`: OpenGL refused the {what}:\n{log}")]
    Refused {
        effect: String,
        what: String,
        log: String,
    },
    /// A GL call failed (`glGetError`), or the framebuffer is incomplete.
    #[error("OpenGL error {code:#06x} {during}")]
    Gl { code: u32, during: String },
}
