//! Effects as the runtime sees them: a bundle and its shader code, either read from the files
//! `effectc compile` wrote or compiled in memory from an effect file by the compiler library.
//!
//! Consumes a `NAME.bundle.ron`, or a `NAME.ron` effect and the compiler options to compile it
//! with; produces an [`Effect`].

use std::path::{Path, PathBuf};

use effectc_compiler::confine::{Access, Folder, read_file};
use effectc_compiler::{Bundle, Options as CompileOptions, Stage};

use crate::error::{Error, Result};

/// Largest file a bundle is read from (its RON, a WGSL or SPIR-V file).
pub const MAX_BUNDLE_FILE_BYTES: u64 = 16 << 20;

/// One stage's code in both forms the compiler writes.
#[derive(Clone, Debug)]
pub struct ShaderCode {
    pub stage: Stage,
    pub entry_point: String,
    pub wgsl: String,
    pub spirv: Vec<u32>,
}

/// A compiled effect: its bundle (bindings, layout, render state) and its shaders.
#[derive(Clone, Debug)]
pub struct Effect {
    pub bundle: Bundle,
    pub shaders: Vec<ShaderCode>,
    /// Where it came from: the effect file or the bundle file.
    pub path: PathBuf,
}

impl Effect {
    pub fn name(&self) -> &str {
        &self.bundle.name
    }

    /// Compiles an effect file with the given features enabled.
    ///
    /// # Errors
    /// The compile failed; the error carries the rendered diagnostics.
    pub fn compile(path: &Path, features: &[String]) -> Result<Effect> {
        Effect::compile_with(path, features, &Access::Confined)
    }

    /// As [`Effect::compile`], reading the files `access` allows.
    ///
    /// # Errors
    /// As [`Effect::compile`].
    pub fn compile_with(path: &Path, features: &[String], access: &Access) -> Result<Effect> {
        Effect::compile_with_options(path, &options(features, access))
    }

    /// As [`Effect::compile`], with every compiler option given: features, what the effect may
    /// read, affine varyings and the rest of [`effectc_compiler::Options`].
    ///
    /// # Errors
    /// As [`Effect::compile`].
    pub fn compile_with_options(path: &Path, options: &CompileOptions) -> Result<Effect> {
        let out = effectc_compiler::compile_effect(path, options).map_err(|f| Error::Compile {
            path: path.to_path_buf(),
            diagnostics: f.sources.render(&f.diagnostics, false),
            json: f.sources.to_json(&f.diagnostics),
        })?;
        let file = |name: &str| {
            out.files
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, b)| b.clone())
                .ok_or_else(|| Error::Invalid {
                    message: format!("the compile of `{}` wrote no `{name}`", path.display()),
                })
        };
        let mut shaders = Vec::new();
        for s in &out.bundle.shaders {
            shaders.push(ShaderCode {
                stage: s.stage,
                entry_point: s.entry_point.clone(),
                wgsl: String::from_utf8_lossy(&file(&s.wgsl)?).into_owned(),
                spirv: words(&file(&s.spirv)?, path)?,
            });
        }
        Ok(Effect {
            bundle: out.bundle,
            shaders,
            path: path.to_path_buf(),
        })
    }

    /// Reads `NAME.bundle.ron` and the WGSL and SPIR-V files it names.
    ///
    /// # Errors
    /// A file is missing or unreadable, the bundle does not parse, or a SPIR-V file is not
    /// whole words.
    pub fn load_bundle(path: &Path) -> Result<Effect> {
        Effect::load_bundle_with(path, &Access::Confined)
    }

    /// As [`Effect::load_bundle`]; the files the bundle names must be where `access` allows.
    ///
    /// # Errors
    /// As [`Effect::load_bundle`], and a shader file outside the bundle's root folder.
    pub fn load_bundle_with(path: &Path, access: &Access) -> Result<Effect> {
        let read = |p: &Path| read_file(p, MAX_BUNDLE_FILE_BYTES).map_err(|e| Error::read(p, e));
        let text = String::from_utf8_lossy(&read(path)?).into_owned();
        let bundle = Bundle::from_ron(&text).map_err(|e| Error::BundleFormat {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        let folder = Folder::of_file(path, access);
        let mut shaders = Vec::new();
        for s in &bundle.shaders {
            let spv_path = folder.resolve(&s.spirv).map_err(Error::outside)?;
            let wgsl_path = folder.resolve(&s.wgsl).map_err(Error::outside)?;
            shaders.push(ShaderCode {
                stage: s.stage,
                entry_point: s.entry_point.clone(),
                wgsl: String::from_utf8_lossy(&read(&wgsl_path)?).into_owned(),
                spirv: words(&read(&spv_path)?, &spv_path)?,
            });
        }
        Ok(Effect {
            bundle,
            shaders,
            path: path.to_path_buf(),
        })
    }

    /// Compiles `NAME.ron`, or loads `NAME.bundle.ron`, by the file name.
    ///
    /// # Errors
    /// As [`Effect::compile`] or [`Effect::load_bundle`].
    pub fn open(path: &Path, features: &[String]) -> Result<Effect> {
        Effect::open_with(path, features, &Access::Confined)
    }

    /// As [`Effect::open`], reading the files `access` allows.
    ///
    /// # Errors
    /// As [`Effect::compile_with`] or [`Effect::load_bundle_with`].
    pub fn open_with(path: &Path, features: &[String], access: &Access) -> Result<Effect> {
        Effect::open_with_options(path, &options(features, access))
    }

    /// As [`Effect::open`], compiling with these options. A bundle is loaded as it was
    /// compiled (reading the files `options.access` allows, its features fixed already).
    ///
    /// # Errors
    /// As [`Effect::compile_with_options`] or [`Effect::load_bundle_with`], and
    /// [`Error::Precompiled`] for a bundle where the options change the shaders
    /// (`affine_varyings`, `ewa`).
    pub fn open_with_options(path: &Path, options: &CompileOptions) -> Result<Effect> {
        if !is_bundle(path) {
            return Effect::compile_with_options(path, options);
        }
        if options.affine_varyings {
            return Err(Error::Precompiled {
                path: path.to_path_buf(),
                needs: "with affine varyings".into(),
            });
        }
        if let Some(n) = options.ewa {
            return Err(Error::Precompiled {
                path: path.to_path_buf(),
                needs: format!("with EWA filtering of {n} probes"),
            });
        }
        Effect::load_bundle_with(path, &options.access)
    }
}

/// Whether a path names a compiled bundle (`NAME.bundle.ron`) rather than an effect file.
pub fn is_bundle(path: &Path) -> bool {
    path.to_string_lossy().ends_with(".bundle.ron")
}

/// The compiler options of a plain compile: these features, this access, defaults otherwise.
fn options(features: &[String], access: &Access) -> CompileOptions {
    CompileOptions {
        features: features.to_vec(),
        access: access.clone(),
        ..Default::default()
    }
}

fn words(bytes: &[u8], path: &Path) -> Result<Vec<u32>> {
    if !bytes.len().is_multiple_of(4) {
        return Err(Error::BundleFormat {
            path: path.to_path_buf(),
            message: format!(
                "{} bytes is not a whole number of SPIR-V words",
                bytes.len()
            ),
        });
    }
    Ok(bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect())
}
