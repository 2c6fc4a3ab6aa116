//! Loading a stage: its language from the effect entry or the file name, its text read within
//! the effect's confinement, GLSL preprocessed and parsed, and where it is declared in the effect
//! file (for diagnostics that point at the entry).

use std::path::{Path, PathBuf};

use crate::Stage;
use crate::diag::{self, Code, Diagnostic, Sources};
use crate::effect::{Language, Locator, StageSource};
use crate::glsl::parse::{Input, Parsed};
use crate::{confine, glsl, limits};

/// The stage a shader file name implies.
///
/// # Errors
/// A geometry, tessellation or compute extension (unsupported by WebGPU's render pipelines), or
/// an extension that names no stage.
pub fn stage_from_path(path: &Path) -> Result<Stage, Diagnostic> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    let ext = |e: &str| name.ends_with(e);
    if ext(".vert") || ext(".vs") || ext(".vertexshader") || ext(".vert.glsl") || ext(".vsh") {
        Ok(Stage::Vertex)
    } else if ext(".frag")
        || ext(".fs")
        || ext(".fragmentshader")
        || ext(".frag.glsl")
        || ext(".fsh")
    {
        Ok(Stage::Fragment)
    } else if ext(".geom") || ext(".gs") || ext(".tesc") || ext(".tese") || ext(".geometryshader") {
        Err(Diagnostic::error(
            Code::NoSuchStage,
            format!(
                "{}: geometry and tessellation shaders are not supported by WebGPU",
                path.display()
            ),
        )
        .with_note("WebGPU render pipelines have only vertex and fragment stages"))
    } else if ext(".comp") {
        Err(Diagnostic::error(
            Code::NoSuchStage,
            format!("{}: compute shaders are not effect stages", path.display()),
        ))
    } else {
        Err(Diagnostic::error(
            Code::UnknownStage,
            format!(
                "{}: cannot tell the stage from the file name",
                path.display()
            ),
        )
        .with_note("use .vert/.vs or .frag/.fs, or pass --stage vert|frag"))
    }
}

/// The error for a path that confinement refuses.
fn outside(v: &confine::Violation) -> Diagnostic {
    Diagnostic::error(Code::Outside, v.to_string()).with_note(confine::Violation::help())
}

pub(crate) fn read_text(path: &Path, limit: usize) -> Result<String, Diagnostic> {
    let size = crate::files::len(path).map_err(|e| {
        Diagnostic::error(
            Code::Unreadable,
            format!("cannot read `{}`: {e}", path.display()),
        )
    })?;
    if size > limit as u64 {
        return Err(Diagnostic::error(
            Code::TooLarge,
            format!(
                "`{}` is {} bytes; the limit is {limit} bytes",
                path.display(),
                size
            ),
        ));
    }
    let bytes = confine::read_file(path, limit as u64).map_err(|e| {
        Diagnostic::error(
            Code::Unreadable,
            format!("cannot read `{}`: {e}", path.display()),
        )
    })?;
    String::from_utf8(bytes).map_err(|_| {
        Diagnostic::error(
            Code::Unreadable,
            format!("`{}` is not valid UTF-8", path.display()),
        )
    })
}

/// One stage's source, ready for parsing.
pub(crate) enum StageInput {
    Glsl(Parsed),
    Wgsl {
        text: String,
        file: usize,
        inputs: Vec<(PathBuf, String)>,
    },
    /// A SPIR-V module's bytes; `file` is an entry without text in the sources, naming it.
    Spirv {
        bytes: Vec<u8>,
        file: usize,
        path: PathBuf,
    },
}

/// Where a stage is declared in the effect file: the span of its entry, and the file and offset
/// of an inline source's text (when the RON string has no escapes, the text is verbatim there).
pub(crate) struct StageOrigin {
    pub entry: Option<diag::Span>,
    pub inline: Option<(usize, usize)>,
}

pub(crate) fn stage_origin(
    locator: &Locator,
    effect_text: &str,
    key: &str,
    source: &StageSource,
) -> StageOrigin {
    let entry = locator.value(key);
    let inline = match (source, &entry) {
        (StageSource::Glsl(text) | StageSource::Wgsl(text), Some(span)) => effect_text
            .get(span.range.clone())
            .and_then(|written| written.find(text.as_str()))
            .map(|at| (span.file, span.range.start + at)),
        _ => None,
    };
    StageOrigin { entry, inline }
}

pub(crate) fn load_stage(
    source: &StageSource,
    folder: &confine::Folder,
    effect_name: &str,
    stage: Stage,
    defines: &[String],
    sources: &mut Sources,
    origin: Option<&StageOrigin>,
) -> Result<StageInput, Diagnostic> {
    let (lang, path) = match source {
        StageSource::File(rel) | StageSource::Spirv(rel) => {
            if let Some(o) = origin {
                match stage_from_path(Path::new(rel)) {
                    Err(d) if d.code == Code::NoSuchStage => {
                        return Err(d.with_primary(
                            o.entry.clone(),
                            format!("the {} stage", stage.short()),
                        ));
                    }
                    Ok(s) if s != stage => {
                        return Err(Diagnostic::error(
                            Code::WrongStageFile,
                            format!(
                                "`{rel}` is named like a {} shader but is given as the {} stage",
                                s.short(),
                                stage.short()
                            ),
                        )
                        .with_primary(o.entry.clone(), "here"));
                    }
                    _ => {}
                }
            }
            let p = folder.resolve(rel).map_err(|v| {
                outside(&v).with_primary(origin.and_then(|o| o.entry.clone()), "named here")
            })?;
            let lang = if matches!(source, StageSource::Spirv(_)) || rel.ends_with(".spv") {
                Language::Spirv
            } else if rel.ends_with(".wgsl") {
                Language::Wgsl
            } else {
                Language::Glsl
            };
            (lang, Some(p))
        }
        StageSource::Glsl(_) => (Language::Glsl, None),
        StageSource::Wgsl(_) => (Language::Wgsl, None),
    };
    let inline_name = format!("{effect_name}.ron ({} stage)", stage.short());
    match (lang, &path, source) {
        (Language::Glsl, Some(p), _) => {
            glsl::parse::parse(Input::File(p), defines, sources, folder.root.as_ref())
                .map(StageInput::Glsl)
        }
        (Language::Glsl, None, StageSource::Glsl(text)) => glsl::parse::parse(
            Input::Inline {
                text,
                dir: &folder.dir,
                name: &inline_name,
                origin: origin.and_then(|o| o.inline),
            },
            defines,
            sources,
            folder.root.as_ref(),
        )
        .map(StageInput::Glsl),
        (Language::Wgsl, Some(p), _) => {
            let text = read_text(p, limits::MAX_SOURCE_BYTES)?;
            let file = sources.add(p.display().to_string(), text.clone());
            Ok(StageInput::Wgsl {
                inputs: vec![(p.clone(), text.clone())],
                text,
                file,
            })
        }
        (Language::Spirv, Some(p), _) => {
            let size = crate::files::len(p).map_err(|e| {
                Diagnostic::error(
                    Code::Unreadable,
                    format!("cannot read `{}`: {e}", p.display()),
                )
            })?;
            if size > limits::MAX_SOURCE_BYTES as u64 {
                return Err(Diagnostic::error(
                    Code::TooLarge,
                    format!(
                        "`{}` is {} bytes; the limit is {} bytes",
                        p.display(),
                        size,
                        limits::MAX_SOURCE_BYTES
                    ),
                ));
            }
            let bytes = confine::read_file(p, limits::MAX_SOURCE_BYTES as u64).map_err(|e| {
                Diagnostic::error(
                    Code::Unreadable,
                    format!("cannot read `{}`: {e}", p.display()),
                )
            })?;
            let file = sources.add(p.display().to_string(), String::new());
            Ok(StageInput::Spirv {
                bytes,
                file,
                path: p.clone(),
            })
        }
        (_, _, StageSource::Wgsl(text)) | (_, _, StageSource::Glsl(text)) => {
            let file = sources.add(inline_name, text.clone());
            Ok(StageInput::Wgsl {
                text: text.clone(),
                file,
                inputs: Vec::new(),
            })
        }
        (_, _, StageSource::File(_) | StageSource::Spirv(_)) => Err(Diagnostic::error(
            Code::Internal,
            "internal error: unreachable stage source",
        )),
    }
}
