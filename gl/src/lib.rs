//! effectc's OpenGL oracle: a scene drawn with its effects' *original* GLSL stages through
//! real OpenGL — Mesa's llvmpipe, an OpenGL 4.5 compatibility-profile context made headless
//! through EGL's surfaceless platform — to hold effectc's frames to the picture OpenGL draws.
//!
//! Nothing of effectc's legalized GLSL, WGSL or SPIR-V reaches OpenGL: effectc is asked only
//! what the effect file declares (units, sampler state, semantics, render state), and the
//! driver compiles the shaders as a GL program would hand them over.
//!
//! One step per file: [`context`] (EGL and the GL entry points; `legacy` the compatibility
//! profile's fixed-function ones glow lacks) → `program` (the stages' GLSL, compiled and linked
//! by the driver) → `scene` (the scene read, its rendered textures drawn, then the frame) with
//! `draw` (one object as a GL program draws it), `bake` (shadow and light maps, by programs of
//! the oracle's own) and `target` (the framebuffers). The entry point is [`render`].
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod bake;
pub mod context;
mod draw;
pub mod error;
mod legacy;
mod program;
mod scene;
mod target;

pub use error::{Error, Result};
pub use scene::{Drawn, Options, render, render_file};
