//! effectc from a build script: compiles effect files into `OUT_DIR` and generates typed Rust
//! for each, so a program can draw them with wgpu (or anything that takes WGSL) without the
//! runtime crate and without hand-written std140 structs.
//!
//! ```text
//! // build.rs
//! fn main() -> Result<(), effectc_build::Error> {
//!     effectc_build::compile("effects/")?;
//!     Ok(())
//! }
//!
//! // src/lib.rs
//! pub mod effects {
//!     include!(concat!(env!("OUT_DIR"), "/effectc/effects.rs"));
//! }
//! ```
//!
//! Consumes effect files (a folder's `*.ron`, or files named one by one); produces, in
//! `OUT_DIR/effectc/`, each effect's compiled outputs (bundle, WGSL, SPIR-V) and `effects.rs`,
//! one module per effect ([`generate`] says what it holds), plus cargo's directives on stdout:
//! `rerun-if-changed` for every file a compile read (stages and `#include`s too), each warning
//! as `cargo::warning`, each error as `cargo::error`. The generated code needs `bytemuck` (with
//! `derive`, and `min_const_generics` for uniform arrays of more than 32 elements: wgpu turns
//! it on, a crate without wgpu must) and, unless [`Build::wgpu`] turns it off, `wgpu` as
//! dependencies of the crate.

#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};

use effectc_compiler::{Bundle, Diagnostic, Severity, Sources};

pub mod generate;
mod layout;

/// What went wrong; its `Display` (and `Debug`, so that a build script's `main` returning it
/// prints the diagnostics, not a struct) is what a user reads.
#[derive(thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    #[error(
        "OUT_DIR is not set: effectc_build::compile runs in a build script (elsewhere, give Build::out_dir)"
    )]
    NoOutDir,
    #[error("cannot read `{}`: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("`{}` holds no effect files (NAME.ron)", path.display())]
    NoEffects { path: PathBuf },
    /// Effects that did not compile: every diagnostic, rendered as rustc renders its own, and
    /// the directives that went to cargo (each error, the files to watch for the fix).
    #[error("{rendered}{errors} effect compile error(s)")]
    Compile {
        rendered: String,
        errors: usize,
        directives: Vec<String>,
    },
    #[error("cannot write `{}`: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(
        "`{}` and `{}` would both be the Rust module `{module}`; rename one of the effect files",
        first.display(),
        second.display()
    )]
    NameClash {
        module: String,
        first: PathBuf,
        second: PathBuf,
    },
    #[error(
        "`{}` and `{}` would both write `{file}` (outputs are named after the effect file); rename one of them",
        first.display(),
        second.display()
    )]
    FileClash {
        file: String,
        first: PathBuf,
        second: PathBuf,
    },
    /// A uniform block that no `#[repr(C)]` struct can mirror (members overlapping).
    #[error("effect `{effect}`: {message}")]
    Layout { effect: String, message: String },
}

impl std::fmt::Debug for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}

/// One compiled effect.
#[derive(Debug)]
pub struct Effect {
    /// The effect file.
    pub path: PathBuf,
    /// Its module in `effects.rs` (`cube_envmap`).
    pub module: String,
    pub bundle: Bundle,
}

/// What [`Build::compile`] wrote.
#[derive(Debug)]
pub struct Compiled {
    /// The generated Rust, to `include!`: `OUT_DIR/effectc/effects.rs`.
    pub module: PathBuf,
    /// Where the bundles, WGSL and SPIR-V went: `OUT_DIR/effectc/`.
    pub dir: PathBuf,
    pub effects: Vec<Effect>,
    /// Every file the compiles read, as `rerun-if-changed` names them.
    pub read: Vec<PathBuf>,
    /// The directives for cargo (also printed, unless [`Build::cargo_directives`] is off).
    pub directives: Vec<String>,
}

/// Compiles the effects at `path` (a folder: its `*.ron` files; or one effect file) into
/// `OUT_DIR/effectc/` with the default settings; see [`Build`].
///
/// # Errors
/// As [`Build::compile`].
pub fn compile(path: impl AsRef<Path>) -> Result<Compiled, Error> {
    Build::new().input(path).compile()
}

/// The settings of a build-script compile.
#[derive(Clone, Debug)]
pub struct Build {
    inputs: Vec<PathBuf>,
    features: Vec<String>,
    deny_warnings: bool,
    out_dir: Option<PathBuf>,
    wgpu: bool,
    cargo: bool,
}

impl Default for Build {
    fn default() -> Self {
        Build::new()
    }
}

impl Build {
    pub fn new() -> Build {
        Build {
            inputs: Vec::new(),
            features: Vec::new(),
            deny_warnings: false,
            out_dir: None,
            wgpu: true,
            cargo: true,
        }
    }

    /// An effect file, or a folder whose `*.ron` files are all effects (not searched below).
    pub fn input(&mut self, path: impl AsRef<Path>) -> &mut Build {
        self.inputs.push(path.as_ref().to_path_buf());
        self
    }

    /// A feature every effect is compiled with (`#define NAME 1`), as `effectc compile -F`.
    pub fn feature(&mut self, name: impl Into<String>) -> &mut Build {
        self.features.push(name.into());
        self
    }

    /// Warnings fail the build.
    pub fn deny_warnings(&mut self, deny: bool) -> &mut Build {
        self.deny_warnings = deny;
        self
    }

    /// Where to write instead of `$OUT_DIR` (the outputs go to its `effectc/` folder).
    pub fn out_dir(&mut self, dir: impl AsRef<Path>) -> &mut Build {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Whether the generated modules hold wgpu descriptors (samplers, bind group layout
    /// entries, the vertex buffer layout, render state); on by default. Off, they hold plain
    /// numbers only and need no wgpu.
    pub fn wgpu(&mut self, on: bool) -> &mut Build {
        self.wgpu = on;
        self
    }

    /// Whether cargo's directives are printed on stdout; on by default (a build script wants
    /// them; a test does not).
    pub fn cargo_directives(&mut self, on: bool) -> &mut Build {
        self.cargo = on;
        self
    }

    /// Compiles every effect, writes the outputs and `effects.rs`, and prints cargo's
    /// directives. A failed compile writes nothing: the last good outputs stay.
    ///
    /// # Errors
    /// No `OUT_DIR`; an input that cannot be read or holds no effect; any effect that does not
    /// compile (all of their diagnostics); two effects that map to one module name; an output
    /// that cannot be written.
    pub fn compile(&self) -> Result<Compiled, Error> {
        let out = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(Error::NoOutDir)?,
        };
        let dir = out.join("effectc");
        let mut directives = Vec::new();
        let result = self.compile_into(&dir, &mut directives);
        if self.cargo {
            for d in &directives {
                println!("{d}");
            }
        }
        let (effects, read) = result?;
        Ok(Compiled {
            module: dir.join(generate::FILE),
            dir,
            effects,
            read,
            directives,
        })
    }

    fn compile_into(
        &self,
        dir: &Path,
        directives: &mut Vec<String>,
    ) -> Result<(Vec<Effect>, Vec<PathBuf>), Error> {
        let mut paths = Vec::new();
        for input in &self.inputs {
            // A folder: cargo rescans it, so a new effect file runs the build script again.
            directives.push(rerun_if_changed(input));
            paths.extend(effect_files(input)?);
        }
        let options = effectc_compiler::Options {
            features: self.features.clone(),
            deny_warnings: self.deny_warnings,
            ..Default::default()
        };
        let mut read: Vec<PathBuf> = Vec::new();
        let mut compiled = Vec::new();
        let mut rendered = String::new();
        let mut errors = 0;
        for path in &paths {
            match effectc_compiler::compile_effect(path, &options) {
                Ok(output) => {
                    report(&output.sources, &output.warnings, directives, &mut rendered);
                    read.extend(output.read.iter().map(|(p, _)| p.clone()));
                    compiled.push((path.clone(), output));
                }
                Err(failure) => {
                    errors += failure
                        .diagnostics
                        .iter()
                        .filter(|d| d.is_error())
                        .count()
                        .max(1);
                    report(
                        &failure.sources,
                        &failure.diagnostics,
                        directives,
                        &mut rendered,
                    );
                    // The files it read before failing: fixing any of them must run it again.
                    read.extend(
                        failure
                            .sources
                            .names()
                            .map(PathBuf::from)
                            .filter(|p| p.is_file()),
                    );
                }
            }
        }
        read.sort();
        read.dedup();
        for p in &read {
            directives.push(rerun_if_changed(p));
        }
        if errors > 0 {
            return Err(Error::Compile {
                rendered,
                errors,
                directives: directives.clone(),
            });
        }

        let mut modules: Vec<(String, PathBuf)> = Vec::new();
        let mut effects = Vec::new();
        let mut files: Vec<(String, Vec<u8>)> = Vec::new();
        // Which effect writes each output file: effects of one file name in two folders would
        // write the same files.
        let mut writers: std::collections::HashMap<String, PathBuf> = Default::default();
        for (path, output) in compiled {
            let module = generate::module_name(&output.bundle.name);
            if let Some((_, first)) = modules.iter().find(|(m, _)| *m == module) {
                return Err(Error::NameClash {
                    module,
                    first: first.clone(),
                    second: path,
                });
            }
            for (file, _) in &output.files {
                if let Some(first) = writers.insert(file.clone(), path.clone()) {
                    return Err(Error::FileClash {
                        file: file.clone(),
                        first,
                        second: path,
                    });
                }
            }
            modules.push((module.clone(), path.clone()));
            files.extend(output.files);
            effects.push(Effect {
                path,
                module,
                bundle: output.bundle,
            });
        }
        let text = generate::effects_rs(&effects, &files, &self.inputs, self.wgpu)?;
        files.push((generate::FILE.to_string(), text.into_bytes()));
        effectc_compiler::bundle::write_atomically(
            dir,
            &files,
            effectc_compiler::bundle::Durability::default(),
        )
        .map_err(|source| Error::Write {
            path: dir.to_path_buf(),
            source,
        })?;
        Ok((effects, read))
    }
}

/// Cargo's directive to run the build script again when `path` changes. Cargo reads directives
/// as UTF-8 text: a path that is not cannot be named, and is said so as a warning.
fn rerun_if_changed(path: &Path) -> String {
    match path.to_str() {
        Some(p) => format!("cargo::rerun-if-changed={p}"),
        None => format!(
            "cargo::warning=effectc-build cannot ask cargo to watch `{}`: its path is not UTF-8, so an edit of it will not run the build script again",
            path.display()
        ),
    }
}

/// The effect files an input names: itself, or a folder's `*.ron` files in name order.
fn effect_files(input: &Path) -> Result<Vec<PathBuf>, Error> {
    let meta = std::fs::metadata(input).map_err(|source| Error::Read {
        path: input.to_path_buf(),
        source,
    })?;
    if !meta.is_dir() {
        return Ok(vec![input.to_path_buf()]);
    }
    let entries = std::fs::read_dir(input).map_err(|source| Error::Read {
        path: input.to_path_buf(),
        source,
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ron") && p.is_file())
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(Error::NoEffects {
            path: input.to_path_buf(),
        });
    }
    Ok(files)
}

/// Renders diagnostics for the error text and makes one cargo directive of each: cargo shows a
/// directive's one line, so it names the code, the message and where.
fn report(
    sources: &Sources,
    diagnostics: &[Diagnostic],
    directives: &mut Vec<String>,
    rendered: &mut String,
) {
    for d in diagnostics {
        let kind = match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let place = d
            .labels
            .iter()
            .find(|l| l.primary)
            .or(d.labels.first())
            .map(|l| {
                let (line, col) = sources.line_col(l.span.file, l.span.range.start);
                format!(" --> {}:{line}:{col}", sources.name(l.span.file))
            })
            .unwrap_or_default();
        let message = d.message.replace('\n', " ");
        directives.push(format!(
            "cargo::{kind}={kind}[{}]: {message}{place}",
            d.code
        ));
        if d.is_error() {
            rendered.push_str(&sources.render(std::slice::from_ref(d), false));
        }
    }
}
