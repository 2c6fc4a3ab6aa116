//! effectc's OpenGL oracle: a scene drawn with its effects' *original* GLSL stages through
//! real OpenGL — Mesa's llvmpipe, an OpenGL 4.5 compatibility-profile context made headless
//! through EGL's surfaceless platform — to hold effectc's frames to the picture OpenGL draws.
//!
//! Nothing of effectc's legalized GLSL, WGSL or SPIR-V reaches OpenGL: effectc is asked only
//! what the effect file declares (units, sampler state, semantics, render state), and the
//! driver compiles the shaders as a GL program would hand them over.
//!
//! One step per file: [`context`] (EGL and the GL entry points, [`legacy`] the compatibility
//! profile's fixed-function ones glow lacks) → [`program`] (the stages' GLSL, compiled and
//! linked by the driver) → [`draw`] (a scene's objects drawn and read back). The entry point is
//! [`render`].
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

pub mod context;
pub mod draw;
pub mod error;
pub mod legacy;
pub mod program;

pub use draw::{Drawn, Options, render, render_file};
pub use error::{Error, Result};
