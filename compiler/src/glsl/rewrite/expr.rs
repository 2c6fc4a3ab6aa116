//! The expression and statement rewriter: each use of a legalized global (a split sampler, a
//! packed uniform, a renamed identifier, a legacy built-in) rewritten to what the declarations
//! became.

use super::*;

/// Rewrites function bodies: a scope stack tells locals from the globals they may shadow.
pub(super) struct Rewriter<'a> {
    pub(super) globals: &'a Globals,
    pub(super) scopes: Vec<HashSet<String>>,
    /// Sampler parameters of the current function → (texture param, sampler param, type).
    pub(super) sampler_params: HashMap<String, (String, String, SamplerType)>,
    pub(super) sampler_functions: &'a HashMap<String, BTreeSet<usize>>,
    pub(super) user_functions: &'a BTreeSet<String>,
    pub(super) errors: Vec<Diagnostic>,
    pub(super) parsed: &'a Parsed,
    /// A call was rewritten to one of the [`polyfills`] (`isnan`, `isinf`, the array layer).
    pub(super) polyfills_used: bool,
}

impl<'a> Rewriter<'a> {
    pub(super) fn new(
        globals: &'a Globals,
        user_functions: &'a BTreeSet<String>,
        parsed: &'a Parsed,
    ) -> Self {
        Rewriter {
            globals,
            scopes: vec![HashSet::new()],
            sampler_params: HashMap::new(),
            sampler_functions: &globals.sampler_functions,
            user_functions,
            errors: Vec::new(),
            parsed,
            polyfills_used: false,
        }
    }

    fn is_local(&self, name: &str) -> bool {
        self.scopes.iter().any(|s| s.contains(name))
    }

    fn declare(&mut self, name: &str) {
        if let Some(s) = self.scopes.last_mut() {
            s.insert(name.to_string());
        }
    }

    /// Splits sampler parameters into texture + sampler pairs and declares the others.
    pub(super) fn function(&mut self, proto: &mut ast::FunctionPrototype) {
        let mut params = Vec::new();
        for p in std::mem::take(&mut proto.parameters) {
            let (ty, name) = match &*p {
                ast::FunctionParameterDeclarationData::Named(_, d) => {
                    (&d.ty, Some(d.ident.ident.0.to_string()))
                }
                ast::FunctionParameterDeclarationData::Unnamed(_, t) => (t, None),
            };
            if let Some(t) = analyze::sampler_type(&ty.ty) {
                // A renamed reserved name ends in `_`; `sampler_` + `_texture` would hold `__`,
                // which GLSL reserves.
                let base = name
                    .clone()
                    .map(|n| n.trim_end_matches('_').to_string())
                    .unwrap_or_else(|| format!("p{}", params.len()));
                let tex = format!("{base}_texture");
                let smp = format!("{base}_sampler");
                use ast::TypeSpecifierNonArrayData as TS;
                let tex_ty = match t {
                    SamplerType::Sampler2D | SamplerType::Sampler2DShadow => TS::Texture2D,
                    SamplerType::SamplerCube | SamplerType::SamplerCubeShadow => TS::TextureCube,
                    SamplerType::Sampler2DArray | SamplerType::Sampler2DArrayShadow => {
                        TS::Texture2DArray
                    }
                };
                let smp_ty = if t.is_shadow() {
                    TS::SamplerShadow
                } else {
                    TS::Sampler
                };
                for (ty, n) in [(tex_ty, &tex), (smp_ty, &smp)] {
                    let declarator = ast::FunctionParameterDeclaratorData {
                        ty: ast::TypeSpecifierData::from(ty).into(),
                        ident: ast::ArrayedIdentifierData::new(ident(n, p.span), None).into(),
                    };
                    params.push(ast::FunctionParameterDeclaration::new(
                        ast::FunctionParameterDeclarationData::Named(None, declarator.into()),
                        p.span,
                    ));
                }
                if let Some(n) = name {
                    self.sampler_params.insert(n, (tex, smp, t));
                }
            } else {
                if let Some(n) = &name {
                    self.declare(n);
                }
                params.push(p);
            }
        }
        proto.parameters = params;
    }

    pub(super) fn statement(
        &mut self,
        s: &mut ast::Statement,
        main_finals: Option<&[ast::Statement]>,
    ) {
        self.hoist_indices(s);
        match &mut **s {
            ast::StatementData::Declaration(d) => self.declaration(d),
            ast::StatementData::Expression(e) => {
                if let Some(e) = &mut e.0 {
                    self.expr(e);
                }
            }
            ast::StatementData::Selection(sel) => {
                self.expr(&mut sel.cond);
                match &mut *sel.rest {
                    ast::SelectionRestStatementData::Statement(a) => self.scoped(a, main_finals),
                    ast::SelectionRestStatementData::Else(a, b) => {
                        self.scoped(a, main_finals);
                        self.scoped(b, main_finals);
                    }
                }
            }
            ast::StatementData::Switch(sw) => {
                self.expr(&mut sw.head);
                self.scopes.push(HashSet::new());
                for s in &mut sw.body {
                    self.statement(s, main_finals);
                }
                self.scopes.pop();
                hoist_case_breaks(&mut sw.body);
            }
            ast::StatementData::CaseLabel(c) => {
                if let ast::CaseLabelData::Case(e) = &mut **c {
                    self.expr(e);
                }
            }
            ast::StatementData::Iteration(it) => {
                self.scopes.push(HashSet::new());
                match &mut **it {
                    ast::IterationStatementData::While(c, body) => {
                        self.condition(c);
                        self.scoped(body, main_finals);
                    }
                    ast::IterationStatementData::DoWhile(body, c) => {
                        self.scoped(body, main_finals);
                        self.expr(c);
                    }
                    ast::IterationStatementData::For(init, rest, body) => {
                        match &mut **init {
                            ast::ForInitStatementData::Expression(Some(e)) => self.expr(e),
                            ast::ForInitStatementData::Expression(None) => {}
                            ast::ForInitStatementData::Declaration(d) => self.declaration(d),
                        }
                        if let Some(c) = &mut rest.condition {
                            self.condition(c);
                        }
                        if let Some(e) = &mut rest.post_expr {
                            self.expr(e);
                        }
                        self.scoped(body, main_finals);
                    }
                }
                self.scopes.pop();
            }
            ast::StatementData::Jump(j) => {
                if let ast::JumpStatementData::Return(Some(e)) = &mut **j {
                    self.expr(e);
                }
                // Matrix outputs are written back before main returns early.
                if let (Some(finals), ast::JumpStatementData::Return(None)) = (main_finals, &**j)
                    && !finals.is_empty()
                {
                    let mut list = finals.to_vec();
                    list.push(s.clone());
                    *s = ast::Statement::new(
                        ast::StatementData::Compound(ast::CompoundStatement::new(
                            ast::CompoundStatementData {
                                statement_list: list,
                            },
                            s.span,
                        )),
                        s.span,
                    );
                }
            }
            ast::StatementData::Compound(c) => {
                self.scopes.push(HashSet::new());
                for s in &mut c.statement_list {
                    self.statement(s, main_finals);
                }
                self.scopes.pop();
            }
        }
    }

    fn scoped(&mut self, s: &mut ast::Statement, main_finals: Option<&[ast::Statement]>) {
        self.scopes.push(HashSet::new());
        self.statement(s, main_finals);
        self.scopes.pop();
    }

    fn condition(&mut self, c: &mut ast::Condition) {
        match &mut **c {
            ast::ConditionData::Expr(e) => self.expr(e),
            ast::ConditionData::Assignment(_, name, init) => {
                self.initializer(init);
                let n = name.0.to_string();
                self.declare(&n);
            }
        }
    }

    fn declaration(&mut self, d: &mut ast::Declaration) {
        if let ast::DeclarationData::InitDeclaratorList(list) = &mut **d {
            if let Some(init) = &mut list.head.initializer {
                self.initializer(init);
            }
            if let Some(n) = &list.head.name {
                let n = n.0.to_string();
                self.declare(&n);
            }
            for t in &mut list.tail {
                if let Some(init) = &mut t.initializer {
                    self.initializer(init);
                }
                let n = t.ident.ident.0.to_string();
                self.declare(&n);
            }
        }
    }

    fn initializer(&mut self, i: &mut ast::Initializer) {
        match &mut **i {
            ast::InitializerData::Simple(e) => self.expr(e),
            ast::InitializerData::List(list) => {
                for i in list {
                    self.initializer(i);
                }
            }
        }
    }

    /// `a[f()] += x;`, `a[j++] *= 2.0;`, `a[j++]++;`: GLSL evaluates the left side once, naga
    /// twice (for the load and for the store). Each index with side effects is evaluated once,
    /// into an `int` local declared just before: `{ int effectc_index0 = int(j++); a[effectc_index0]
    /// *= 2.0; }`, in the order GLSL evaluates them. A statement without one is left alone.
    fn hoist_indices(&mut self, s: &mut ast::Statement) {
        let ast::StatementData::Expression(es) = &mut **s else {
            return;
        };
        let Some(e) = es.0.as_mut() else {
            return;
        };
        let lvalue = match &mut **e {
            ast::ExprData::Assignment(l, op, _)
                if !matches!(op.content, ast::AssignmentOpData::Equal) =>
            {
                l
            }
            ast::ExprData::PostInc(l) | ast::ExprData::PostDec(l) => l,
            ast::ExprData::Unary(op, l)
                if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) =>
            {
                l
            }
            _ => return,
        };
        if !self.has_side_effects(lvalue) {
            return;
        }
        let mut list = Vec::new();
        if self.hoist_from(lvalue, &mut list).is_none() {
            return;
        }
        let span = s.span;
        let compound = |statement_list| {
            ast::Statement::new(
                ast::StatementData::Compound(ast::CompoundStatement::new(
                    ast::CompoundStatementData { statement_list },
                    span,
                )),
                span,
            )
        };
        list.push(std::mem::replace(s, compound(Vec::new())));
        *s = compound(list);
    }

    /// Moves each index with side effects of the l-value `e` (outermost last, as GLSL evaluates
    /// `a[i++][j++]` left to right) into a declaration pushed to `out`.
    fn hoist_from(&self, e: &mut ast::Expr, out: &mut Vec<ast::Statement>) -> Option<()> {
        match &mut **e {
            ast::ExprData::Bracket(base, index) => {
                self.hoist_from(base, out)?;
                if self.has_side_effects(index) {
                    use glsl_lang::parse::Parsable;
                    let name = format!("effectc_index{}", out.len());
                    let mut decl = ast::Statement::parse(&format!("int {name} = 0;")).ok()?;
                    if let ast::StatementData::Declaration(d) = &mut *decl
                        && let ast::DeclarationData::InitDeclaratorList(l) = &mut **d
                        && let Some(init) = &mut l.head.initializer
                        && let ast::InitializerData::Simple(value) = &mut **init
                    {
                        let span = index.span;
                        let moved = std::mem::replace(&mut **index, var(&name, span));
                        **value = call("int", vec![moved], span, false);
                    }
                    out.push(decl);
                }
                Some(())
            }
            ast::ExprData::Dot(base, _) => self.hoist_from(base, out),
            _ => Some(()),
        }
    }

    /// Whether evaluating `e` may change anything: an assignment, an increment or a call of a
    /// user function (which may write globals or `out` parameters).
    fn has_side_effects(&self, e: &ast::Expr) -> bool {
        match &**e {
            ast::ExprData::Assignment(..)
            | ast::ExprData::PostInc(_)
            | ast::ExprData::PostDec(_) => true,
            ast::ExprData::Unary(op, a) => {
                matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec)
                    || self.has_side_effects(a)
            }
            ast::ExprData::FunCall(fid, args) => {
                fid.as_ident()
                    .is_some_and(|i| self.user_functions.contains(i.0.as_str()))
                    || args.iter().any(|a| self.has_side_effects(a))
            }
            ast::ExprData::Binary(_, a, b)
            | ast::ExprData::Comma(a, b)
            | ast::ExprData::Bracket(a, b) => self.has_side_effects(a) || self.has_side_effects(b),
            ast::ExprData::Ternary(a, b, c) => {
                self.has_side_effects(a) || self.has_side_effects(b) || self.has_side_effects(c)
            }
            ast::ExprData::Dot(a, _) => self.has_side_effects(a),
            _ => false,
        }
    }

    /// The (texture, sampler, type) of an expression that names a combined sampler.
    fn sampler_of(&self, e: &ast::Expr) -> Option<(String, String, SamplerType)> {
        match &**e {
            ast::ExprData::Variable(v) => {
                let n = v.0.as_str();
                if let Some(p) = self.sampler_params.get(n) {
                    return Some(p.clone());
                }
                if self.is_local(n) {
                    return None;
                }
                self.globals.samplers.get(n).cloned()
            }
            ast::ExprData::Dot(base, field) => {
                let ast::ExprData::Variable(v) = &***base else {
                    return None;
                };
                if self.is_local(&v.0) {
                    return None;
                }
                self.globals
                    .struct_samplers
                    .get(&(v.0.to_string(), field.0.to_string()))
                    .cloned()
            }
            _ => None,
        }
    }

    fn expr(&mut self, e: &mut ast::Expr) {
        let span = e.span;
        if let Some((tex, smp, ty)) = self.sampler_of(e) {
            *e = call(
                ty.glsl(),
                vec![var(&tex, span), var(&smp, span)],
                span,
                true,
            );
            return;
        }
        let replacement: Option<ast::Expr> = match &mut **e {
            ast::ExprData::Variable(v) => {
                let n = v.0.to_string();
                if self.is_local(&n) || self.sampler_params.contains_key(&n) {
                    None
                } else if n == "gl_FragColor" {
                    self.globals.frag_color.as_ref().map(|f| var(f, span))
                } else if n == "gl_VertexID" {
                    // naga types the Vulkan built-ins as uint; GLSL's are int.
                    Some(call("int", vec![var("gl_VertexIndex", span)], span, false))
                } else if n == "gl_InstanceID" {
                    Some(call(
                        "int",
                        vec![var("gl_InstanceIndex", span)],
                        span,
                        false,
                    ))
                } else if let Some(width) = self.globals.bools.get(&n) {
                    Some(bool_of_uint(&n, *width, span))
                } else if let Some(private) = self.globals.unpacked.get(&n) {
                    Some(var(private, span))
                } else if self.globals.padded.contains_key(&n)
                    || self.globals.bool_arrays.contains_key(&n)
                {
                    self.errors.push(
                        Diagnostic::error(
                            Code::PaddedArrayWhole,
                            format!(
                                "the uniform array `{n}` can only be used element by element here"
                            ),
                        )
                        .with_primary(self.parsed.span(span), "used as a whole")
                        .with_note(
                            "std140 pads its elements to 16 bytes; effectc stores them as vec4",
                        ),
                    );
                    None
                } else {
                    None
                }
            }
            ast::ExprData::Dot(base, field) => {
                if let ast::ExprData::Variable(v) = &***base
                    && !self.is_local(&v.0)
                    && let Some(members) = self.globals.blocks.get(v.0.as_str())
                {
                    members
                        .get(field.0.as_str())
                        .map(|flat| var(self.globals.unpacked.get(flat).unwrap_or(flat), span))
                } else {
                    self.expr(base);
                    None
                }
            }
            ast::ExprData::Bracket(base, index) => {
                self.expr(index);
                let mut out = None;
                if let ast::ExprData::Variable(v) = &***base
                    && !self.is_local(&v.0)
                {
                    if v.0 == "gl_FragData" {
                        if let ast::ExprData::IntConst(n) = &***index
                            && let Some(name) = self.globals.frag_data.get(&(*n as u32))
                        {
                            out = Some(var(name, span));
                        }
                    } else if let Some(width) = self.globals.bool_arrays.get(v.0.as_str()) {
                        let element = ast::Expr::new(
                            ast::ExprData::Bracket(base.clone(), index.clone()),
                            span,
                        );
                        let swizzle = bool_lanes(*width);
                        let lanes = ast::Expr::new(
                            ast::ExprData::Dot(Box::new(element), ident(swizzle, span)),
                            span,
                        );
                        out = Some(bool_of_uint_expr(lanes, *width, span));
                    } else if let Some(swizzle) = self.globals.padded.get(v.0.as_str()) {
                        let element = ast::Expr::new(
                            ast::ExprData::Bracket(base.clone(), index.clone()),
                            span,
                        );
                        out = Some(ast::Expr::new(
                            ast::ExprData::Dot(Box::new(element), ident(swizzle, span)),
                            span,
                        ));
                    }
                }
                if out.is_none() {
                    self.expr(base);
                }
                out
            }
            ast::ExprData::FunCall(fid, args) => {
                let name = fid.as_ident().map(|i| i.0.to_string());
                // GLSL 1.x's shadow lookups return the comparison as a vec4.
                if let Some(name) = &name
                    && !self.user_functions.contains(name)
                    && let Some(modern) = legacy_shadow(name)
                {
                    let mut args = std::mem::take(args);
                    for a in &mut args {
                        self.expr(a);
                    }
                    let lookup = call(modern, args, span, false);
                    *e = call("vec4", vec![lookup], span, false);
                    return;
                }
                // GL's window y runs up and WebGPU's framebuffer y down, so the rate of change
                // along y turns over: GLSL's dFdy is WGSL's -dpdy (the picture is the same).
                // Vulkan GLSL's y runs down already.
                if let Some(name) = &name
                    && !self.user_functions.contains(name)
                    && matches!(name.as_str(), "dFdy" | "dFdyFine" | "dFdyCoarse")
                    && !self.parsed.vulkan_flavoured()
                {
                    let mut args = std::mem::take(args);
                    for a in &mut args {
                        self.expr(a);
                    }
                    let derivative = call(name, args, span, false);
                    *e = ast::Expr::new(
                        ast::ExprData::Unary(ast::UnaryOpData::Minus.into(), Box::new(derivative)),
                        span,
                    );
                    return;
                }
                // naga reads texelFetchOffset as texelFetch, dropping the offset: add it to the
                // coordinates, as the specification defines it (a layer coordinate gets none).
                if name.as_deref() == Some("texelFetchOffset")
                    && !self.user_functions.contains("texelFetchOffset")
                    && let [_, _, _, _] = args.as_slice()
                    && let Some((_, _, ty)) = args.first().and_then(|a| self.sampler_of(a))
                {
                    let zero = || ast::Expr::new(ast::ExprData::IntConst(0), span);
                    let mut args = std::mem::take(args);
                    let offset = args.pop().unwrap_or_else(zero);
                    let lod = args.pop().unwrap_or_else(zero);
                    let coords = args.pop().unwrap_or_else(zero);
                    let offset = if matches!(ty, SamplerType::Sampler2DArray) {
                        call("ivec3", vec![offset, zero()], span, false)
                    } else {
                        offset
                    };
                    let moved = ast::Expr::new(
                        ast::ExprData::Binary(
                            ast::BinaryOpData::Add.into(),
                            Box::new(coords),
                            Box::new(offset),
                        ),
                        span,
                    );
                    args.extend([moved, lod]);
                    *e = call("texelFetch", args, span, false);
                    self.expr(e);
                    return;
                }
                if let Some(name) = &name {
                    if !self.user_functions.contains(name)
                        && let Some(modern) = modern_builtin(name)
                        && let Some(id) = fid.as_ident_mut()
                    {
                        id.0 = modern.into();
                    }
                    if !self.user_functions.contains(name)
                        && (name == "isnan" || name == "isinf")
                        && let Some(id) = fid.as_ident_mut()
                    {
                        let polyfill = if name == "isnan" {
                            &self.globals.isnan
                        } else {
                            &self.globals.isinf
                        };
                        id.0 = polyfill.as_str().into();
                        self.polyfills_used = true;
                    }
                    if let Some(positions) = self.sampler_functions.get(name) {
                        let mut new_args = Vec::new();
                        for (i, mut a) in std::mem::take(args).into_iter().enumerate() {
                            match (positions.contains(&i), self.sampler_of(&a)) {
                                (true, Some((tex, smp, _))) => {
                                    new_args.push(var(&tex, a.span));
                                    new_args.push(var(&smp, a.span));
                                }
                                _ => {
                                    self.expr(&mut a);
                                    new_args.push(a);
                                }
                            }
                        }
                        *args = new_args;
                        return;
                    }
                }
                if let ast::FunIdentifierData::Expr(callee) = &mut **fid
                    && !matches!(&***callee, ast::ExprData::Variable(_))
                {
                    self.expr(callee);
                }
                // GL picks an array texture's layer by rounding (floor(z + 0.5)); WGSL's
                // integer layer would truncate.
                let arrayed =
                    args.first()
                        .and_then(|a| self.sampler_of(a))
                        .is_some_and(|(_, _, t)| {
                            matches!(
                                t,
                                SamplerType::Sampler2DArray | SamplerType::Sampler2DArrayShadow
                            )
                        });
                let sampling = fid.as_ident().is_some_and(|i| {
                    matches!(
                        i.0.as_str(),
                        "texture"
                            | "textureLod"
                            | "textureGrad"
                            | "textureOffset"
                            | "textureLodOffset"
                            | "textureGradOffset"
                    )
                });
                for a in args.iter_mut() {
                    self.expr(a);
                }
                if arrayed
                    && sampling
                    && let Some(coordinate) = args.get_mut(1)
                {
                    let c = std::mem::replace(
                        coordinate,
                        ast::Expr::new(ast::ExprData::IntConst(0), span),
                    );
                    *coordinate = call(&self.globals.layer, vec![c], span, false);
                    self.polyfills_used = true;
                }
                // A struct that gained std140 padding takes zeros there in its constructor.
                if let ast::FunIdentifierData::TypeSpecifier(t) = &**fid
                    && let ast::TypeSpecifierNonArrayData::TypeName(n) = &*t.ty
                    && let Some(pads) = self.parsed.struct_pads.get(n.0.as_str())
                {
                    for &at in pads {
                        if at <= args.len() {
                            args.insert(at, ast::Expr::new(ast::ExprData::FloatConst(0.0), span));
                        }
                    }
                }
                None
            }
            ast::ExprData::Unary(_, a) | ast::ExprData::PostInc(a) | ast::ExprData::PostDec(a) => {
                self.expr(a);
                None
            }
            // `a && b` and `a || b` evaluate `b` only when `a` does not decide; naga evaluates
            // both sides (a call on the right runs first), so a right side with side effects
            // becomes the conditional that GLSL means: `a ? b : false`, `a ? true : b`.
            ast::ExprData::Binary(op, a, b)
                if matches!(op.content, ast::BinaryOpData::And | ast::BinaryOpData::Or)
                    && self.has_side_effects(b) =>
            {
                let and = matches!(op.content, ast::BinaryOpData::And);
                let decided = || Box::new(ast::Expr::new(ast::ExprData::BoolConst(!and), span));
                let (a, b) = (
                    std::mem::replace(a, decided()),
                    std::mem::replace(b, decided()),
                );
                let (then, otherwise) = if and { (b, decided()) } else { (decided(), b) };
                let mut conditional =
                    ast::Expr::new(ast::ExprData::Ternary(a, then, otherwise), span);
                self.expr(&mut conditional);
                Some(conditional)
            }
            ast::ExprData::Binary(_, a, b)
            | ast::ExprData::Assignment(a, _, b)
            | ast::ExprData::Comma(a, b) => {
                self.expr(a);
                self.expr(b);
                None
            }
            ast::ExprData::Ternary(a, b, c) => {
                self.expr(a);
                self.expr(b);
                self.expr(c);
                None
            }
            _ => None,
        };
        if let Some(r) = replacement {
            *e = r;
        }
    }
}
