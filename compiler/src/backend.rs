//! naga: legalized GLSL (or WGSL) → validated naga Module → WGSL, SPIR-V and, on request, GLSL,
//! MSL and HLSL. The WGSL written is parsed and validated again, so what the runtime is fed is
//! known to be valid WGSL, not only a valid module.
//!
//! Consumes one stage's source text; produces the [`Module`] with its info and the target
//! outputs. naga's errors become [`Diagnostic`]s; their spans are into the legalized text, and
//! [`show::Printed::origin`] maps them back to the user's line.

use naga::Module;
use naga::back::spv::WriterFlags as SpvFlags;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

use crate::Stage;
use crate::diag::{Code, Diagnostic, Span};
use crate::glsl::show::Printed;

/// Which outputs to write besides the bundle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Targets {
    pub wgsl: bool,
    pub spirv: bool,
    pub glsl: bool,
    pub msl: bool,
    pub hlsl: bool,
}

impl Default for Targets {
    fn default() -> Self {
        Targets {
            wgsl: true,
            spirv: true,
            glsl: false,
            msl: false,
            hlsl: false,
        }
    }
}

impl Targets {
    /// Parses `wgsl,spirv,glsl,msl,hlsl`.
    pub fn parse(list: &str) -> Result<Targets, String> {
        let mut t = Targets {
            wgsl: false,
            spirv: false,
            glsl: false,
            msl: false,
            hlsl: false,
        };
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            match item {
                "wgsl" => t.wgsl = true,
                "spirv" | "spv" => t.spirv = true,
                "glsl" => t.glsl = true,
                "msl" | "metal" => t.msl = true,
                "hlsl" => t.hlsl = true,
                other => {
                    return Err(format!(
                        "unknown target `{other}` (expected wgsl, spirv, glsl, msl or hlsl)"
                    ));
                }
            }
        }
        Ok(t)
    }
}

/// A stage compiled by naga.
pub struct Compiled {
    pub module: Module,
    pub info: ModuleInfo,
    pub wgsl: String,
    /// Empty unless [`Targets::spirv`].
    pub spirv: Vec<u32>,
    /// Extra targets: (file extension, text).
    pub extra: Vec<Extra>,
}

/// One compiled stage: what the lints, reflection and the output files need of it.
pub struct CompiledStage {
    pub stage: Stage,
    /// Its entry point's name (`main` for GLSL).
    pub entry: String,
    /// naga's module and validation info, and the target texts.
    pub out: Compiled,
    /// For a GLSL stage: the legalized GLSL 450 naga read, with its line map to the user's text.
    pub legalized: Option<Printed>,
    /// The file id of the text naga read (the legalized text, or the WGSL source).
    pub file: crate::diag::FileId,
    /// For a GLSL stage: the legalizer's renames of the user's names.
    pub renames: Option<crate::glsl::rewrite::Renames>,
}

/// The capabilities WebGPU offers a shader.
fn capabilities() -> Capabilities {
    Capabilities::empty()
}

fn validator() -> Validator {
    Validator::new(ValidationFlags::all(), capabilities())
}

/// SPIR-V for wgpu: no coordinate-space adjustment (wgpu's Vulkan backend already flips Y; with
/// naga's flag the frame comes out upside down), and no debug info (so debug and release builds
/// of effectc write the same bytes).
pub fn spirv_options() -> naga::back::spv::Options<'static> {
    naga::back::spv::Options {
        flags: SpvFlags::LABEL_VARYINGS | SpvFlags::CLAMP_FRAG_DEPTH,
        ..naga::back::spv::Options::default()
    }
}

/// Parses legalized GLSL with naga.
pub fn parse_glsl(
    printed: &Printed,
    stage: Stage,
    legalized_file: usize,
) -> Result<Module, Vec<Diagnostic>> {
    let mut frontend = naga::front::glsl::Frontend::default();
    frontend
        .parse(
            &naga::front::glsl::Options::from(stage.naga()),
            &printed.text,
        )
        .map_err(|errors| {
            errors
                .errors
                .iter()
                .map(|e| {
                    let range = e.meta.to_range();
                    located(
                        Diagnostic::error(Code::Frontend, format!("GLSL error: {}", e.kind)),
                        range,
                        printed,
                        legalized_file,
                    )
                })
                .collect()
        })
}

/// Parses a WGSL stage.
pub fn parse_wgsl(text: &str, file: usize) -> Result<Module, Vec<Diagnostic>> {
    naga::front::wgsl::parse_str(text).map_err(|e| {
        let mut d = Diagnostic::error(Code::Frontend, format!("WGSL error: {}", e.message()));
        for (span, label) in e.labels() {
            if let Some(r) = span.to_range() {
                d = d.with_primary(Some(Span::new(file, r)), label.to_string());
            }
        }
        vec![d]
    })
}

/// Attaches a label at the user's line for a span into the legalized text, and shows the
/// legalized line as a secondary label.
fn located(
    mut d: Diagnostic,
    range: Option<std::ops::Range<usize>>,
    printed: &Printed,
    legalized_file: usize,
) -> Diagnostic {
    let Some(range) = range else { return d };
    match printed.origin(range.start) {
        Some(origin) => {
            d = d.with_primary(Some(origin), "in this code").with_secondary(
                Some(Span::new(legalized_file, range)),
                "naga reported this in the legalized GLSL",
            );
        }
        None => {
            d = d.with_primary(Some(Span::new(legalized_file, range)), "here");
        }
    }
    d
}

/// Validates a module and writes the requested targets.
pub fn compile(
    module: Module,
    stage: Stage,
    targets: Targets,
    read_back: ReadBack,
    printed: Option<&Printed>,
    file: usize,
) -> Result<Compiled, Vec<Diagnostic>> {
    let info = validate(&module, printed, file)?;
    emit_located(module, info, stage, targets, read_back, printed, file)
}

/// When the written WGSL is read back: parsed and validated again, as wgpu and browsers will
/// read it. That re-reading checks naga's WGSL writer (E0302) and costs about a quarter of a
/// compile; an expression nested too deeply for WGSL's parsers (E0303) is found either way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ReadBack {
    /// Every stage's WGSL.
    #[default]
    Always,
    /// Only WGSL whose brackets nest deeply enough to come near the parsers' limit.
    WhenDeep,
}

/// Bracket nesting (`(`, `[`, `{`) at which `ReadBack::WhenDeep` reads the WGSL back. naga's
/// WGSL parser counts a level for each statement and each expression it enters, and every
/// level past the first few opens a bracket, so text that nests brackets less deeply than
/// this stays well clear of its 200.
const DEEP_BRACKETS: usize = 64;

/// Deepest bracket nesting of a WGSL text (naga writes no comments or strings).
fn bracket_depth(wgsl: &str) -> usize {
    let (mut depth, mut deepest) = (0usize, 0usize);
    for b in wgsl.bytes() {
        match b {
            b'(' | b'[' | b'{' => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    deepest
}

/// Writes the targets of a validated module, an extra target's failure placed at the call it
/// stops on.
pub fn emit_located(
    module: Module,
    info: ModuleInfo,
    stage: Stage,
    targets: Targets,
    read_back: ReadBack,
    printed: Option<&Printed>,
    file: usize,
) -> Result<Compiled, Vec<Diagnostic>> {
    if !(targets.glsl || targets.msl || targets.hlsl) {
        return emit(module, info, stage, targets, read_back);
    }
    // Kept to place an error of an extra target's writer (only when one is asked for).
    let copy = module.clone();
    emit(module, info, stage, targets, read_back).map_err(|diags| {
        diags
            .into_iter()
            .map(|d| {
                let range = quoted(&d.message).and_then(|w| first_math_call(&copy, &w));
                match (d.code, range, printed) {
                    (Code::TargetUnsupported, Some(r), Some(p)) => located(d, Some(r), p, file),
                    (Code::TargetUnsupported, Some(r), None) => {
                        d.with_primary(Some(Span::new(file, r)), "here")
                    }
                    _ => d,
                }
            })
            .collect()
    })
}

/// The first word in single quotes (`'Inverse'`) of a message.
fn quoted(message: &str) -> Option<String> {
    let (_, rest) = message.split_once('\'')?;
    let (word, _) = rest.split_once('\'')?;
    Some(word.to_string())
}

/// The span of the first call of the standard function naga's writers call `name`.
fn first_math_call(module: &Module, name: &str) -> Option<std::ops::Range<usize>> {
    let functions = module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|e| &e.function));
    for f in functions {
        for (h, e) in f.expressions.iter() {
            if let naga::Expression::Math { fun, .. } = e
                && format!("{fun:?}") == name
            {
                return crate::ir::expression_span(f, h);
            }
        }
    }
    None
}

/// naga's validation with effectc's capabilities, its error as one sentence.
pub(crate) fn validate_plain(module: &Module) -> Result<ModuleInfo, String> {
    validator()
        .validate(module)
        .map_err(|e| error_chain(e.as_inner()))
}

/// naga's validator with every check, as WebGPU's capabilities allow.
pub fn validate(
    module: &Module,
    printed: Option<&Printed>,
    file: usize,
) -> Result<ModuleInfo, Vec<Diagnostic>> {
    validator().validate(module).map_err(|e| {
        let message = error_chain(e.as_inner());
        // naga lists the function's span (its header), then the expressions involved; the last
        // expression after the header is the statement at fault (others may be globals).
        let spans: Vec<(std::ops::Range<usize>, bool)> = e
            .spans()
            .filter_map(|(s, label)| s.to_range().map(|r| (r, label.contains("Expression"))))
            .collect();
        let function = spans.first().map(|(r, _)| r.clone());
        let span = spans
            .iter()
            .rev()
            .find(|(r, is_expr)| {
                *is_expr && function.as_ref().is_some_and(|f| f.start <= r.start)
            })
            .map(|(r, _)| r.clone())
            .or(function);
        let mut d = Diagnostic::error(Code::Validation, format!("validation failed: {message}"));
        if message.contains("doesn't match the type stored in") {
            d = d.with_note("the value's type differs from the variable's (a vec3 stored into a vec4, say); [N] are naga's numbers for expressions");
        }
        vec![match printed {
            Some(p) => located(d, span, p, file),
            None => d.with_primary(span.map(|r| Span::new(file, r)), "here"),
        }]
    })
}

/// Writes WGSL (and reads it back as `read_back` says), and SPIR-V and the extra targets
/// where they are asked for.
pub fn emit(
    module: Module,
    info: ModuleInfo,
    stage: Stage,
    targets: Targets,
    read_back: ReadBack,
) -> Result<Compiled, Vec<Diagnostic>> {
    let internal = |what: &str, e: &dyn std::fmt::Display| {
        vec![Diagnostic::error(
            Code::Internal,
            format!("internal error: naga could not write {what}: {e}"),
        )]
    };
    // An extra target naga's writer cannot express (MSL has no `inverse` in naga 30) is the
    // user's choice of target, not a compiler bug.
    let unsupported = |what: &str, e: &dyn std::fmt::Display| {
        vec![
            Diagnostic::error(
                Code::TargetUnsupported,
                format!(
                    "naga cannot write the {} stage as {what}: {e}",
                    stage.short()
                ),
            )
            .with_note(format!(
                "WGSL and SPIR-V can be written; leave {} out of --target",
                what.to_lowercase()
            )),
        ]
    };

    let wgsl = directives(&module)
        + &naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())
            .map_err(|e| {
                if e.to_string().contains("fall-through") {
                    vec![
                        Diagnostic::error(
                            Code::FallThrough,
                            format!(
                                "a `switch` case of the {} stage falls through to the next",
                                stage.short()
                            ),
                        )
                        .with_note("WGSL has no fall-through between cases: end each case with `break` (or `return`), repeating the shared code"),
                    ]
                } else {
                    internal("WGSL", &e)
                }
            })?;
    // The WGSL must itself parse and validate, as wgpu and browsers will read it.
    if read_back == ReadBack::Always || bracket_depth(&wgsl) >= DEEP_BRACKETS {
        round_trip(&wgsl, stage)?;
    }
    let (spirv, extra) = other_targets(&module, &info, stage, targets, &internal, &unsupported)?;

    Ok(Compiled {
        module,
        info,
        wgsl,
        spirv,
        extra,
    })
}

/// An extra target's text, with its file extension (`metal`, `hlsl`, `330.glsl`).
pub type Extra = (&'static str, String);

/// The written WGSL parsed and validated again, as wgpu and browsers will read it.
fn round_trip(wgsl: &str, stage: Stage) -> Result<(), Vec<Diagnostic>> {
    match naga::front::wgsl::parse_str(wgsl) {
        Ok(m) => {
            if let Err(e) = validator().validate(&m) {
                return Err(vec![Diagnostic::error(
                    Code::WgslRoundTrip,
                    format!(
                        "the WGSL written for the {} stage does not validate: {}",
                        stage.short(),
                        error_chain(e.as_inner())
                    ),
                )]);
            }
        }
        Err(e) if e.emit_to_string(wgsl).contains("recursion limit") => {
            // Not a compiler bug: wgpu's own WGSL parser would refuse the shader the same way.
            return Err(vec![
                Diagnostic::error(
                    Code::TooDeep,
                    format!(
                        "an expression of the {} stage is nested too deeply for WGSL",
                        stage.short()
                    ),
                )
                .with_note("naga's WGSL parser (wgpu's too) stops at 200 levels of nesting; split the expression into several statements"),
            ]);
        }
        Err(e) => {
            return Err(vec![Diagnostic::error(
                Code::WgslRoundTrip,
                format!(
                    "the WGSL written for the {} stage does not parse: {}",
                    stage.short(),
                    e.message()
                ),
            )]);
        }
    }

    Ok(())
}

/// What a writer's failure becomes: an internal error, or a target the user chose that naga's
/// writer cannot express.
type WriterError<'a> = dyn Fn(&str, &dyn std::fmt::Display) -> Vec<Diagnostic> + 'a;

/// SPIR-V and the extra targets asked for.
fn other_targets(
    module: &Module,
    info: &ModuleInfo,
    stage: Stage,
    targets: Targets,
    internal: &WriterError,
    unsupported: &WriterError,
) -> Result<(Vec<u32>, Vec<Extra>), Vec<Diagnostic>> {
    // The stage's entry point (`main` for GLSL; a WGSL or SPIR-V stage keeps its own name).
    let entry = module
        .entry_points
        .iter()
        .find(|e| e.stage == stage.naga())
        .map_or_else(|| "main".to_string(), |e| e.name.clone());
    // Written only when asked for, as the extra targets are: nothing else reads it.
    let spirv = if targets.spirv {
        let pipeline = naga::back::spv::PipelineOptions {
            shader_stage: stage.naga(),
            entry_point: entry.clone(),
        };
        naga::back::spv::write_vec(module, info, &spirv_options(), Some(&pipeline))
            .map_err(|e| internal("SPIR-V", &e))?
    } else {
        Vec::new()
    };

    let mut extra = Vec::new();
    if targets.glsl {
        for (ext, version) in [
            (
                "es300.glsl",
                naga::back::glsl::Version::Embedded {
                    version: 300,
                    is_webgl: true,
                },
            ),
            ("330.glsl", naga::back::glsl::Version::Desktop(330)),
        ] {
            let mut out = String::new();
            let options = naga::back::glsl::Options {
                version,
                ..naga::back::glsl::Options::default()
            };
            let pipeline = naga::back::glsl::PipelineOptions {
                shader_stage: stage.naga(),
                entry_point: entry.clone(),
                multiview: None,
            };
            let mut w = naga::back::glsl::Writer::new(
                &mut out,
                module,
                info,
                &options,
                &pipeline,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .map_err(|e| unsupported("GLSL", &e))?;
            w.write().map_err(|e| unsupported("GLSL", &e))?;
            extra.push((ext, out));
        }
    }
    if targets.msl {
        let pipeline = naga::back::msl::PipelineOptions {
            entry_point: Some((stage.naga(), entry.clone())),
            ..Default::default()
        };
        let (text, _) = naga::back::msl::write_string(
            module,
            info,
            // Metal 2.1 (macOS 10.14, iOS 12): what every device WebGPU runs on has, and what
            // instance ids and the like need (naga's default, 1.0, lacks them).
            &naga::back::msl::Options {
                lang_version: (2, 1),
                ..naga::back::msl::Options::default()
            },
            &pipeline,
        )
        .map_err(|e| unsupported("MSL", &e))?;
        extra.push(("metal", text));
    }
    if targets.hlsl {
        let mut out = String::new();
        let options = naga::back::hlsl::Options::default();
        let pipeline = naga::back::hlsl::PipelineOptions {
            entry_point: Some((stage.naga(), entry.clone())),
        };
        let mut w = naga::back::hlsl::Writer::new(&mut out, &options, &pipeline);
        w.write(module, info, None)
            .map_err(|e| unsupported("HLSL", &e))?;
        extra.push(("hlsl", out));
    }

    Ok((spirv, extra))
}

/// The module's `diagnostic(…);` directives (naga 30's WGSL writer drops them; its WGSL frontend
/// reads them into `Module::diagnostic_filters`), outermost first.
pub(crate) fn directives(module: &Module) -> String {
    use naga::diagnostic_filter::Severity;
    let mut chain = Vec::new();
    let mut node = module.diagnostic_filter_leaf;
    while let Some(h) = node {
        let Ok(n) = module.diagnostic_filters.try_get(h) else {
            break;
        };
        chain.push(&n.inner);
        node = n.parent;
    }
    let mut out = String::new();
    for filter in chain.iter().rev() {
        let severity = match filter.new_severity {
            Severity::Off => "off",
            Severity::Info => "info",
            Severity::Warning => "warning",
            Severity::Error => "error",
        };
        let rule = filter.triggering_rule.display_wgsl_ident();
        out.push_str(&format!("diagnostic({severity}, {rule});\n"));
    }
    if !out.is_empty() {
        out.push('\n');
    }
    out
}

/// An error and its sources, as one sentence.
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut source = e.source();
    while let Some(inner) = source {
        s.push_str(": ");
        s.push_str(&inner.to_string());
        source = inner.source();
    }
    s
}
