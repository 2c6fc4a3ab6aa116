//! effectc's compiler: texture-mapping effects in — classic OpenGL GLSL, WGSL or SPIR-V stages,
//! in any mix — validated WGSL and SPIR-V plus a bundle for the runtime out.
//!
//! The pipeline (run by the private `driver` module), one module per arrow:
//! effect file ([`effect`]) → each stage loaded (`load`): GLSL parsed ([`glsl::parse`]) and
//! analyzed ([`glsl::analyze`]); WGSL read by naga, SPIR-V by naga after [`spirv`] splits its
//! combined image-samplers; both described from their IR by the effect [`layer`] → effect-level
//! plan and rules, the same for every language ([`plan`]) → GLSL legalized to GLSL 450
//! ([`glsl::rewrite`], [`glsl::show`]) and read by naga; other stages moved onto the
//! [`binding`] model → validation and targets ([`backend`]) → lints and reflection on the IR
//! ([`numeric`], [`uniformity`], `reflect`) → [`bundle::Bundle`] and output files. Every failure
//! is a [`diag::Diagnostic`] (its code a [`diag::Code`]) rendered from [`diag::Sources`].
//!
//! The entry points are [`compile_effect`] and [`compile_shader`].
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

pub mod backend;
pub mod binding;
pub mod bundle;
pub mod cache;
pub mod confine;
pub mod diag;
mod driver;
pub mod effect;
pub mod files;
pub mod glsl;
mod ir;
pub mod layer;
pub mod limits;
mod load;
pub mod numeric;
pub mod plan;
mod reflect;
pub mod sampling;
pub mod spirv;
pub mod uniformity;

use crate::diag::Code;
use std::path::{Path, PathBuf};

pub use backend::{ReadBack, Targets};
pub use bundle::Bundle;
pub use diag::{Diagnostic, Severity, Sources};

/// A pipeline stage.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum Stage {
    Vertex,
    Fragment,
}

impl Stage {
    /// The short name used in file names (`NAME.vert.wgsl`).
    pub fn short(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::Fragment => "frag",
        }
    }
    /// The name used in messages (`the vertex stage`).
    pub fn name(self) -> &'static str {
        match self {
            Stage::Vertex => "vertex",
            Stage::Fragment => "fragment",
        }
    }
    pub fn naga(self) -> naga::ShaderStage {
        match self {
            Stage::Vertex => naga::ShaderStage::Vertex,
            Stage::Fragment => naga::ShaderStage::Fragment,
        }
    }
}

/// The compiler's version as recorded in bundles.
pub const COMPILER_VERSION: &str = concat!("effectc ", env!("CARGO_PKG_VERSION"), " (naga 30)");

/// What to compile and how.
#[derive(Clone, Debug, Default)]
pub struct Options {
    pub targets: Targets,
    /// Features to enable (`#define NAME 1`).
    pub features: Vec<String>,
    /// Treat warnings as errors.
    pub deny_warnings: bool,
    /// Which files the effect may read (its root folder tree unless `--allow-outside`).
    pub access: confine::Access,
    /// A derivative operation in non-uniform control flow is an error, whatever the effect says.
    pub strict_uniformity: bool,
    /// Every float varying interpolated without perspective correction (`noperspective`, WGSL's
    /// `@interpolate(linear)`): the accuracy ladder's affine rung.
    pub affine_varyings: bool,
    /// Every 2D colour texture's implicit-derivative lookups in the fragment stage filtered by
    /// an elliptical weighted average of N probes, whatever the effect's sampler says (the
    /// accuracy ladder's `ewa` rungs); a texture with `min: Ewa(samples: N)` has it anyway.
    pub ewa: Option<u32>,
    /// Whether the written WGSL is parsed and validated again (E0302): always, unless a caller
    /// that wants naga's own speed (`effectc compile` without `--verify`) says otherwise.
    pub read_back: ReadBack,
}

/// A successful compile: the files to write and what they describe.
#[derive(Debug)]
pub struct Output {
    /// `skybox` for `skybox.ron`; the whole file name for a single shader.
    pub name: String,
    /// File name → bytes, in a fixed order.
    pub files: Vec<(String, Vec<u8>)>,
    pub bundle: Bundle,
    /// The GLSL 450 handed to naga, per stage.
    pub legalized: Vec<(Stage, String)>,
    pub warnings: Vec<Diagnostic>,
    pub sources: Sources,
    /// Every file read (the effect, its stages, their includes) with the bytes read.
    pub read: Vec<(PathBuf, Vec<u8>)>,
}

/// A failed compile: nothing is to be written.
#[derive(Debug)]
pub struct Failure {
    pub diagnostics: Vec<Diagnostic>,
    pub sources: Sources,
}

impl Failure {
    fn one(d: Diagnostic, sources: Sources) -> Failure {
        Failure {
            diagnostics: vec![d],
            sources,
        }
    }
}

/// Compiles an effect file (`NAME.ron`).
///
/// # Errors
/// Every diagnostic of the first failing step (all of a step's errors are reported together).
pub fn compile_effect(path: &Path, options: &Options) -> Result<Output, Failure> {
    guarded(path, || driver::compile_effect_inner(path, options))
}

/// Compiles one shader file on its own; the stage comes from the extension unless given.
///
/// # Errors
/// As [`compile_effect`]; also an extension that names no stage WebGPU has.
pub fn compile_shader(
    path: &Path,
    stage: Option<Stage>,
    options: &Options,
) -> Result<Output, Failure> {
    guarded(path, || driver::compile_shader_inner(path, stage, options))
}

/// Runs a compile on a large stack of its own (deeply nested input recurses in the parsers) and
/// turns a panic inside a dependency into an internal-error diagnostic naming the file.
/// stacker switches the current thread to a fresh stack, which costs far less than starting a
/// thread (measured: a thread per compile added about 0.3 ms).
fn guarded(path: &Path, f: impl FnOnce() -> Result<Output, Failure>) -> Result<Output, Failure> {
    let result = stacker::grow(limits::STACK_BYTES, || {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(f))
    });
    result.unwrap_or_else(|panic| {
        let msg = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a dependency panicked".into());
        Err(Failure::one(
            Diagnostic::error(
                Code::Panicked,
                format!(
                    "internal error while compiling `{}`: a dependency panicked: {msg}",
                    path.display()
                ),
            )
            .with_note(
                "this is a bug in effectc or one of its dependencies; please report it with the file",
            ),
            Sources::new(),
        ))
    })
}

pub use load::stage_from_path;
