//! The uniformity analysis proper: every value's [`Taint`], each function's [`Summary`] for
//! its call sites, variables as a chain of scopes, and the walk over a function's statements
//! (see the parent module for the design).

use naga::{
    Block, Expression, Function, GlobalVariable, Handle, Module, SampleLevel, Statement, TypeInner,
};

use super::{Finding, FunctionId, Operation, Place};

/// What a value's uniformity depends on: bit 0 non-uniform, bit 1 the call site's control flow,
/// bit 2 + i the function's parameter i.
type Taint = u64;

const NON_UNIFORM: Taint = 1;
const CALLER_FLOW: Taint = 2;

/// Loop bodies are analysed at most this many times; the last pass takes everything as
/// non-uniform, so the result stays conservative.
const MAX_LOOP_PASSES: usize = 4;

fn param(i: usize) -> Taint {
    if i < 62 { 1 << (i + 2) } else { NON_UNIFORM }
}

/// Every derivative operation of `module` that may run in non-uniform control flow, in
/// function order, each once.
pub fn analyze(module: &Module) -> Vec<Finding> {
    let mut summaries: Vec<Summary> = Vec::with_capacity(module.functions.len());
    let mut findings = Vec::new();
    for (h, f) in module.functions.iter() {
        let summary = Analysis::run(
            module,
            f,
            FunctionId::Function(h),
            false,
            &summaries,
            &mut findings,
        );
        summaries.push(summary);
    }
    for (i, ep) in module.entry_points.iter().enumerate() {
        Analysis::run(
            module,
            &ep.function,
            FunctionId::EntryPoint(i),
            true,
            &summaries,
            &mut findings,
        );
    }
    let mut seen = std::collections::BTreeSet::new();
    findings.retain(|f: &Finding| seen.insert(f.at));
    findings
}

/// A function as its call sites see it, in [`Taint`]s over its parameters and call-site flow.
#[derive(Default)]
struct Summary {
    /// The return value.
    ret: Taint,
    /// Per parameter: what a pointer parameter's pointee holds when the function returns.
    stores: Vec<Taint>,
    /// Derivative operations whose flow depends on the call site or parameters.
    requires: Vec<Requirement>,
}

#[derive(Clone)]
struct Requirement {
    at: Place,
    op: Operation,
    image: Option<Handle<GlobalVariable>>,
    taint: Taint,
    cause: Option<Place>,
}

/// Each variable's taint at a point of a function, as a chain of scopes: a branch starts a scope
/// of its own (O(1), nothing is copied), writes go to the innermost, and a merge touches only the
/// variables written since the scopes parted. So the analysis stays linear in the IR however many
/// locals a function has (naga gives every loop counter one).
#[derive(Clone)]
struct Vars(std::rc::Rc<Scope>);

#[derive(Clone)]
struct Scope {
    parent: Option<std::rc::Rc<Scope>>,
    depth: usize,
    written: std::collections::HashMap<usize, Taint>,
}

impl Vars {
    fn new(initial: std::collections::HashMap<usize, Taint>) -> Vars {
        Vars(std::rc::Rc::new(Scope {
            parent: None,
            depth: 0,
            written: initial,
        }))
    }

    /// A scope inside this one (a branch, a loop pass).
    fn child(&self) -> Vars {
        Vars(std::rc::Rc::new(Scope {
            parent: Some(self.0.clone()),
            depth: self.0.depth + 1,
            written: Default::default(),
        }))
    }

    /// A variable's taint; an unwritten local is zero-initialised, so uniform.
    fn get(&self, slot: usize) -> Taint {
        let mut scope = Some(&self.0);
        while let Some(s) = scope {
            if let Some(t) = s.written.get(&slot) {
                return *t;
            }
            scope = s.parent.as_ref();
        }
        0
    }

    /// Folds this scope into its parent where nothing else holds the parent any more (after a
    /// branch merged), so that a function's straight-line sequence of branches keeps the chain
    /// short: each fold costs what the scope wrote.
    fn settle(self) -> Vars {
        let mut node = self.0;
        loop {
            let unique_parent = node
                .parent
                .as_ref()
                .is_some_and(|p| std::rc::Rc::strong_count(p) == 1);
            if !unique_parent {
                return Vars(node);
            }
            let mut scope = match std::rc::Rc::try_unwrap(node) {
                Ok(s) => s,
                Err(shared) => return Vars(shared),
            };
            let Some(parent) = scope.parent.take() else {
                return Vars(std::rc::Rc::new(scope));
            };
            match std::rc::Rc::try_unwrap(parent) {
                Ok(mut p) => {
                    // Key by key: the child wrote few, the parent may hold many.
                    for (slot, t) in std::mem::take(&mut scope.written) {
                        p.written.insert(slot, t);
                    }
                    node = std::rc::Rc::new(p);
                }
                Err(parent) => {
                    scope.parent = Some(parent);
                    return Vars(std::rc::Rc::new(scope));
                }
            }
        }
    }

    fn set(&mut self, slot: usize, t: Taint) {
        std::rc::Rc::make_mut(&mut self.0).written.insert(slot, t);
    }

    /// Both states merged (each variable may hold either's value), and whether the merge holds
    /// more than `self` did.
    fn join(&self, other: &Vars) -> (Vars, bool) {
        // The scope both descend from: variables not written below it agree.
        let (mut a, mut b) = (Some(&self.0), Some(&other.0));
        let mut slots = std::collections::HashSet::new();
        loop {
            match (a, b) {
                (Some(x), Some(y)) if std::rc::Rc::ptr_eq(x, y) => break,
                (Some(x), Some(y)) => {
                    if x.depth >= y.depth {
                        slots.extend(x.written.keys().copied());
                        a = x.parent.as_ref();
                    } else {
                        slots.extend(y.written.keys().copied());
                        b = y.parent.as_ref();
                    }
                }
                (Some(x), None) => {
                    slots.extend(x.written.keys().copied());
                    a = x.parent.as_ref();
                }
                (None, Some(y)) => {
                    slots.extend(y.written.keys().copied());
                    b = y.parent.as_ref();
                }
                (None, None) => break,
            }
        }
        let base = a.cloned();
        let mut written = std::collections::HashMap::new();
        let mut grew = false;
        for slot in slots {
            let (x, y) = (self.get(slot), other.get(slot));
            grew |= (x | y) != x;
            written.insert(slot, x | y);
        }
        let depth = base.as_ref().map_or(0, |s| s.depth + 1);
        (
            Vars(std::rc::Rc::new(Scope {
                parent: base,
                depth,
                written,
            })),
            grew,
        )
    }
}

/// The state at a point of a function: the control flow's taint and each variable's.
#[derive(Clone)]
struct Flow {
    cf: Taint,
    cause: Option<Place>,
    /// Local variables, then one slot per pointer parameter (its pointee).
    vars: Vars,
}

impl Flow {
    /// The flow inside a branch on a value of taint `t`.
    fn enter(&self, t: Taint, condition: Place) -> Flow {
        Flow {
            cf: self.cf | t,
            cause: self.cause.or(if t != 0 { Some(condition) } else { None }),
            vars: self.vars.child(),
        }
    }
}

fn join(a: Option<Flow>, b: Option<Flow>) -> Option<Flow> {
    join_grew(a, b).map(|(f, _)| f)
}

/// The merged flow, and whether it holds more than `a`.
fn join_grew(a: Option<Flow>, b: Option<Flow>) -> Option<(Flow, bool)> {
    match (a, b) {
        (Some(a), Some(b)) => {
            let (vars, grew) = a.vars.join(&b.vars);
            let cf = a.cf | b.cf;
            Some((
                Flow {
                    cf,
                    cause: a.cause.or(b.cause),
                    vars,
                },
                grew || cf != a.cf,
            ))
        }
        (Some(a), None) => Some((a, false)),
        (None, b) => b.map(|f| (f, true)),
    }
}

/// A `loop` or `switch` that `break` (and, for loops, `continue`) can target.
struct Target {
    is_loop: bool,
    breaks: Option<Flow>,
    continues: Option<Flow>,
}

/// Where a pointer leads.
enum Root {
    /// A local variable or a pointer parameter's pointee: a slot of [`Flow::vars`].
    Slot(usize),
    Global(Handle<GlobalVariable>),
    Unknown,
}

struct Analysis<'a> {
    module: &'a Module,
    f: &'a Function,
    id: FunctionId,
    summaries: &'a [Summary],
    expr: Vec<Taint>,
    /// Argument index → its slot, for pointer parameters.
    pointer_slots: Vec<Option<usize>>,
    targets: Vec<Target>,
    /// Local variables and pointer parameters: the slots of [`Flow::vars`].
    slots: usize,
    /// Every jump taken so far: the index of its target, `None` for `return`.
    jumps: Vec<Option<usize>>,
    summary: Summary,
    findings: &'a mut Vec<Finding>,
}

impl<'a> Analysis<'a> {
    fn run(
        module: &'a Module,
        f: &'a Function,
        id: FunctionId,
        entry: bool,
        summaries: &'a [Summary],
        findings: &'a mut Vec<Finding>,
    ) -> Summary {
        let locals = f.local_variables.len();
        let mut pointer_slots = Vec::with_capacity(f.arguments.len());
        let mut vars = std::collections::HashMap::new();
        for (i, arg) in f.arguments.iter().enumerate() {
            if matches!(module.types[arg.ty].inner, TypeInner::Pointer { .. }) {
                let slot = locals + vars.len();
                pointer_slots.push(Some(slot));
                vars.insert(slot, param(i));
            } else {
                pointer_slots.push(None);
            }
        }
        // Expressions that are never emitted get their taint here; everything else is
        // non-uniform until an `Emit` or a `Call` says otherwise.
        let expr = f
            .expressions
            .iter()
            .map(|(_, e)| match *e {
                Expression::Literal(_)
                | Expression::Constant(_)
                | Expression::Override(_)
                | Expression::ZeroValue(_)
                | Expression::GlobalVariable(_)
                | Expression::LocalVariable(_) => 0,
                Expression::FunctionArgument(i) if !entry => {
                    let i = i as usize;
                    if pointer_slots.get(i).copied().flatten().is_some() {
                        0
                    } else {
                        param(i)
                    }
                }
                _ => NON_UNIFORM,
            })
            .collect();
        let params = f.arguments.len();
        let mut a = Analysis {
            module,
            f,
            id,
            summaries,
            expr,
            pointer_slots,
            targets: Vec::new(),
            slots: 0,
            jumps: Vec::new(),
            summary: Summary {
                ret: 0,
                stores: vec![0; params],
                requires: Vec::new(),
            },
            findings,
        };
        let start = Flow {
            cf: if entry { 0 } else { CALLER_FLOW },
            cause: None,
            vars: Vars::new(vars),
        };
        a.slots = locals + f.arguments.len();
        if let Some(end) = a.block(&f.body, start) {
            a.returned(&end, 0);
        }
        a.summary
    }

    fn place(&self, expr: Handle<Expression>) -> Place {
        Place {
            function: self.id,
            expr,
        }
    }

    fn t(&self, h: Handle<Expression>) -> Taint {
        self.expr.get(h.index()).copied().unwrap_or(NON_UNIFORM)
    }

    fn returned(&mut self, flow: &Flow, value: Taint) {
        self.summary.ret |= value | flow.cf;
        for (i, slot) in self.pointer_slots.iter().enumerate() {
            if let Some(s) = slot {
                self.summary.stores[i] |= flow.vars.get(*s) | flow.cf;
            }
        }
    }

    /// Follows a pointer to what it points into; also returns the taint of the indices on the way.
    fn root(&self, mut p: Handle<Expression>) -> (Root, Taint) {
        let mut indices = 0;
        loop {
            match self.f.expressions[p] {
                Expression::Access { base, index } => {
                    indices |= self.t(index);
                    p = base;
                }
                Expression::AccessIndex { base, .. } => p = base,
                Expression::LocalVariable(l) => return (Root::Slot(l.index()), indices),
                Expression::FunctionArgument(i) => {
                    return match self.pointer_slots.get(i as usize).copied().flatten() {
                        Some(s) => (Root::Slot(s), indices),
                        None => (Root::Unknown, indices),
                    };
                }
                Expression::GlobalVariable(g) => return (Root::Global(g), indices),
                _ => return (Root::Unknown, indices),
            }
        }
    }

    fn load(&self, pointer: Handle<Expression>, flow: &Flow) -> Taint {
        use naga::AddressSpace as As;
        let (root, indices) = self.root(pointer);
        indices
            | match root {
                Root::Slot(s) => flow.vars.get(s),
                Root::Global(g) => match self.module.global_variables[g].space {
                    As::Uniform | As::Handle | As::Immediate => 0,
                    As::Storage { access } if !access.contains(naga::StorageAccess::STORE) => 0,
                    _ => NON_UNIFORM,
                },
                Root::Unknown => NON_UNIFORM,
            }
    }

    fn eval(&self, h: Handle<Expression>, flow: &Flow) -> Taint {
        use Expression as E;
        let t = |x: Handle<Expression>| self.t(x);
        let opt = |x: Option<Handle<Expression>>| x.map_or(0, t);
        let value = match self.f.expressions[h] {
            E::Literal(_) | E::Constant(_) | E::Override(_) | E::ZeroValue(_) => 0,
            E::GlobalVariable(_) | E::LocalVariable(_) | E::FunctionArgument(_) => t(h),
            E::Compose { ref components, .. } => components.iter().fold(0, |a, &c| a | t(c)),
            E::Access { base, index } => t(base) | t(index),
            E::AccessIndex { base, .. } => t(base),
            E::Splat { value, .. } => t(value),
            E::Swizzle { vector, .. } => t(vector),
            E::Load { pointer } => self.load(pointer, flow),
            E::ImageQuery { image, query } => {
                t(image)
                    | match query {
                        naga::ImageQuery::Size { level } => opt(level),
                        _ => 0,
                    }
            }
            E::Unary { expr, .. } | E::As { expr, .. } | E::Derivative { expr, .. } => t(expr),
            E::Relational { argument, .. } => t(argument),
            E::Binary { left, right, .. } => t(left) | t(right),
            E::Select {
                condition,
                accept,
                reject,
            } => t(condition) | t(accept) | t(reject),
            E::Math {
                arg,
                arg1,
                arg2,
                arg3,
                ..
            } => t(arg) | opt(arg1) | opt(arg2) | opt(arg3),
            E::CallResult(_) => t(h),
            // Texture reads, atomics, subgroup and ray-query results: per invocation.
            _ => NON_UNIFORM,
        };
        value | flow.cf
    }

    /// Records a derivative operation at `h` in `flow`.
    fn check(&mut self, h: Handle<Expression>, flow: &Flow) {
        let (op, image) = match self.f.expressions[h] {
            Expression::ImageSample { level, image, .. } => {
                let op = match level {
                    SampleLevel::Auto => Operation::Sample,
                    SampleLevel::Bias(_) => Operation::SampleBias,
                    _ => return,
                };
                let image = match self.f.expressions[image] {
                    Expression::GlobalVariable(g) => Some(g),
                    _ => None,
                };
                (op, image)
            }
            Expression::Derivative { .. } => (Operation::Derivative, None),
            _ => return,
        };
        self.require(Requirement {
            at: self.place(h),
            op,
            image,
            taint: flow.cf,
            cause: flow.cause,
        });
    }

    fn require(&mut self, r: Requirement) {
        if r.taint & NON_UNIFORM != 0 {
            self.findings.push(Finding {
                at: r.at,
                op: r.op,
                image: r.image,
                cause: r.cause,
            });
        } else if r.taint != 0 {
            self.summary.requires.push(r);
        }
    }

    /// Whether a jump recorded since `mark` leaves the construct being analysed (whose
    /// enclosing targets are `self.targets`).
    fn escaped_since(&self, mark: usize) -> bool {
        self.jumps[mark..]
            .iter()
            .any(|j| j.is_none_or(|t| t < self.targets.len()))
    }

    /// The flow after a construct: re-converged unless a jump left it.
    fn after(&self, before: &Flow, merged: Flow, mark: usize) -> Flow {
        if self.escaped_since(mark) {
            merged
        } else {
            Flow {
                cf: before.cf,
                cause: before.cause,
                vars: merged.vars,
            }
        }
    }

    /// Analyses a block; `None` when control never falls out of its end.
    fn block(&mut self, block: &Block, mut flow: Flow) -> Option<Flow> {
        for s in block.iter() {
            match *s {
                Statement::Emit(ref range) => {
                    for h in range.clone() {
                        let t = self.eval(h, &flow);
                        if let Some(slot) = self.expr.get_mut(h.index()) {
                            *slot = t;
                        }
                        self.check(h, &flow);
                    }
                }
                Statement::Block(ref inner) => flow = self.block(inner, flow)?,
                Statement::If {
                    condition,
                    ref accept,
                    ref reject,
                } => {
                    let inner = flow.enter(self.t(condition), self.place(condition));
                    let mark = self.jumps.len();
                    let a = self.block(accept, inner.clone());
                    let r = self.block(reject, inner);
                    let merged = join(a, r)?;
                    flow = self.after(&flow, merged, mark);
                    flow.vars = flow.vars.settle();
                }
                Statement::Switch {
                    selector,
                    ref cases,
                } => {
                    let inner = flow.enter(self.t(selector), self.place(selector));
                    let mark = self.jumps.len();
                    self.targets.push(Target {
                        is_loop: false,
                        breaks: None,
                        continues: None,
                    });
                    let mut out = None;
                    let mut carried = None;
                    for case in cases {
                        let start = join(Some(inner.clone()), carried.take());
                        let end = start.and_then(|s| self.block(&case.body, s));
                        if case.fall_through {
                            carried = end;
                        } else {
                            out = join(out, end);
                        }
                    }
                    out = join(out, carried);
                    let target = self.targets.pop();
                    out = join(out, target.and_then(|t| t.breaks));
                    flow = self.after(&flow, out?, mark);
                    flow.vars = flow.vars.settle();
                }
                Statement::Loop {
                    ref body,
                    ref continuing,
                    break_if,
                } => {
                    flow = self.loop_statement(body, continuing, break_if, flow)?;
                    flow.vars = flow.vars.settle();
                }
                Statement::Break => {
                    let top = self.targets.len().checked_sub(1)?;
                    let t = &mut self.targets[top];
                    t.breaks = join(t.breaks.take(), Some(flow));
                    self.jumps.push(Some(top));
                    return None;
                }
                Statement::Continue => {
                    let target = self.targets.iter().rposition(|t| t.is_loop)?;
                    let t = &mut self.targets[target];
                    t.continues = join(t.continues.take(), Some(flow));
                    self.jumps.push(Some(target));
                    return None;
                }
                Statement::Return { value } => {
                    let v = value.map_or(0, |v| self.t(v));
                    self.returned(&flow, v);
                    self.jumps.push(None);
                    return None;
                }
                Statement::Store { pointer, value } => {
                    let (root, indices) = self.root(pointer);
                    if let Root::Slot(s) = root {
                        let whole = matches!(
                            self.f.expressions[pointer],
                            Expression::LocalVariable(_) | Expression::FunctionArgument(_)
                        );
                        let v = self.t(value) | indices | flow.cf;
                        let new = if whole { v } else { flow.vars.get(s) | v };
                        flow.vars.set(s, new);
                    }
                }
                Statement::Call {
                    function,
                    ref arguments,
                    result,
                } => self.call(function, arguments, result, &mut flow),
                _ => {}
            }
        }
        Some(flow)
    }

    fn loop_statement(
        &mut self,
        body: &Block,
        continuing: &Block,
        break_if: Option<Handle<Expression>>,
        flow: Flow,
    ) -> Option<Flow> {
        self.targets.push(Target {
            is_loop: true,
            breaks: None,
            continues: None,
        });
        let top = self.targets.len() - 1;
        let mut head = flow;
        let mut exit = None;
        for pass in 0..MAX_LOOP_PASSES {
            if pass + 1 == MAX_LOOP_PASSES {
                head.cf |= NON_UNIFORM;
                for slot in 0..self.slots {
                    let t = head.vars.get(slot);
                    head.vars.set(slot, t | NON_UNIFORM);
                }
            }
            let end = self.block(
                body,
                Flow {
                    vars: head.vars.child(),
                    ..head.clone()
                },
            );
            let continued = join(end, self.targets[top].continues.take());
            let back = match continued.and_then(|c| self.block(continuing, c)) {
                Some(end) => match break_if {
                    Some(b) => {
                        let e = end.enter(self.t(b), self.place(b));
                        exit = join(exit, Some(e.clone()));
                        Some(e)
                    }
                    None => Some(end),
                },
                None => None,
            };
            let Some((next, grew)) = join_grew(Some(head.clone()), back) else {
                break;
            };
            if !grew {
                break;
            }
            head = next;
        }
        let target = self.targets.pop();
        join(exit, target.and_then(|t| t.breaks))
    }

    fn call(
        &mut self,
        function: Handle<Function>,
        arguments: &[Handle<Expression>],
        result: Option<Handle<Expression>>,
        flow: &mut Flow,
    ) {
        let Some(summary) = self.summaries.get(function.index()) else {
            // Not analysed (a call to a later function, which naga forbids): assume the worst.
            if let Some(r) = result {
                self.expr[r.index()] = NON_UNIFORM;
            }
            return;
        };
        let callee = &self.module.functions[function];
        let arg_taints: Vec<Taint> = arguments
            .iter()
            .enumerate()
            .map(|(i, &a)| {
                let pointer = callee.arguments.get(i).is_some_and(|p| {
                    matches!(self.module.types[p.ty].inner, TypeInner::Pointer { .. })
                });
                if pointer {
                    self.load(a, flow)
                } else {
                    self.t(a)
                }
            })
            .collect();
        let subst = |t: Taint| -> Taint {
            let mut out = t & NON_UNIFORM;
            if t & CALLER_FLOW != 0 {
                out |= flow.cf;
            }
            for (i, a) in arg_taints.iter().enumerate() {
                let bit = param(i);
                if bit != NON_UNIFORM && t & bit != 0 {
                    out |= a;
                }
            }
            out
        };
        let requires: Vec<Requirement> = summary
            .requires
            .iter()
            .map(|r| Requirement {
                taint: subst(r.taint),
                cause: r.cause.or(flow.cause),
                ..r.clone()
            })
            .collect();
        let ret = subst(summary.ret) | flow.cf;
        let stores: Vec<(usize, Taint)> = summary
            .stores
            .iter()
            .enumerate()
            .filter(|(i, _)| {
                callee.arguments.get(*i).is_some_and(|p| {
                    matches!(self.module.types[p.ty].inner, TypeInner::Pointer { .. })
                })
            })
            .map(|(i, &s)| (i, subst(s) | flow.cf))
            .collect();
        for r in requires {
            self.require(r);
        }
        for (i, t) in stores {
            if let Some(&a) = arguments.get(i)
                && let (Root::Slot(s), indices) = self.root(a)
            {
                let v = flow.vars.get(s) | t | indices;
                flow.vars.set(s, v);
            }
        }
        if let Some(r) = result
            && let Some(slot) = self.expr.get_mut(r.index())
        {
            *slot = ret;
        }
    }
}
