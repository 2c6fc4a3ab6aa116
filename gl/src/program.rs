//! An effect's original GLSL as OpenGL is given it, and the linked program.
//!
//! Consumes the effect file (its stage sources, not effectc's legalized output) and the
//! variant's features; produces the text a GL program would pass to `glShaderSource` —
//! `#include`s expanded as glslang's `GL_GOOGLE_include_directive` reads them, each enabled
//! feature a `#define NAME 1` after `#version` — and a linked [`glow::Program`].

use std::path::{Path, PathBuf};

use effectc_compiler::effect::{self, StageSource};
use glow::HasContext;

use crate::error::{Error, Result};

/// Deepest include nesting followed (the compiler's limit too).
const MAX_INCLUDE_DEPTH: usize = 32;
/// Largest stage file read, in bytes.
const MAX_SOURCE_BYTES: u64 = 4 << 20;

/// Both stages' GLSL.
pub struct Sources {
    pub vertex: String,
    pub fragment: String,
}

/// Reads the effect file at `path` and its two stages, with `features` defined.
///
/// # Errors
/// The file cannot be read or parsed, a stage is WGSL or SPIR-V ([`Error::NotGlsl`]), or an
/// include cannot be read.
pub fn sources(path: &Path, features: &[String], object: &str) -> Result<Sources> {
    let text = read(path)?;
    let mut files = effectc_compiler::Sources::new();
    let id = files.add(path.display().to_string(), text.clone());
    let decl = effect::parse(&text, id).map_err(|d| Error::Source {
        path: path.to_path_buf(),
        message: d.message,
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let stage = |source: &StageSource, name: &'static str| -> Result<String> {
        let not_glsl = |language| Error::NotGlsl {
            object: object.into(),
            effect: decl.name.clone(),
            stage: name,
            language,
        };
        let (text, file) = match source {
            StageSource::Glsl(text) => (text.clone(), path.to_path_buf()),
            StageSource::Wgsl(_) => return Err(not_glsl("WGSL")),
            StageSource::Spirv(_) => return Err(not_glsl("SPIR-V")),
            StageSource::File(f) if f.ends_with(".wgsl") => return Err(not_glsl("WGSL")),
            StageSource::File(f) if f.ends_with(".spv") => return Err(not_glsl("SPIR-V")),
            StageSource::File(f) => {
                let file = dir.join(f);
                (read(&file)?, file)
            }
        };
        let expanded = expand_includes(&text, &file, 0)?;
        Ok(with_defines(&expanded, features))
    };
    Ok(Sources {
        vertex: stage(&decl.vertex, "vertex")?,
        fragment: stage(&decl.fragment, "fragment")?,
    })
}

fn read(path: &Path) -> Result<String> {
    let bytes = effectc_compiler::confine::read_file(path, MAX_SOURCE_BYTES).map_err(|e| {
        Error::Source {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    })?;
    String::from_utf8(bytes).map_err(|_| Error::Source {
        path: path.to_path_buf(),
        message: "not UTF-8".into(),
    })
}

/// `#include "name"` replaced by the named file (relative to the including one), recursively;
/// the `GL_GOOGLE_include_directive` extension line dropped, as OpenGL does not know it.
fn expand_includes(text: &str, file: &Path, depth: usize) -> Result<String> {
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let directive = line.trim_start().strip_prefix('#').map(str::trim_start);
        if let Some(rest) = directive.and_then(|d| d.strip_prefix("include")) {
            let name = rest
                .trim()
                .trim_matches(|c| c == '"' || c == '<' || c == '>');
            if depth >= MAX_INCLUDE_DEPTH {
                return Err(Error::Source {
                    path: file.to_path_buf(),
                    message: format!("includes nest deeper than {MAX_INCLUDE_DEPTH}"),
                });
            }
            let included: PathBuf = file.parent().unwrap_or(Path::new(".")).join(name);
            out.push_str(&expand_includes(&read(&included)?, &included, depth + 1)?);
            continue;
        }
        if directive.is_some_and(|d| {
            d.starts_with("extension") && d.contains("GL_GOOGLE_include_directive")
        }) {
            out.push('\n');
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    Ok(out)
}

/// `#define NAME 1` for each feature, after the `#version` line (at the top without one).
fn with_defines(text: &str, features: &[String]) -> String {
    if features.is_empty() {
        return text.to_string();
    }
    let defines: String = features
        .iter()
        .map(|f| format!("#define {f} 1\n"))
        .collect();
    let mut out = String::with_capacity(text.len() + defines.len());
    let mut placed = false;
    for line in text.lines() {
        out.push_str(line);
        out.push('\n');
        if !placed && line.trim_start().starts_with("#version") {
            out.push_str(&defines);
            placed = true;
        }
    }
    if placed { out } else { defines + text }
}

/// Compiles and links both stages.
///
/// # Errors
/// OpenGL refused a stage or the link ([`Error::Refused`], with the info log).
pub fn link(gl: &glow::Context, effect: &str, sources: &Sources) -> Result<glow::Program> {
    let refused = |what: &str, log: String| Error::Refused {
        effect: effect.into(),
        what: what.into(),
        log,
    };
    // SAFETY: plain GL calls on the current context, with objects made here.
    unsafe {
        let program = gl.create_program().map_err(|e| refused("program", e))?;
        let mut shaders = Vec::new();
        for (kind, text, name) in [
            (glow::VERTEX_SHADER, &sources.vertex, "vertex stage"),
            (glow::FRAGMENT_SHADER, &sources.fragment, "fragment stage"),
        ] {
            let shader = gl.create_shader(kind).map_err(|e| refused(name, e))?;
            gl.shader_source(shader, text);
            gl.compile_shader(shader);
            if !gl.get_shader_compile_status(shader) {
                let log = gl.get_shader_info_log(shader);
                gl.delete_shader(shader);
                for s in shaders {
                    gl.delete_shader(s);
                }
                gl.delete_program(program);
                return Err(refused(name, log));
            }
            gl.attach_shader(program, shader);
            shaders.push(shader);
        }
        gl.link_program(program);
        for s in shaders {
            gl.detach_shader(program, s);
            gl.delete_shader(s);
        }
        if !gl.get_program_link_status(program) {
            let log = gl.get_program_info_log(program);
            gl.delete_program(program);
            return Err(refused("program's link", log));
        }
        Ok(program)
    }
}
