//! Derivative uniformity: WGSL's uniformity analysis, conservatively, on the naga IR of a stage.
//!
//! WGSL lets implicit-derivative operations (`textureSample`, `textureSampleBias`,
//! `dpdx`/`dpdy`/`fwidth`) run only in uniform control flow. naga 30 does not check this
//! (`DISABLE_UNIFORMITY_REQ_FOR_FRAGMENT_STAGE` in its analyzer), but Chrome's WGSL compiler
//! (tint) does, and classic GLSL has no such rule, so ported shaders (parallax loops, early-out
//! branches, terrain blends) are rejected in the browser although naga accepts them.
//!
//! Consumes a [`Module`]; produces one [`Finding`] per derivative operation that may run in
//! non-uniform control flow, with the condition that makes it so.
//!
//! How, following the spec's design (WGSL §"Uniformity analysis"): every value carries a
//! [`Taint`], the set of things its uniformity depends on — "non-uniform" itself, the control
//! flow at the function's call site, and each parameter. Functions are analysed once each, callees
//! first (naga orders them so), into a [`Summary`] that call sites substitute into; so the
//! analysis visits each statement a bounded number of times (loops: at most [`MAX_LOOP_PASSES`]
//! passes, then everything they assign is taken as non-uniform).
//!
//! It over-approximates: where it cannot tell, a value is non-uniform. Reads of `var<private>`
//! (where naga's GLSL frontend keeps varyings and non-constant globals) are non-uniform, as they
//! are to tint; uniform-buffer reads, constants and texture handles are uniform; texture reads
//! are non-uniform whatever their coordinates. Control flow after a branch re-converges unless
//! the branch left the construct (`break`, `continue`, `return`) in non-uniform control flow;
//! `discard` is WGSL's demote-to-helper and does not disturb uniformity.
//!
//! The analysis itself is in `analysis` (taints, scopes, the per-function walk); this module
//! holds what it finds and what effectc does about it ([`apply`]).

mod analysis;

pub use analysis::analyze;

use crate::diag::Code;
use naga::{Expression, Function, GlobalVariable, Handle, Module, SampleLevel};

/// A function of the module, or an entry point (which naga keeps apart).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FunctionId {
    Function(Handle<Function>),
    EntryPoint(usize),
}

impl FunctionId {
    pub fn get(self, module: &Module) -> &Function {
        match self {
            FunctionId::Function(h) => &module.functions[h],
            FunctionId::EntryPoint(i) => &module.entry_points[i].function,
        }
    }

    fn get_mut(self, module: &mut Module) -> &mut Function {
        match self {
            FunctionId::Function(h) => &mut module.functions[h],
            FunctionId::EntryPoint(i) => &mut module.entry_points[i].function,
        }
    }
}

/// An expression of a function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Place {
    pub function: FunctionId,
    pub expr: Handle<Expression>,
}

/// The derivative operation found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operation {
    /// `textureSample` (implicit level of detail).
    Sample,
    /// `textureSampleBias`.
    SampleBias,
    /// `dpdx`, `dpdy`, `fwidth` and their coarse and fine forms.
    Derivative,
}

impl Operation {
    /// The operation as the GLSL programmer wrote it.
    pub fn glsl(self) -> &'static str {
        match self {
            Operation::Sample => "texture sampling with an implicit level of detail",
            Operation::SampleBias => "texture sampling with a bias",
            Operation::Derivative => "`dFdx`/`dFdy`/`fwidth`",
        }
    }
}

/// A derivative operation that may run in non-uniform control flow.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Finding {
    pub at: Place,
    pub op: Operation,
    /// The texture sampled, where it is a global (not a function parameter).
    pub image: Option<Handle<GlobalVariable>>,
    /// The condition that makes the control flow non-uniform, where one is known.
    pub cause: Option<Place>,
}

/// Whether the module already switches the derivative-uniformity rule off (a WGSL stage's own
/// `diagnostic(off, derivative_uniformity);`).
pub fn relaxed(module: &Module) -> bool {
    use naga::diagnostic_filter::{FilterableTriggeringRule, StandardFilterableTriggeringRule};
    // The innermost filter for the rule decides (WGSL: the nearest enclosing one).
    let mut node = module.diagnostic_filter_leaf;
    while let Some(h) = node {
        let Ok(n) = module.diagnostic_filters.try_get(h) else {
            return false;
        };
        if n.inner.triggering_rule
            == FilterableTriggeringRule::Standard(
                StandardFilterableTriggeringRule::DerivativeUniformity,
            )
        {
            return n.inner.new_severity == naga::diagnostic_filter::Severity::Off;
        }
        node = n.parent;
    }
    false
}

/// Adds the module-level `diagnostic(off, derivative_uniformity);` to the IR (the WGSL writer in
/// [`crate::backend`] writes module-level filters; naga's own does not).
pub fn relax(module: &mut Module) {
    use naga::diagnostic_filter::{
        DiagnosticFilter, DiagnosticFilterNode, FilterableTriggeringRule, Severity,
        StandardFilterableTriggeringRule,
    };
    if relaxed(module) {
        return;
    }
    let node = DiagnosticFilterNode {
        inner: DiagnosticFilter {
            new_severity: Severity::Off,
            triggering_rule: FilterableTriggeringRule::Standard(
                StandardFilterableTriggeringRule::DerivativeUniformity,
            ),
        },
        parent: module.diagnostic_filter_leaf,
    };
    module.diagnostic_filter_leaf =
        Some(module.diagnostic_filters.append(node, Default::default()));
}

/// Makes an implicit-level sample read the base level (`textureSampleLevel(…, 0.0)`); returns
/// whether it changed anything.
pub fn sample_base_level(module: &mut Module, at: Place) -> bool {
    let f = at.function.get_mut(module);
    match f.expressions.get_mut(at.expr) {
        Expression::ImageSample { level, .. }
            if matches!(level, SampleLevel::Auto | SampleLevel::Bias(_)) =>
        {
            *level = SampleLevel::Zero;
            true
        }
        _ => false,
    }
}

/// Every sample with an implicit level of detail, in every function: what a GLSL vertex stage's
/// `texture()` reads (its level of detail is 0; WGSL forbids implicit-level sampling there).
pub fn implicit_samples(module: &Module) -> Vec<Place> {
    let ids = module
        .functions
        .iter()
        .map(|(h, _)| FunctionId::Function(h))
        .chain((0..module.entry_points.len()).map(FunctionId::EntryPoint));
    let mut out = Vec::new();
    for id in ids {
        for (h, e) in id.get(module).expressions.iter() {
            if let Expression::ImageSample {
                level: SampleLevel::Auto | SampleLevel::Bias(_),
                ..
            } = e
            {
                out.push(Place {
                    function: id,
                    expr: h,
                });
            }
        }
    }
    out
}

/// What to do with a stage's findings.
pub struct Policy<'a> {
    pub stage: crate::Stage,
    /// The stage was written in GLSL (whose vertex-stage `texture()` reads level 0).
    pub glsl: bool,
    /// `uniformity: Strict` or `--strict-uniformity`: a finding is an error.
    pub strict: bool,
    /// For a texture global: its name, when its sampler state reads only the base level with the
    /// same filter for minification and magnification, so that level 0 is exactly what an
    /// implicit level of detail would read.
    pub base_level_only: &'a dyn Fn(&GlobalVariable) -> Option<String>,
    /// A span of the stage's naga source → the place in the user's file.
    pub locate: &'a dyn Fn(std::ops::Range<usize>) -> Option<crate::diag::Span>,
}

/// Makes a stage's derivative operations valid WGSL for every implementation:
///
/// - a GLSL vertex stage's implicit-level samples read level 0, as GLSL defines them there;
/// - in a fragment stage, a sample in non-uniform control flow of a texture whose sampler reads
///   only its base level is rewritten to read level 0 (exact: the result is the same);
/// - any other derivative operation in non-uniform control flow gets a W0030 warning (an error
///   when strict) and the module `diagnostic(off, derivative_uniformity);`.
///
/// Returns the diagnostics.
pub fn apply(module: &mut Module, policy: &Policy) -> Vec<crate::Diagnostic> {
    use crate::Stage;
    if policy.stage == Stage::Vertex && policy.glsl {
        for at in implicit_samples(module) {
            sample_base_level(module, at);
        }
        return Vec::new();
    }
    if policy.stage != Stage::Fragment || relaxed(module) {
        return Vec::new();
    }
    let mut diags = Vec::new();
    for finding in analyze(module) {
        let exact = match (finding.op, finding.image) {
            (Operation::Sample | Operation::SampleBias, Some(g)) => {
                (policy.base_level_only)(&module.global_variables[g])
            }
            _ => None,
        };
        if exact.is_some() && sample_base_level(module, finding.at) {
            continue;
        }
        diags.push(warning(module, &finding, policy));
    }
    if !diags.is_empty() && !policy.strict {
        relax(module);
    }
    diags
}

fn warning(module: &Module, finding: &Finding, policy: &Policy) -> crate::Diagnostic {
    let mut d = crate::Diagnostic::warning(
        Code::NonUniformDerivative,
        format!("{} in non-uniform control flow", finding.op.glsl()),
    )
    .with_primary(
        span_of(module, finding.at).and_then(|r| (policy.locate)(r)),
        "this needs screen-space derivatives, but neighbouring pixels may not all run it",
    );
    if let Some(cause) = finding.cause {
        let label = "this condition can differ between neighbouring pixels";
        if let Some(s) = span_of(module, cause).and_then(|r| (policy.locate)(r)) {
            if d.labels.first().is_some_and(|l| l.span == s) {
                d = d.with_note(format!("on this line, {label}"));
            } else {
                d = d.with_secondary(Some(s), label);
            }
        }
    }
    d = d.with_note(
        "WebGPU requires uniform control flow here and Chrome rejects the shader; classic GLSL leaves the derivatives undefined inside the branch",
    );
    if policy.strict {
        d.severity = crate::Severity::Error;
        d.with_note("an error because the effect sets `uniformity: Strict` (or --strict-uniformity is given)")
    } else {
        d.with_note("effectc wrote `diagnostic(off, derivative_uniformity);` into the stage's WGSL so that browsers accept it; to be free of it, sample before the branch, use textureLod/textureGrad, or declare the texture `mipmaps: false` with a base-level filter")
    }
}

fn span_of(module: &Module, at: Place) -> Option<std::ops::Range<usize>> {
    crate::ir::expression_span(at.function.get(module), at.expr)
}
