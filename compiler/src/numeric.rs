//! Numeric lints: patterns in the compiled naga IR that give NaN, lose precision or change the
//! result without any error.
//!
//! Consumes the compiled modules of an effect (with the legalized text's line map, to put the
//! warning on the user's line); produces warnings:
//!
//! - W0020 `asin`/`acos` of a value not clamped to [−1, 1]: rounding makes `z / length(p)`
//!   1 + ε at a pole, and asin(1 + ε) is NaN.
//! - W0021 `atan(y / x)` where `atan(y, x)` is meant: the quotient loses the quadrant and is
//!   infinite at x = 0.
//! - W0022 `reflect(I, N)` with an `N` that is not normalised: reflect assumes a unit normal.
//! - W0023 a varying normalised in the vertex stage and used by `dot`, `reflect`, `refract`,
//!   `faceforward` or `length` in the fragment stage without being normalised again:
//!   interpolation shortens unit vectors between the vertices. (A lookup direction for a cube
//!   map is not flagged: its length does not matter.)

use naga::{Expression, Function, Handle, MathFunction, Module, Statement};

use crate::Stage;
use crate::backend::CompiledStage;
use crate::diag::{Code, Diagnostic, Span};
use crate::glsl::show::Printed;

/// Runs every numeric lint on the stages of one effect.
pub(crate) fn lint(stages: &[CompiledStage], diags: &mut Vec<Diagnostic>) {
    let mut normalized_varyings = Vec::new();
    for s in stages {
        if s.stage == Stage::Vertex {
            normalized_varyings = varyings_normalized(&s.out.module);
        }
    }
    for s in stages {
        let (stage, module, printed, file) =
            (&s.stage, &s.out.module, s.legalized.as_ref(), &s.file);
        for (_, f) in module.functions.iter() {
            let cx = Cx::new(module, f);
            for (h, e) in f.expressions.iter() {
                let Expression::Math { fun, arg, arg1, .. } = *e else {
                    continue;
                };
                let at = |d: Diagnostic| located(d, f, h, printed, *file);
                match fun {
                    MathFunction::Asin | MathFunction::Acos if !cx.clamped(arg, 0) => {
                        let name = if fun == MathFunction::Asin {
                            "asin"
                        } else {
                            "acos"
                        };
                        diags.push(at(Diagnostic::warning(
                            Code::UnclampedAsin,
                            format!("`{name}` of a value that is not clamped to [-1, 1]"),
                        )
                        .with_note(format!(
                            "rounding can take a ratio such as z / length(p) to 1 + ε, and {name}(1 + ε) is NaN: write {name}(clamp(x, -1.0, 1.0))"
                        ))));
                    }
                    MathFunction::Atan
                        if matches!(
                            f.expressions[arg],
                            Expression::Binary {
                                op: naga::BinaryOperator::Divide,
                                ..
                            }
                        ) =>
                    {
                        diags.push(at(Diagnostic::warning(
                            Code::AtanQuotient,
                            "`atan(y / x)` loses the quadrant and divides by zero at x = 0",
                        )
                        .with_note(
                            "write atan(y, x): it covers the whole circle and is defined at x = 0",
                        )));
                    }
                    MathFunction::Reflect => {
                        if let Some(n) = arg1
                            && !cx.normalized(n, 0)
                        {
                            diags.push(at(Diagnostic::warning(
                                Code::ReflectUnnormalized,
                                "`reflect` with a normal that is not normalised",
                            )
                            .with_note("reflect(I, N) = I - 2 dot(N, I) N assumes |N| = 1; write reflect(I, normalize(N))")));
                        }
                    }
                    _ => {}
                }
                if *stage == Stage::Fragment
                    && matches!(
                        fun,
                        MathFunction::Dot
                            | MathFunction::Reflect
                            | MathFunction::Refract
                            | MathFunction::FaceForward
                            | MathFunction::Length
                    )
                {
                    for a in [Some(arg), arg1].into_iter().flatten() {
                        if let Some(name) = cx.raw_global(a, 0)
                            && normalized_varyings.contains(&name)
                        {
                            diags.push(at(Diagnostic::warning(
                                Code::VaryingNotRenormalized,
                                format!("the varying `{name}` is normalised per vertex but used here without normalising it again"),
                            )
                            .with_note("interpolating unit vectors gives shorter ones between the vertices; write normalize(...) in the fragment stage")));
                        }
                    }
                }
            }
        }
    }
}

fn located(
    d: Diagnostic,
    f: &Function,
    h: Handle<Expression>,
    printed: Option<&Printed>,
    file: usize,
) -> Diagnostic {
    let Some(range) = crate::ir::expression_span(f, h) else {
        return d;
    };
    match printed.and_then(|p| p.origin(range.start)) {
        Some(origin) => d.with_primary(Some(origin), "here"),
        None => d.with_primary(Some(Span::new(file, range)), "here"),
    }
}

/// Names of the vertex stage's private globals (its outputs, as naga's GLSL frontend writes
/// them) that are only ever assigned `normalize(...)`.
fn varyings_normalized(module: &Module) -> Vec<String> {
    let mut out = Vec::new();
    for (g, var) in module.global_variables.iter() {
        if var.space != naga::AddressSpace::Private {
            continue;
        }
        let Some(name) = &var.name else { continue };
        let mut stores = 0;
        let mut all_normalized = true;
        for (_, f) in module.functions.iter() {
            let cx = Cx::new(module, f);
            for_each_store(&f.body, &mut |pointer, value| {
                if matches!(f.expressions[pointer], Expression::GlobalVariable(h) if h == g) {
                    stores += 1;
                    all_normalized &= cx.normalized(value, 0);
                }
            });
        }
        if stores > 0 && all_normalized {
            out.push(name.clone());
        }
    }
    out
}

fn for_each_return(block: &naga::Block, f: &mut dyn FnMut(Handle<Expression>)) {
    crate::ir::for_each_statement(block, &mut |s| {
        if let Statement::Return { value: Some(v) } = s {
            f(*v);
        }
    });
}

fn for_each_store(block: &naga::Block, f: &mut dyn FnMut(Handle<Expression>, Handle<Expression>)) {
    crate::ir::for_each_statement(block, &mut |s| {
        if let Statement::Store { pointer, value } = s {
            f(*pointer, *value);
        }
    });
}

struct Cx<'a> {
    module: &'a Module,
    f: &'a Function,
    /// Locals being followed: a value stored back into its own variable (`n = -n;`) keeps the
    /// property if the other values have it.
    visiting: std::cell::RefCell<Vec<Handle<naga::LocalVariable>>>,
}

impl<'a> Cx<'a> {
    fn new(module: &'a Module, f: &'a Function) -> Self {
        Cx {
            module,
            f,
            visiting: Default::default(),
        }
    }
}

/// How far a value is followed through local variables (GLSL's `vec3 N = normalize(n);`).
const DEPTH: usize = 8;

impl Cx<'_> {
    /// The values stored into a local variable (and its initialiser).
    fn local_values(&self, lv: Handle<naga::LocalVariable>) -> Vec<Handle<Expression>> {
        let mut values: Vec<Handle<Expression>> =
            self.f.local_variables[lv].init.into_iter().collect();
        for_each_store(&self.f.body, &mut |pointer, value| {
            if matches!(self.f.expressions[pointer], Expression::LocalVariable(h) if h == lv) {
                values.push(value);
            }
        });
        values
    }

    /// Whether every value `e` can be is a property `p` of its defining expression, looking
    /// through loads of local variables.
    fn all_through_locals(
        &self,
        e: Handle<Expression>,
        depth: usize,
        p: &dyn Fn(&Self, Handle<Expression>, usize) -> bool,
    ) -> Option<bool> {
        if depth > DEPTH {
            return Some(false);
        }
        if let Expression::Load { pointer } = self.f.expressions[e]
            && let Expression::LocalVariable(lv) = self.f.expressions[pointer]
        {
            if self.visiting.borrow().contains(&lv) {
                return Some(true);
            }
            self.visiting.borrow_mut().push(lv);
            let values = self.local_values(lv);
            let all = !values.is_empty() && values.iter().all(|v| p(self, *v, depth + 1));
            self.visiting.borrow_mut().retain(|v| *v != lv);
            return Some(all);
        }
        None
    }

    fn normalized(&self, e: Handle<Expression>, depth: usize) -> bool {
        if let Some(r) = self.all_through_locals(e, depth, &|cx, v, d| cx.normalized(v, d)) {
            return r;
        }
        match self.f.expressions[e] {
            Expression::Math {
                fun: MathFunction::Normalize | MathFunction::FaceForward,
                ..
            } => true,
            // reflect of unit vectors is a unit vector.
            Expression::Math {
                fun: MathFunction::Reflect,
                arg,
                arg1: Some(n),
                ..
            } => self.normalized(arg, depth + 1) && self.normalized(n, depth + 1),
            Expression::Unary {
                op: naga::UnaryOperator::Negate,
                expr,
            } => self.normalized(expr, depth + 1),
            Expression::Select { accept, reject, .. } => {
                self.normalized(accept, depth + 1) && self.normalized(reject, depth + 1)
            }
            // A helper that returns `normalize(...)` on every path.
            Expression::CallResult(callee) => {
                let f = &self.module.functions[callee];
                let cx = Cx::new(self.module, f);
                let mut values = Vec::new();
                for_each_return(&f.body, &mut |v| values.push(v));
                !values.is_empty() && values.iter().all(|v| cx.normalized(*v, depth + 1))
            }
            // A parameter is whatever the callers pass: not known here, so not flagged.
            Expression::FunctionArgument(_) => true,
            // A constant of unit length (`vec3(0.0, 0.0, 1.0)`).
            Expression::Compose { ref components, .. } => {
                let mut sum = 0.0f64;
                for &c in components {
                    match self.f.expressions[c] {
                        Expression::Literal(naga::Literal::F32(v)) => sum += f64::from(v).powi(2),
                        _ => return false,
                    }
                }
                (sum - 1.0).abs() < 1e-6
            }
            _ => false,
        }
    }

    fn clamped(&self, e: Handle<Expression>, depth: usize) -> bool {
        if let Some(r) = self.all_through_locals(e, depth, &|cx, v, d| cx.clamped(v, d)) {
            return r;
        }
        match self.f.expressions[e] {
            Expression::Math {
                fun:
                    MathFunction::Clamp | MathFunction::Saturate | MathFunction::Min | MathFunction::Max,
                ..
            } => true,
            Expression::Literal(l) => match l {
                naga::Literal::F32(v) => (-1.0..=1.0).contains(&v),
                naga::Literal::F64(v) => (-1.0..=1.0).contains(&v),
                _ => false,
            },
            Expression::Unary {
                op: naga::UnaryOperator::Negate,
                expr,
            } => self.clamped(expr, depth + 1),
            Expression::FunctionArgument(_) => true,
            // Trigonometric values are within [-1, 1] already.
            Expression::Math {
                fun: MathFunction::Sin | MathFunction::Cos,
                ..
            } => true,
            _ => false,
        }
    }

    /// The name of the global `e` loads, directly or through a local copy, without any
    /// operation in between.
    fn raw_global(&self, e: Handle<Expression>, depth: usize) -> Option<String> {
        if depth > DEPTH {
            return None;
        }
        let Expression::Load { pointer } = self.f.expressions[e] else {
            return None;
        };
        match self.f.expressions[pointer] {
            Expression::GlobalVariable(g) => self.module.global_variables[g].name.clone(),
            Expression::LocalVariable(lv) => {
                let values = self.local_values(lv);
                match values.as_slice() {
                    [one] => self.raw_global(*one, depth + 1),
                    _ => None,
                }
            }
            _ => None,
        }
    }
}
