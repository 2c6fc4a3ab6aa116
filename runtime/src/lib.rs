//! effectc's runtime: a thin layer over wgpu that draws what the compiler emits.
//!
//! It loads bundles (or compiles effect files through the compiler library), binds textures to
//! units as glActiveTexture/glBindTexture did, fills uniforms by name and by semantic, and
//! renders scenes headlessly into frames that are read back for tests and PNGs.
//!
//! The pipeline, one module per step:
//! [`effect`] (bundle, or effect file and compiler options → [`Effect`]) → [`render::Pipeline`]
//! (wgpu pipeline from the bundle's tables) → [`units`] + [`uniforms`] + [`mesh`] (shapes, OBJ,
//! texgen) + [`texture`] (what one draw binds) → [`render::render`] (draws → [`Frame`]).
//! [`scene`] drives all of it from a RON file; [`gpu`] owns the device and turns wgpu's errors
//! into [`Error`]s. [`render`], [`scene`] and [`mesh`] are folders with one file per step, named
//! in their module docs.
//!
//! Built on the pipeline, never imported by it: [`reference`], the CPU renderer that is the
//! ground truth, [`accuracy`], the ladder that measures GPU frames against it, and [`web`], scenes
//! exported as WebGPU pages.

#[cfg(feature = "gpu")]
pub mod accuracy;
pub mod cube;
pub mod effect;
pub mod error;
pub mod frame;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod mesh;
#[cfg(feature = "gpu")]
pub mod reference;
#[cfg(feature = "gpu")]
pub mod render;
pub use effectc_compiler::sampling;
pub mod scene;
pub mod texture;
pub mod uniforms;
pub mod units;
pub mod web;

pub use effect::Effect;
pub use error::{Error, Result};
pub use frame::{Frame, Pixels};
#[cfg(feature = "gpu")]
pub use gpu::{Backend, Gpu};
#[cfg(feature = "gpu")]
pub use render::{ColorFormat, Target, Via};
#[cfg(feature = "gpu")]
pub use scene::Scene;
#[cfg(feature = "gpu")]
pub use units::Units;
