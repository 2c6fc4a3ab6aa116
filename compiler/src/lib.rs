//! effectc's compiler: classic OpenGL GLSL effects in, validated WGSL and SPIR-V plus a bundle
//! for the runtime out.
//!
//! The pipeline, one module per arrow:
//! effect file ([`effect`]) → each stage parsed ([`glsl::parse`]) and analyzed
//! ([`glsl::analyze`]) → effect-level plan and validation ([`plan`]) → legalized GLSL 450
//! ([`glsl::rewrite`], [`glsl::show`]) → naga module, validation and targets ([`backend`]) →
//! [`bundle::Bundle`] and output files. Every failure is a [`diag::Diagnostic`] rendered from
//! [`diag::Sources`].
//!
//! The entry points are [`compile_effect`] and [`compile_shader`].
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

pub mod backend;
pub mod bundle;
pub mod cache;
pub mod confine;
pub mod diag;
pub mod effect;
pub mod glsl;
mod ir;
pub mod limits;
pub mod numeric;
pub mod plan;
mod reflect;
pub mod uniformity;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

pub use backend::Targets;
pub use bundle::Bundle;
pub use diag::{Diagnostic, Severity, Sources};
pub use glsl::analyze::Stage;

use effect::{Effect, Language, Locator, StageSource};
use glsl::analyze::StageInfo;
use glsl::parse::{Input, Parsed};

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
    /// Every file read (the effect, its stages, their includes) with the text read.
    pub read: Vec<(PathBuf, String)>,
}

/// A source that went into the content hash: (name relative to the effect, text, the path it
/// was read from — none for inline code).
type HashInput = (String, String, Option<PathBuf>);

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
    guarded(path, || compile_effect_inner(path, options))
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
    guarded(path, || compile_shader_inner(path, stage, options))
}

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
            "E0004",
            format!(
                "{}: geometry and tessellation shaders are not supported by WebGPU",
                path.display()
            ),
        )
        .with_note("WebGPU render pipelines have only vertex and fragment stages"))
    } else if ext(".comp") {
        Err(Diagnostic::error(
            "E0004",
            format!("{}: compute shaders are not effect stages", path.display()),
        ))
    } else {
        Err(Diagnostic::error(
            "E0003",
            format!(
                "{}: cannot tell the stage from the file name",
                path.display()
            ),
        )
        .with_note("use .vert/.vs or .frag/.fs, or pass --stage vert|frag"))
    }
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
                "E0901",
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

/// The error for a path that confinement refuses.
fn outside(v: &confine::Violation) -> Diagnostic {
    Diagnostic::error("E0030", v.to_string()).with_note(confine::Violation::help())
}

fn read_text(path: &Path, limit: usize) -> Result<String, Diagnostic> {
    let meta = std::fs::metadata(path).map_err(|e| {
        Diagnostic::error("E0002", format!("cannot read `{}`: {e}", path.display()))
    })?;
    if meta.len() > limit as u64 {
        return Err(Diagnostic::error(
            "E0011",
            format!(
                "`{}` is {} bytes; the limit is {limit} bytes",
                path.display(),
                meta.len()
            ),
        ));
    }
    let bytes = confine::read_file(path, limit as u64).map_err(|e| {
        Diagnostic::error("E0002", format!("cannot read `{}`: {e}", path.display()))
    })?;
    String::from_utf8(bytes)
        .map_err(|_| Diagnostic::error("E0002", format!("`{}` is not valid UTF-8", path.display())))
}

/// One stage's source, ready for parsing.
enum StageInput {
    Glsl(Parsed),
    Wgsl {
        text: String,
        file: usize,
        inputs: Vec<(PathBuf, String)>,
    },
}

/// Where a stage is declared in the effect file: the span of its entry, and the file and offset
/// of an inline source's text (when the RON string has no escapes, the text is verbatim there).
struct StageOrigin {
    entry: Option<diag::Span>,
    inline: Option<(usize, usize)>,
}

fn stage_origin(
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

fn load_stage(
    source: &StageSource,
    folder: &confine::Folder,
    effect_name: &str,
    stage: Stage,
    defines: &[String],
    sources: &mut Sources,
    origin: Option<&StageOrigin>,
) -> Result<StageInput, Diagnostic> {
    let (lang, path) = match source {
        StageSource::File(rel) => {
            if let Some(o) = origin {
                match stage_from_path(Path::new(rel)) {
                    Err(d) if d.code == "E0004" => {
                        return Err(d.with_primary(
                            o.entry.clone(),
                            format!("the {} stage", stage.short()),
                        ));
                    }
                    Ok(s) if s != stage => {
                        return Err(Diagnostic::error(
                            "E0005",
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
            let lang = if rel.ends_with(".wgsl") {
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
        (_, _, StageSource::Wgsl(text)) | (_, _, StageSource::Glsl(text)) => {
            let file = sources.add(inline_name, text.clone());
            Ok(StageInput::Wgsl {
                text: text.clone(),
                file,
                inputs: Vec::new(),
            })
        }
        (_, _, StageSource::File(_)) => Err(Diagnostic::error(
            "E0900",
            "internal error: unreachable stage source",
        )),
    }
}

fn compile_effect_inner(path: &Path, options: &Options) -> Result<Output, Failure> {
    let mut sources = Sources::new();
    let text = match read_text(path, limits::MAX_EFFECT_BYTES) {
        Ok(t) => t,
        Err(d) => return Err(Failure::one(d, sources)),
    };
    let file = sources.add(path.display().to_string(), text.clone());
    let effect = match effect::parse(&text, file) {
        Ok(e) => e,
        Err(d) => return Err(Failure::one(d, sources)),
    };
    let locator = Locator::new(&text, file);
    if let Some((key, span)) = locator.duplicates().first() {
        return Err(Failure::one(
            Diagnostic::error(
                "E0001",
                format!("invalid effect file: `{key}` is given twice"),
            )
            .with_primary(Some(span.clone()), "given again here")
            .with_secondary(locator.key(key), "first given here")
            .with_note("RON would silently keep the last one"),
            sources,
        ));
    }
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| effect.name.clone());
    let folder = confine::Folder::of_file(path, &options.access);
    let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();

    let mut diags = Vec::new();
    let features: BTreeSet<String> = options.features.iter().cloned().collect();
    for f in &features {
        if !effect.features.contains_key(f) {
            diags.push(
                Diagnostic::error("E0151", format!("the effect has no feature `{f}`"))
                    .with_primary(
                        locator.first(&["features", "name"]),
                        "features are declared here",
                    )
                    .with_note(format!(
                        "available: {}",
                        if effect.features.is_empty() {
                            "none".to_string()
                        } else {
                            effect
                                .features
                                .keys()
                                .cloned()
                                .collect::<Vec<_>>()
                                .join(", ")
                        }
                    )),
            );
        }
    }
    if !diags.is_empty() {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let defines: Vec<String> = features.iter().cloned().collect();

    let mut stages = Vec::new();
    for (stage, key, src) in [
        (Stage::Vertex, "vertex", &effect.vertex),
        (Stage::Fragment, "fragment", &effect.fragment),
    ] {
        let origin = stage_origin(&locator, &text, key, src);
        match load_stage(
            src,
            &folder,
            &name,
            stage,
            &defines,
            &mut sources,
            Some(&origin),
        ) {
            Ok(s) => stages.push((stage, s)),
            Err(d) => diags.push(d),
        }
    }
    if !diags.is_empty() {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let mut hash_inputs: Vec<HashInput> =
        vec![(relative(path, &dir), text.clone(), Some(path.to_path_buf()))];
    compile_stages(
        &name,
        Some((&effect, &locator)),
        stages,
        options,
        &features,
        sources,
        &mut hash_inputs,
        &dir,
        false,
    )
}

fn compile_shader_inner(
    path: &Path,
    stage: Option<Stage>,
    options: &Options,
) -> Result<Output, Failure> {
    let mut sources = Sources::new();
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "shader".into());
    let is_wgsl = name.ends_with(".wgsl");
    let stage = match stage {
        Some(s) => s,
        None => {
            let stem = if is_wgsl {
                &name[..name.len() - 5]
            } else {
                name.as_str()
            };
            match stage_from_path(Path::new(stem)) {
                Ok(s) => s,
                Err(d) => return Err(Failure::one(d, sources)),
            }
        }
    };
    let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let folder = confine::Folder::of_file(path, &options.access);
    let source = StageSource::File(name.clone());
    let input = match load_stage(
        &source,
        &folder,
        &name,
        stage,
        &options.features,
        &mut sources,
        None,
    ) {
        Ok(i) => i,
        Err(d) => return Err(Failure::one(d, sources)),
    };
    let features: BTreeSet<String> = options.features.iter().cloned().collect();
    let mut hash_inputs = Vec::new();
    compile_stages(
        &name,
        None,
        vec![(stage, input)],
        options,
        &features,
        sources,
        &mut hash_inputs,
        &dir,
        true,
    )
}

#[allow(clippy::too_many_arguments)]
fn compile_stages(
    name: &str,
    effect: Option<(&Effect, &Locator)>,
    stages: Vec<(Stage, StageInput)>,
    options: &Options,
    features: &BTreeSet<String>,
    mut sources: Sources,
    hash_inputs: &mut Vec<HashInput>,
    dir: &Path,
    single: bool,
) -> Result<Output, Failure> {
    let mut diags = Vec::new();

    // Analyze GLSL stages, their compatibility-profile built-ins made ordinary declarations.
    let mut stages = stages;
    let mut infos: Vec<StageInfo> = Vec::new();
    for (stage, input) in &mut stages {
        match input {
            StageInput::Glsl(parsed) => {
                parsed.struct_pads = glsl::layout::pad_structs(parsed);
                let implicit = match glsl::compat::lower(parsed, *stage) {
                    Ok(i) => i,
                    Err(mut e) => {
                        diags.append(&mut e);
                        continue;
                    }
                };
                match glsl::analyze::analyze(parsed, *stage) {
                    Ok(mut info) => {
                        info.implicit = implicit;
                        infos.push(info);
                    }
                    Err(mut e) => diags.append(&mut e),
                }
            }
            StageInput::Wgsl { .. } => {}
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let info_refs: Vec<&StageInfo> = infos.iter().collect();
    let mut plan = plan::plan(effect, &info_refs, features, &mut diags);
    let glsl_vertex = stages
        .iter()
        .any(|(s, i)| *s == Stage::Vertex && matches!(i, StageInput::Glsl(_)));
    let clip_depth = effect
        .and_then(|(e, _)| e.clip_depth)
        .unwrap_or(if glsl_vertex {
            effect::ClipDepth::Gl
        } else {
            effect::ClipDepth::WebGpu
        });
    plan.gl_clip_depth = clip_depth == effect::ClipDepth::Gl;
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }

    // Legalize and compile each stage.
    let mut compiled = Vec::new();
    let mut legalized = Vec::new();
    let mut renames = Vec::new();
    // Per compiled stage: the line map of its legalized text and that text's file id.
    let mut printed_stages = Vec::new();
    let strict = options.strict_uniformity
        || effect.is_some_and(|(e, _)| e.uniformity == effect::Uniformity::Strict);
    let base_level_only = |g: &naga::GlobalVariable| base_level_texture(g, effect, &plan);
    for (stage, input) in stages {
        match input {
            StageInput::Glsl(parsed) => {
                for (p, t) in &parsed.inputs {
                    hash_inputs.push((relative(p, dir), t.clone(), Some(p.clone())));
                }
                let Some(info) = infos.iter().find(|i| i.stage == stage) else {
                    continue;
                };
                let (printed, names) = match glsl::rewrite::rewrite(parsed, info, &plan) {
                    Ok(r) => r,
                    Err(mut e) => {
                        diags.append(&mut e);
                        continue;
                    }
                };
                let file = sources.add(
                    format!("{name} ({} stage, legalized)", stage.short()),
                    printed.text.clone(),
                );
                let locate = |r: std::ops::Range<usize>| printed.origin(r.start);
                let result = backend::parse_glsl(&printed, stage, file).and_then(|mut m| {
                    let policy = uniformity::Policy {
                        stage,
                        glsl: true,
                        strict,
                        base_level_only: &base_level_only,
                        locate: &locate,
                    };
                    diags.extend(uniformity::apply(&mut m, &policy));
                    backend::compile(m, stage, options.targets, Some(&printed), file)
                });
                match result {
                    Ok(c) => {
                        legalized.push((stage, printed.text.clone()));
                        renames.push((stage, names));
                        compiled.push((stage, c));
                        printed_stages.push((stage, Some(printed), file));
                    }
                    Err(mut e) => diags.append(&mut e),
                }
            }
            StageInput::Wgsl { text, file, inputs } => {
                for (p, t) in &inputs {
                    hash_inputs.push((relative(p, dir), t.clone(), Some(p.clone())));
                }
                if inputs.is_empty() {
                    hash_inputs.push((format!("inline {}", stage.short()), text.clone(), None));
                }
                let locate = |r: std::ops::Range<usize>| Some(diag::Span::new(file, r));
                let result = backend::parse_wgsl(&text, file).and_then(|mut m| {
                    let policy = uniformity::Policy {
                        stage,
                        glsl: false,
                        strict,
                        base_level_only: &base_level_only,
                        locate: &locate,
                    };
                    diags.extend(uniformity::apply(&mut m, &policy));
                    backend::compile(m, stage, options.targets, None, file)
                });
                match result {
                    Ok(c) => {
                        compiled.push((stage, c));
                        printed_stages.push((stage, None, file));
                    }
                    Err(mut e) => diags.append(&mut e),
                }
            }
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }

    let lint_input: Vec<_> = compiled
        .iter()
        .zip(&printed_stages)
        .map(|((stage, c), (_, printed, file))| (*stage, &c.module, printed.as_ref(), *file))
        .collect();
    numeric::lint(&lint_input, &mut diags);

    let reflected = reflect::reflect(
        effect.map(|(e, _)| e),
        &plan,
        &infos,
        &compiled,
        &renames,
        &mut diags,
    );
    if options.deny_warnings {
        for d in &mut diags {
            if d.severity == Severity::Warning {
                d.severity = Severity::Error;
                d.notes.push("warnings are errors (--deny-warnings)".into());
            }
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }

    // Content hash of everything that went in.
    let mut hasher = Sha256::new();
    hasher.update(COMPILER_VERSION.as_bytes());
    for f in features {
        hasher.update(b"\0feature\0");
        hasher.update(f.as_bytes());
    }
    hasher.update(format!("{:?}", options.targets).as_bytes());
    for (p, t, _) in hash_inputs.iter() {
        hasher.update(b"\0file\0");
        hasher.update(p.as_bytes());
        hasher.update(b"\0");
        hasher.update(t.as_bytes());
    }
    let content_hash = hex(&hasher.finalize());

    let mut files = Vec::new();
    let file_name = |stage: Stage, ext: &str| {
        if single {
            format!("{name}.{ext}")
        } else {
            format!("{name}.{}.{ext}", stage.short())
        }
    };
    let mut shaders = Vec::new();
    for (stage, c) in &compiled {
        let wgsl = file_name(*stage, "wgsl");
        let spirv = file_name(*stage, "spv");
        if options.targets.wgsl {
            files.push((wgsl.clone(), c.wgsl.clone().into_bytes()));
        }
        if options.targets.spirv {
            files.push((
                spirv.clone(),
                c.spirv.iter().flat_map(|w| w.to_le_bytes()).collect(),
            ));
        }
        for (ext, text) in &c.extra {
            files.push((file_name(*stage, ext), text.clone().into_bytes()));
        }
        shaders.push(bundle::Shader {
            stage: *stage,
            entry_point: "main".into(),
            wgsl,
            spirv,
        });
    }
    let (e_name, description, render, view, available) = match effect {
        Some((e, _)) => (
            e.name.clone(),
            e.description.clone(),
            e.render.clone(),
            e.view,
            e.features.clone(),
        ),
        None => (
            name.to_string(),
            String::new(),
            Default::default(),
            Default::default(),
            Default::default(),
        ),
    };
    let bundle = Bundle {
        name: e_name,
        description,
        compiler: COMPILER_VERSION.into(),
        content_hash,
        features: features.iter().cloned().collect(),
        available_features: available,
        shaders,
        textures: reflected.textures,
        uniform_block: reflected.uniform_block,
        vertex_inputs: reflected.vertex_inputs,
        varyings: reflected.varyings,
        render,
        view,
        clip_depth,
    };
    if !single {
        files.push((format!("{name}.bundle.ron"), bundle.to_ron().into_bytes()));
    }
    Ok(Output {
        name: name.to_string(),
        files,
        bundle,
        legalized,
        warnings: diags,
        sources,
        read: hash_inputs
            .iter()
            .filter_map(|(_, text, path)| path.clone().map(|p| (p, text.clone())))
            .collect(),
    })
}

/// The name of the effect texture bound at `g`, if its sampler reads only the base level (see
/// [`effect::TextureDecl::reads_base_level_only`]).
fn base_level_texture(
    g: &naga::GlobalVariable,
    effect: Option<(&Effect, &Locator)>,
    plan: &glsl::rewrite::Plan,
) -> Option<String> {
    let (e, _) = effect?;
    let b = g.binding.as_ref()?;
    if b.group != glsl::rewrite::TEXTURE_GROUP {
        return None;
    }
    let (name, _) = plan
        .units
        .iter()
        .find(|(_, u)| glsl::rewrite::texture_binding(**u) == b.binding)?;
    e.textures
        .get(name)
        .filter(|t| t.reads_base_level_only())
        .map(|_| name.clone())
}

/// A source's name for the content hash: relative to the effect's folder, so the same effect
/// hashes the same wherever the checkout lives.
fn relative(p: &Path, dir: &Path) -> String {
    let canonical = std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
    p.strip_prefix(&canonical)
        .or_else(|_| p.strip_prefix(dir))
        .map(Path::to_path_buf)
        .unwrap_or_else(|_| p.file_name().map(PathBuf::from).unwrap_or_default())
        .display()
        .to_string()
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
