//! The classic-GLSL legalizer proper: rewrites one parsed stage into the Vulkan-flavoured GLSL 450
//! that naga's frontend reads, following the effect's [`Plan`].
//!
//! Consumes the stage's AST, its [`StageInfo`] and the plan (texture units, the shared uniform
//! block, varying and attribute locations); produces [`show::Item`]s for the printer. Each rule is
//! listed in the README ("Legalizer rules"); in short:
//! - `attribute`/`varying` become `in`/`out`, every stage input and output gets a location, and
//!   interface blocks are flattened to plain varyings;
//! - each combined sampler becomes a `texture2D`/`textureCube` plus a `sampler` at the bindings of
//!   its unit, and each use of it becomes `sampler2D(tex, smp)`; sampler function parameters
//!   become texture + sampler parameter pairs;
//! - loose uniforms move into one std140 block shared by the stages; `bool` becomes `uint`
//!   (WebGPU has no host-shareable bool) and scalar/vec2 arrays are padded to vec4 elements;
//! - `gl_FragColor`/`gl_FragData[n]` become outputs, `texture2D` & kin become `texture` & kin;
//! - matrix varyings and attributes travel as columns and are rebuilt in a private global;
//! - identifiers reserved in Vulkan GLSL (`texture`, `sampler`, later built-ins) are renamed.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};

use glsl_lang::ast::{self, StorageQualifierData as SQ};
use glsl_lang::visitor::{Host, HostMut, Visit, Visitor, VisitorMut};

use super::analyze::{self, SamplerType, StageInfo};
use super::parse::Parsed;
use super::show::{self, Item};
use crate::Stage;
use crate::binding::{
    BLOCK_NAME, Packing, TEXTURE_GROUP, UNIFORM_BINDING, UNIFORM_GROUP, block_member, is_integer,
    matrix_columns, packing, sampler_binding, std140, stored_type, texture_binding,
};
use crate::diag::{Code, Diagnostic, Span};
use crate::plan::Plan;

/// Names that are keywords or built-ins in Vulkan GLSL 4.50 but ordinary identifiers in the
/// classic GLSL versions users write. User declarations with these names are renamed.
const RESERVED: &[&str] = &[
    "sampler",
    "texture",
    "samplerShadow",
    "texture1D",
    "texture2D",
    "texture3D",
    "textureCube",
    "texture2DRect",
    "texture1DArray",
    "texture2DArray",
    "textureBuffer",
    "texture2DMS",
    "textureCubeArray",
    "subpassInput",
    "sample",
    "patch",
    "buffer",
    "shared",
    "coherent",
    "volatile",
    "restrict",
    "readonly",
    "writeonly",
    "subroutine",
    "precise",
    "common",
    "partition",
    "active",
    "resource",
    "filter",
    "input",
    "output",
    "inverse",
    "determinant",
    "round",
    "roundEven",
    "trunc",
    "isnan",
    "isinf",
    "sinh",
    "cosh",
    "tanh",
    "asinh",
    "acosh",
    "atanh",
    "outerProduct",
    "transpose",
    "fma",
    "packUnorm2x16",
    "unpackUnorm2x16",
    "bitCount",
    "findLSB",
    "findMSB",
    "frexp",
    "ldexp",
    "modf",
    "main_1",
];

/// GLSL 1.x texture functions → their GLSL 1.30+ names.
fn modern_builtin(name: &str) -> Option<&'static str> {
    Some(match name {
        "texture1D" | "texture2D" | "texture3D" | "textureCube" => "texture",
        "texture2DLod" | "textureCubeLod" | "texture2DLodEXT" | "textureCubeLodEXT" => "textureLod",
        "texture2DProj" | "texture2DProjEXT" => "textureProj",
        "texture2DProjLod" | "texture2DProjLodEXT" => "textureProjLod",
        "texture2DGradEXT" | "textureCubeGradEXT" | "texture2DGrad" => "textureGrad",
        "texture2DProjGradEXT" => "textureProjGrad",
        _ => return None,
    })
}

/// `case 2: { …; break; }` → `case 2: { … } break;`: naga's frontend sees no `break` ending the
/// case when it sits inside the braces, takes the case as falling through, and WGSL has no
/// fall-through.
fn hoist_case_breaks(body: &mut Vec<ast::Statement>) {
    let mut out = Vec::with_capacity(body.len());
    for mut s in std::mem::take(body) {
        let mut hoisted = None;
        if let ast::StatementData::Compound(c) = &mut *s
            && let Some(last) = c.statement_list.last()
            && matches!(
                &**last,
                ast::StatementData::Jump(j) if matches!(**j, ast::JumpStatementData::Break)
            )
        {
            hoisted = c.statement_list.pop();
        }
        out.push(s);
        out.extend(hoisted);
    }
    *body = out;
}

/// GLSL 1.x shadow lookups → the GLSL 1.30+ function (whose float result they return as vec4).
fn legacy_shadow(name: &str) -> Option<&'static str> {
    Some(match name {
        "shadow2D" | "shadow2DEXT" => "texture",
        "shadow2DProj" | "shadow2DProjEXT" => "textureProj",
        "shadow2DLod" => "textureLod",
        "shadow2DProjLod" => "textureProjLod",
        _ => return None,
    })
}

/// Hands out identifiers that collide with nothing the user wrote.
pub struct Namer {
    taken: HashSet<String>,
}

impl Namer {
    pub fn new(unit: &ast::TranslationUnit) -> Self {
        let mut all = AllIdentifiers::default();
        unit.visit(&mut all);
        Namer { taken: all.0 }
    }

    pub fn fresh(&mut self, base: &str) -> String {
        let mut name = base.to_string();
        let mut i = 1;
        while self.taken.contains(&name) || name.contains("__") {
            name = format!("{}{}", base.replace("__", "_"), i);
            i += 1;
        }
        self.taken.insert(name.clone());
        name
    }
}

#[derive(Default)]
struct AllIdentifiers(HashSet<String>);

impl Visitor for AllIdentifiers {
    fn visit_identifier(&mut self, id: &ast::Identifier) -> Visit {
        self.0.insert(id.0.to_string());
        Visit::Children
    }
    fn visit_type_name(&mut self, id: &ast::TypeName) -> Visit {
        self.0.insert(id.0.to_string());
        Visit::Children
    }
}

/// Renames user identifiers that are reserved in Vulkan GLSL; calls to built-ins of the same
/// name (where the user defines no such function) are left alone.
struct RenameReserved<'a> {
    map: &'a HashMap<String, String>,
    user_functions: &'a BTreeSet<String>,
}

impl VisitorMut for RenameReserved<'_> {
    fn visit_expr(&mut self, e: &mut ast::Expr) -> Visit {
        if let ast::ExprData::FunCall(fid, args) = &mut **e
            && let Some(id) = fid.as_ident()
            && self.map.contains_key(id.0.as_str())
            && !self.user_functions.contains(id.0.as_str())
        {
            for a in args {
                a.visit_mut(self);
            }
            return Visit::Parent;
        }
        Visit::Children
    }
    fn visit_identifier(&mut self, id: &mut ast::Identifier) -> Visit {
        if let Some(new) = self.map.get(id.0.as_str()) {
            id.0 = new.as_str().into();
        }
        Visit::Children
    }
}

/// What became of a stage's samplers, for reflection.
#[derive(Clone, Debug, Default)]
pub struct Renames {
    /// Sampler uniform (original name) → (texture global, sampler global) in the legalized GLSL.
    pub samplers: BTreeMap<String, (String, String)>,
    /// Uniform (original name) → member name in the block.
    pub uniforms: BTreeMap<String, String>,
    /// Vertex input (original name) → global name(s) in the legalized GLSL.
    pub inputs: BTreeMap<String, String>,
}

/// Rewrites a stage. `parsed.unit` is consumed.
///
/// # Errors
/// Constructs that have no WebGPU equivalent, with their spans.
pub fn rewrite(
    mut parsed: Parsed,
    info: &StageInfo,
    plan: &Plan,
) -> Result<(show::Printed, Renames), Vec<Diagnostic>> {
    let stage = info.stage;
    let mut namer = Namer::new(&parsed.unit);
    let mut renames = Renames::default();

    // Reserved identifiers.
    let mut reserved = HashMap::new();
    for name in RESERVED {
        if namer.taken.contains(*name) {
            let fresh = namer.fresh(&format!("{name}_"));
            reserved.insert(name.to_string(), fresh);
        }
    }
    let glsl_name = |n: &str| reserved.get(n).cloned().unwrap_or_else(|| n.to_string());
    // Calls to built-ins named like a reserved identifier are kept only when no user function
    // of that name exists.
    let user_functions = info.functions.clone();
    {
        let mut r = RenameReserved {
            map: &reserved,
            user_functions: &user_functions,
        };
        parsed.unit.visit_mut(&mut r);
    }

    let mut items: Vec<Item> = Vec::new();
    let mut errors: Vec<Diagnostic> = Vec::new();

    // Textures and samplers, at their units' bindings.
    let mut globals = Globals {
        isnan: namer.fresh("effectc_isnan"),
        isinf: namer.fresh("effectc_isinf"),
        layer: namer.fresh("effectc_layer"),
        ..Globals::default()
    };
    let mut polyfills_used = false;
    for s in &info.samplers {
        let Some(unit) = plan.units.get(&s.name) else {
            continue;
        };
        let base = s.name.replace('.', "_");
        let tex = namer.fresh(&format!("{base}_texture"));
        let smp = namer.fresh(&format!("{base}_sampler"));
        items.push(Item::Text(
            format!(
                "layout(set = {TEXTURE_GROUP}, binding = {}) uniform {} {tex};\nlayout(set = {TEXTURE_GROUP}, binding = {}) uniform {} {smp};",
                texture_binding(*unit),
                s.ty.texture_glsl(),
                sampler_binding(*unit),
                s.ty.sampler_glsl()
            ),
            s.span.clone(),
        ));
        match s.name.split_once('.') {
            Some((var, field)) => {
                globals.struct_samplers.insert(
                    (glsl_name(var), glsl_name(field)),
                    (tex.clone(), smp.clone(), s.ty),
                );
            }
            None => {
                globals
                    .samplers
                    .insert(glsl_name(&s.name), (tex.clone(), smp.clone(), s.ty));
            }
        }
        renames.samplers.insert(s.name.clone(), (tex, smp));
    }

    // Vulkan-GLSL textures an effect unit took: reflected like combined samplers.
    for d in info.separate.iter().filter(|d| d.texture.is_some()) {
        if plan.separate.contains_key(&d.name)
            && let Some((_, smp)) = info.pairs.iter().find(|(t, _)| *t == d.name)
        {
            renames
                .samplers
                .insert(d.name.clone(), (glsl_name(&d.name), glsl_name(smp)));
        }
    }

    // Fragment outputs that replace gl_FragColor / gl_FragData.
    if stage == Stage::Fragment {
        if info.uses_frag_color {
            let name = namer.fresh("fragColor");
            items.push(Item::Text(
                format!("layout(location = 0) out vec4 {name};"),
                None,
            ));
            globals.frag_color = Some(name);
        }
        for n in &info.frag_data {
            let name = namer.fresh(&format!("fragData{n}"));
            items.push(Item::Text(
                format!("layout(location = {n}) out vec4 {name};"),
                None,
            ));
            globals.frag_data.insert(*n, name);
        }
    }

    // The shared uniform block: every stage declares all members so the layouts agree.
    for u in &plan.block {
        let member = block_member(&glsl_name(&u.name));
        match packing(&u.ty, u.array) {
            Some(Packing::Bool(n)) => {
                globals.bools.insert(member.clone(), n);
            }
            Some(Packing::Padded(_, swizzle)) => {
                globals.padded.insert(member.clone(), swizzle);
            }
            Some(Packing::BoolArray(n)) => {
                globals.bool_arrays.insert(member.clone(), n);
            }
            None => {}
        }
        renames.uniforms.insert(u.name.clone(), member);
    }

    globals.sampler_functions = sampler_functions(&parsed.unit);
    let shapes = analyze::struct_shapes(&parsed.unit);
    let mut structs_defined: BTreeSet<String> = BTreeSet::new();
    let mut block_emitted = plan.block.is_empty();
    let mut private_inits: Vec<String> = Vec::new(); // run at the start of main
    let mut private_finals: Vec<String> = Vec::new(); // run before main returns
    let mut global_inits: Vec<ast::Statement> = Vec::new(); // moved initializers, before main

    let unit = std::mem::take(&mut parsed.unit.0);
    for decl in unit {
        let span = parsed.span(decl.span);
        match decl.content {
            ast::ExternalDeclarationData::Preprocessor(_) => {}
            ast::ExternalDeclarationData::FunctionDefinition(mut f) => {
                if !block_emitted {
                    emit_block(&mut items, plan, &structs_defined, &glsl_name, span.clone());
                    block_emitted = true;
                }
                let mut rw = Rewriter::new(&globals, &user_functions, &parsed);
                rw.function(&mut f.prototype);
                let is_main = f.prototype.name.0 == "main";
                // What runs at every return of main: matrix outputs written back, then GL's clip
                // depth mapped to WebGPU's (z = (z + w) / 2, as ANGLE does on D3D and Vulkan).
                let mut finals: Vec<ast::Statement> = Vec::new();
                if is_main {
                    finals.extend(private_finals.iter().filter_map(|s| parse_statement(s)));
                    if stage == Stage::Vertex && plan.gl_clip_depth {
                        finals.push(clip_depth_statement());
                    }
                }
                for s in &mut f.statement.statement_list {
                    rw.statement(s, is_main.then_some(finals.as_slice()));
                }
                errors.append(&mut rw.errors);
                polyfills_used |= rw.polyfills_used;
                if is_main {
                    let mut body = Vec::new();
                    body.extend(private_inits.iter().filter_map(|s| parse_statement(s)));
                    // Rewritten at global scope: main's locals do not exist yet there.
                    let mut at_global = Rewriter::new(&globals, &user_functions, &parsed);
                    for mut s in std::mem::take(&mut global_inits) {
                        at_global.statement(&mut s, None);
                        body.push(s);
                    }
                    errors.append(&mut at_global.errors);
                    polyfills_used |= at_global.polyfills_used;
                    body.append(&mut f.statement.statement_list);
                    body.extend(finals);
                    f.statement.statement_list = body;
                }
                items.push(Item::Decl(Box::new(ast::ExternalDeclaration::new(
                    ast::ExternalDeclarationData::FunctionDefinition(f),
                    decl.span,
                ))));
            }
            ast::ExternalDeclarationData::Declaration(d) => {
                let d_span = d.span;
                match d.content {
                    ast::DeclarationData::Precision(..) => {}
                    ast::DeclarationData::FunctionPrototype(mut proto) => {
                        let mut rw = Rewriter::new(&globals, &user_functions, &parsed);
                        rw.function(&mut proto);
                        errors.append(&mut rw.errors);
                        polyfills_used |= rw.polyfills_used;
                        items.push(Item::Decl(Box::new(decl_node(
                            ast::DeclarationData::FunctionPrototype(proto),
                            d_span,
                            decl.span,
                        ))));
                    }
                    ast::DeclarationData::Block(block) => {
                        match global_block(
                            &block,
                            stage,
                            plan,
                            &glsl_name,
                            &mut namer,
                            &mut globals,
                            &mut private_inits,
                            &mut private_finals,
                            &parsed,
                        ) {
                            Ok(text) => {
                                if let Some(text) = text {
                                    items.push(Item::Text(text, span));
                                }
                            }
                            Err(e) => errors.push(e),
                        }
                    }
                    ast::DeclarationData::InitDeclaratorList(list) => {
                        // Struct definitions lose their sampler fields.
                        if let ast::TypeSpecifierNonArrayData::Struct(s) = &*list.head.ty.ty.ty
                            && let Some(n) = &s.name
                            && shapes
                                .get(n.0.as_str())
                                .is_some_and(|sh| !sh.samplers.is_empty())
                        {
                            let n = n.0.to_string();
                            if list.head.name.is_none() {
                                if shapes.get(&n).is_some_and(|sh| sh.plain > 0) {
                                    items.push(Item::Text(
                                        analyze::struct_without_samplers(s),
                                        span.clone(),
                                    ));
                                    structs_defined.insert(n);
                                }
                                continue;
                            }
                        }
                        if let ast::TypeSpecifierNonArrayData::Struct(s) = &*list.head.ty.ty.ty
                            && let Some(n) = &s.name
                        {
                            structs_defined.insert(n.0.to_string());
                        }
                        match global_list(
                            list,
                            stage,
                            plan,
                            &mut namer,
                            &mut private_inits,
                            &mut private_finals,
                            &mut global_inits,
                            &parsed,
                        ) {
                            Ok(Some(text)) => items.push(Item::Text(text, span)),
                            Ok(None) => {}
                            Err(e) => errors.push(e),
                        }
                    }
                    other => items.push(Item::Decl(Box::new(decl_node(other, d_span, decl.span)))),
                }
            }
        }
    }
    if !block_emitted {
        emit_block(&mut items, plan, &structs_defined, &glsl_name, None);
    }

    if !errors.is_empty() {
        return Err(errors);
    }
    if polyfills_used {
        items.insert(
            0,
            Item::Text(
                polyfills(&globals.isnan, &globals.isinf, &globals.layer),
                None,
            ),
        );
    }
    // Rewriting may have declared sampler functions after their first call site; that was
    // recorded in `globals` before any function body was rewritten (see `global_*`).
    let header = "#version 450 core\n// Legalized by effectc for naga; not meant to be edited.";
    let printed = show::print(&items, header, &parsed);
    Ok((printed, renames))
}

fn decl_node(
    d: ast::DeclarationData,
    d_span: Option<lang_util::position::NodeSpan>,
    span: Option<lang_util::position::NodeSpan>,
) -> ast::ExternalDeclaration {
    ast::ExternalDeclaration::new(
        ast::ExternalDeclarationData::Declaration(ast::Declaration::new(d, d_span)),
        span,
    )
}

/// `gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;`, built directly (parsing it would
/// cost more than the rest of the rewrite).
fn clip_depth_statement() -> ast::Statement {
    let component = |c: &str| {
        ast::Expr::new(
            ast::ExprData::Dot(Box::new(var("gl_Position", None)), ident(c, None)),
            None,
        )
    };
    let binary = |op, a, b| {
        ast::Expr::new(
            ast::ExprData::Binary(ast::BinaryOp::new(op, None), Box::new(a), Box::new(b)),
            None,
        )
    };
    let sum = binary(ast::BinaryOpData::Add, component("z"), component("w"));
    let half = binary(
        ast::BinaryOpData::Mult,
        sum,
        ast::Expr::new(ast::ExprData::FloatConst(0.5), None),
    );
    let assign = ast::Expr::new(
        ast::ExprData::Assignment(
            Box::new(component("z")),
            ast::AssignmentOp::new(ast::AssignmentOpData::Equal, None),
            Box::new(half),
        ),
        None,
    );
    ast::Statement::new(
        ast::StatementData::Expression(ast::ExprStatement::new(
            ast::ExprStatementData(Some(assign)),
            None,
        )),
        None,
    )
}

fn parse_statement(text: &str) -> Option<ast::Statement> {
    use glsl_lang::parse::Parsable;
    ast::Statement::parse(text).ok()
}

fn emit_block(
    items: &mut Vec<Item>,
    plan: &Plan,
    structs_defined: &BTreeSet<String>,
    glsl_name: &dyn Fn(&str) -> String,
    span: Option<Span>,
) {
    if plan.block.is_empty() {
        return;
    }
    // Struct types the other stage declared and this one does not.
    for (name, text) in &plan.structs {
        if !structs_defined.contains(name) {
            items.push(Item::Text(text.clone(), span.clone()));
        }
    }
    let mut text = format!(
        "layout(std140, set = {UNIFORM_GROUP}, binding = {UNIFORM_BINDING}) uniform {BLOCK_NAME} {{\n"
    );
    // naga's GLSL frontend does not round a struct member's offset up to 16 as std140 asks, so
    // explicit padding puts every struct where std140 (and so the application) expects it.
    let mut offset = 0u32;
    let mut pad = 0;
    for u in &plan.block {
        let stored = stored_type(&u.ty, u.array);
        let (size, align) = std140(&stored, u.array, &plan.struct_fields, 0);
        let aligned = offset.div_ceil(align) * align;
        if plan.struct_fields.contains_key(&stored) {
            while offset < aligned {
                text.push_str(&format!("    float effectc_pad{pad};\n"));
                pad += 1;
                offset += 4;
            }
        }
        offset = aligned + size;
        let array = u.array.map(|n| format!("[{n}]")).unwrap_or_default();
        text.push_str(&format!(
            "    {stored} {}{array};\n",
            block_member(&glsl_name(&u.name))
        ));
    }
    text.push_str("};");
    items.push(Item::Text(text, span));
}

/// Facts about globals the expression rewriter needs.
#[derive(Default)]
struct Globals {
    /// GLSL name of a combined sampler → (texture, sampler, type).
    samplers: HashMap<String, (String, String, SamplerType)>,
    /// (struct uniform, field) → (texture, sampler, type).
    struct_samplers: HashMap<(String, String), (String, String, SamplerType)>,
    /// Bool uniforms stored as uint: name → vector width.
    bools: HashMap<String, u32>,
    /// Padded array uniforms: name → swizzle.
    padded: HashMap<String, &'static str>,
    /// Block members that are `bool` arrays: their width.
    bool_arrays: HashMap<String, u32>,
    /// Names of the `isnan`/`isinf` polyfills (naga cannot write either to WGSL).
    isnan: String,
    isinf: String,
    /// Name of the array-layer rounding helper.
    layer: String,
    /// Named interface block instance → (member → flattened varying).
    blocks: HashMap<String, HashMap<String, String>>,
    frag_color: Option<String>,
    frag_data: BTreeMap<u32, String>,
    /// User function → indices of its sampler parameters.
    sampler_functions: HashMap<String, BTreeSet<usize>>,
}

/// A `uniform`/`in`/`out` declaration list at global scope; returns its replacement text.
#[allow(clippy::too_many_arguments)]
/// A Vulkan-GLSL texture or sampler declaration: at its effect unit's binding where the plan
/// moved it, else as written.
fn separate_declaration(list: &ast::InitDeclaratorList, plan: &Plan) -> String {
    let ty = show::type_non_array(&list.head.ty.ty.ty);
    let names = list
        .head
        .name
        .iter()
        .map(|n| n.0.to_string())
        .chain(list.tail.iter().map(|t| t.ident.ident.0.to_string()));
    let (set, binding) = (
        analyze::layout_int(&list.head.ty.qualifier, "set").unwrap_or(0),
        analyze::layout_int(&list.head.ty.qualifier, "binding").unwrap_or(0),
    );
    let mut out = String::new();
    for name in names {
        let (set, binding) = plan.separate.get(&name).copied().unwrap_or((set, binding));
        out.push_str(&format!(
            "layout(set = {set}, binding = {binding}) uniform {ty} {name};\n"
        ));
    }
    out.trim_end().to_string()
}

/// Takes the non-constant initializers off a global's declarators and turns each into an
/// assignment statement (`x = init;`, with the initializer's span) for the start of main.
fn move_initializers(list: &mut ast::InitDeclaratorList, inits: &mut Vec<ast::Statement>) {
    let mut take = |name: &ast::Identifier, init: &mut Option<ast::Initializer>| {
        let Some(i) = init else { return };
        let ast::InitializerData::Simple(e) = &**i else {
            return;
        };
        if is_literal(e) {
            return;
        }
        let span = e.span;
        let target = ast::Expr::new(ast::ExprData::Variable(name.clone()), name.span);
        let assign = ast::Expr::new(
            ast::ExprData::Assignment(
                Box::new(target),
                ast::AssignmentOp::new(ast::AssignmentOpData::Equal, None),
                e.clone(),
            ),
            span,
        );
        inits.push(ast::Statement::new(
            ast::StatementData::Expression(ast::ExprStatement::new(
                ast::ExprStatementData(Some(assign)),
                span,
            )),
            span,
        ));
        *init = None;
    };
    let head = &mut list.head;
    if let Some(name) = head.name.clone() {
        take(&name, &mut head.initializer);
    }
    for t in &mut list.tail {
        let name = t.ident.ident.clone();
        take(&name, &mut t.initializer);
    }
}

/// An expression of literals and type constructors only (certainly constant).
fn is_literal(e: &ast::Expr) -> bool {
    match &**e {
        ast::ExprData::IntConst(_)
        | ast::ExprData::UIntConst(_)
        | ast::ExprData::BoolConst(_)
        | ast::ExprData::FloatConst(_)
        | ast::ExprData::DoubleConst(_) => true,
        ast::ExprData::Unary(_, a) => is_literal(a),
        ast::ExprData::Binary(_, a, b) => is_literal(a) && is_literal(b),
        ast::ExprData::FunCall(f, args) => {
            matches!(**f, ast::FunIdentifierData::TypeSpecifier(_)) && args.iter().all(is_literal)
        }
        _ => false,
    }
}

#[allow(clippy::too_many_arguments)]
fn global_list(
    list: ast::InitDeclaratorList,
    stage: Stage,
    plan: &Plan,
    namer: &mut Namer,
    private_inits: &mut Vec<String>,
    private_finals: &mut Vec<String>,
    global_inits: &mut Vec<ast::Statement>,
    parsed: &Parsed,
) -> Result<Option<String>, Diagnostic> {
    let q = &list.head.ty.qualifier;
    let st = analyze::storage(q);
    let declarators: Vec<(String, Option<ast::ArraySpecifier>)> = list
        .head
        .name
        .iter()
        .map(|n| (n.0.to_string(), list.head.array_specifier.clone()))
        .chain(
            list.tail
                .iter()
                .map(|t| (t.ident.ident.0.to_string(), t.ident.array_spec.clone())),
        )
        .collect();
    if st == Some(SQ::Uniform) && analyze::separate_type(&list.head.ty.ty.ty).is_some() {
        return Ok(Some(separate_declaration(&list, plan)));
    }
    match st {
        Some(SQ::Uniform) => Ok(None), // samplers and block members are emitted from the plan
        Some(SQ::In | SQ::Out | SQ::Attribute | SQ::Varying) => {
            let is_input = match st {
                Some(SQ::In | SQ::Attribute) => true,
                Some(SQ::Varying) => stage == Stage::Fragment,
                _ => false,
            };
            let ty = show::type_non_array(&list.head.ty.ty.ty);
            let interp = analyze::interpolation(q)
                .map(|i| format!("{i} "))
                .unwrap_or_default();
            let flat_needed = is_integer(&ty)
                && interp.is_empty()
                && !(stage == Stage::Vertex && is_input)
                && (stage != Stage::Fragment || is_input);
            let interp = if flat_needed {
                "flat ".to_string()
            } else {
                interp
            };
            let dir = if is_input { "in" } else { "out" };
            let mut out = String::new();
            for (name, array) in declarators {
                let array_len =
                    analyze::array_len(&array.or(list.head.ty.ty.array_specifier.clone()), parsed)?;
                let location = location_for(stage, is_input, &name, plan);
                let Some(location) = location else {
                    // A fragment input no vertex output feeds was reported by validation; a
                    // standalone shader numbers its own.
                    continue;
                };
                declare_io(
                    &mut out,
                    &interp,
                    dir,
                    &ty,
                    &name,
                    array_len,
                    location,
                    is_input,
                    namer,
                    private_inits,
                    private_finals,
                    parsed,
                    list.head.span,
                )?;
            }
            Ok(Some(out))
        }
        _ => {
            // Plain globals and constants stay; the declaration is printed back. naga's GLSL
            // frontend drops a global's initializer that is not constant (and desktop GLSL allows
            // them), so those become assignments at the start of main, in declaration order.
            let mut list = list;
            if st != Some(SQ::Const) {
                move_initializers(&mut list, global_inits);
            }
            let mut text = String::new();
            let decl = ast::Declaration::new(ast::DeclarationData::InitDeclaratorList(list), None);
            let _ = glsl_lang::transpiler::glsl::show_declaration(
                &mut text,
                &decl,
                &mut glsl_lang::transpiler::glsl::FormattingState::default(),
            );
            Ok(Some(text.trim().to_string()))
        }
    }
}

fn location_for(stage: Stage, is_input: bool, name: &str, plan: &Plan) -> Option<u32> {
    match (stage, is_input) {
        (Stage::Vertex, true) => plan.attributes.get(name).copied(),
        (Stage::Fragment, false) => plan.frag_outputs.get(name).copied(),
        _ => plan.varyings.get(name).copied(),
    }
}

/// Writes one stage input or output at `location`. WebGPU has no matrix inputs or outputs, so a
/// matrix travels as columns and a private global of the original name is rebuilt from them.
#[allow(clippy::too_many_arguments)]
fn declare_io(
    out: &mut String,
    interp: &str,
    dir: &str,
    ty: &str,
    name: &str,
    array: Option<u32>,
    location: u32,
    is_input: bool,
    namer: &mut Namer,
    private_inits: &mut Vec<String>,
    private_finals: &mut Vec<String>,
    parsed: &Parsed,
    span: Option<lang_util::position::NodeSpan>,
) -> Result<(), Diagnostic> {
    match (matrix_columns(ty), array) {
        (None, _) => {
            let array = array.map(|n| format!("[{n}]")).unwrap_or_default();
            out.push_str(&format!(
                "layout(location = {location}) {interp}{dir} {ty} {name}{array};\n"
            ));
        }
        (Some((cols, col_ty)), None) => {
            out.push_str(&format!("{ty} {name};\n"));
            let mut names = Vec::new();
            for c in 0..cols {
                let col = namer.fresh(&format!("{name}_col{c}"));
                out.push_str(&format!(
                    "layout(location = {}) {interp}{dir} {col_ty} {col};\n",
                    location + c
                ));
                if is_input {
                    names.push(col);
                } else {
                    private_finals.push(format!("{col} = {name}[{c}];"));
                }
            }
            if is_input {
                private_inits.push(format!("{name} = {ty}({});", names.join(", ")));
            }
        }
        (Some(_), Some(_)) => {
            return Err(Diagnostic::error(
                Code::MatrixArrayVarying,
                "arrays of matrices cannot be stage inputs or outputs in WebGPU",
            )
            .with_primary(parsed.span(span), "an array of matrices"));
        }
    }
    Ok(())
}

/// An interface block at global scope; returns its flattened replacement.
#[allow(clippy::too_many_arguments)]
fn global_block(
    block: &ast::Block,
    stage: Stage,
    plan: &Plan,
    glsl_name: &dyn Fn(&str) -> String,
    namer: &mut Namer,
    globals: &mut Globals,
    inits: &mut Vec<String>,
    finals: &mut Vec<String>,
    parsed: &Parsed,
) -> Result<Option<String>, Diagnostic> {
    let q = Some(block.qualifier.clone());
    let st = analyze::storage(&q);
    if block.name.0.starts_with("gl_") {
        return Ok(None);
    }
    match st {
        Some(SQ::In | SQ::Out) => {
            let is_input = st == Some(SQ::In);
            let dir = if is_input { "in" } else { "out" };
            let block_interp = analyze::interpolation(&q);
            let mut out = String::new();
            let mut members = HashMap::new();
            for field in &block.fields {
                let ty = show::type_non_array(&field.ty.ty);
                let interp = analyze::interpolation(&field.qualifier)
                    .or(block_interp.clone())
                    .map(|i| format!("{i} "))
                    .unwrap_or_else(|| {
                        if is_integer(&ty) {
                            "flat ".into()
                        } else {
                            String::new()
                        }
                    });
                for id in &field.identifiers {
                    let flat = analyze::flattened_block_member(block, &id.ident.0);
                    let Some(location) = location_for(stage, is_input, &flat, plan) else {
                        continue;
                    };
                    let array = analyze::array_len(
                        &id.array_spec.clone().or(field.ty.array_specifier.clone()),
                        parsed,
                    )?;
                    declare_io(
                        &mut out, &interp, dir, &ty, &flat, array, location, is_input, namer,
                        inits, finals, parsed, id.span,
                    )?;
                    members.insert(id.ident.0.to_string(), flat);
                }
            }
            if let Some(instance) = &block.identifier {
                globals.blocks.insert(glsl_name(&instance.ident.0), members);
            }
            Ok(Some(out))
        }
        // Its members are in the shared block (see `analyze`).
        // A block with its own binding (Vulkan GLSL) stays as written.
        Some(SQ::Uniform) if analyze::layout_int(&q, "binding").is_some() => {
            let mut text = String::new();
            let decl = ast::Declaration::new(ast::DeclarationData::Block(block.clone()), None);
            let _ = glsl_lang::transpiler::glsl::show_declaration(
                &mut text,
                &decl,
                &mut glsl_lang::transpiler::glsl::FormattingState::default(),
            );
            Ok(Some(text.trim().to_string()))
        }
        Some(SQ::Uniform) if block.identifier.is_none() => Ok(None),
        Some(SQ::Uniform) => match &block.identifier {
            Some(instance) if instance.array_spec.is_none() => {
                // `material.diffuse` reads the shared block's `Material_diffuse`.
                let members = block
                    .fields
                    .iter()
                    .flat_map(|f| &f.identifiers)
                    .map(|id| {
                        let flat = block_member(&format!("{}.{}", block.name.0, id.ident.0));
                        (id.ident.0.to_string(), flat)
                    })
                    .collect();
                globals.blocks.insert(glsl_name(&instance.ident.0), members);
                Ok(None)
            }
            _ => Err(Diagnostic::error(
                Code::BlockArray,
                "arrays of uniform blocks are not supported",
            )
            .with_primary(parsed.span(block.span), "this block")
            .with_note(
                "WebGPU binds one uniform buffer per binding; declare one block, or an array inside it",
            )),
        },
        _ => Ok(None),
    }
}

/// Rewrites function bodies: a scope stack tells locals from the globals they may shadow.
struct Rewriter<'a> {
    globals: &'a Globals,
    scopes: Vec<HashSet<String>>,
    /// Sampler parameters of the current function → (texture param, sampler param, type).
    sampler_params: HashMap<String, (String, String, SamplerType)>,
    sampler_functions: &'a HashMap<String, BTreeSet<usize>>,
    user_functions: &'a BTreeSet<String>,
    errors: Vec<Diagnostic>,
    parsed: &'a Parsed,
    /// A call was rewritten to one of the [`polyfills`] (`isnan`, `isinf`, the array layer).
    polyfills_used: bool,
}

impl<'a> Rewriter<'a> {
    fn new(globals: &'a Globals, user_functions: &'a BTreeSet<String>, parsed: &'a Parsed) -> Self {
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
    fn function(&mut self, proto: &mut ast::FunctionPrototype) {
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

    fn statement(&mut self, s: &mut ast::Statement, main_finals: Option<&[ast::Statement]>) {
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
                    members.get(field.0.as_str()).map(|flat| var(flat, span))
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
                        let swizzle = ["x", "xy", "xyz", "xyzw"][(*width as usize).clamp(1, 4) - 1];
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

fn ident(name: &str, span: Option<lang_util::position::NodeSpan>) -> ast::Identifier {
    ast::Identifier::new(ast::IdentifierData(name.into()), span)
}

fn var(name: &str, span: Option<lang_util::position::NodeSpan>) -> ast::Expr {
    ast::Expr::new(ast::ExprData::Variable(ident(name, span)), span)
}

/// A call; `type_ctor` makes it a constructor of the named type (`sampler2D(t, s)`).
fn call(
    name: &str,
    args: Vec<ast::Expr>,
    span: Option<lang_util::position::NodeSpan>,
    type_ctor: bool,
) -> ast::Expr {
    let fid = if type_ctor {
        use ast::TypeSpecifierNonArrayData as TS;
        let ty = match name {
            "sampler2D" => TS::Sampler2D,
            "sampler2DArray" => TS::Sampler2DArray,
            "sampler2DShadow" => TS::Sampler2DShadow,
            "samplerCubeShadow" => TS::SamplerCubeShadow,
            "sampler2DArrayShadow" => TS::Sampler2DArrayShadow,
            _ => TS::SamplerCube,
        };
        ast::FunIdentifierData::TypeSpecifier(Box::new(ast::TypeSpecifierData::from(ty).into()))
    } else {
        ast::FunIdentifierData::ident(name)
    };
    ast::Expr::new(ast::ExprData::FunCall(fid.into(), args), span)
}

fn bool_of_uint(name: &str, width: u32, span: Option<lang_util::position::NodeSpan>) -> ast::Expr {
    bool_of_uint_expr(var(name, span), width, span)
}

/// `e != 0u` (or `notEqual(e, uvecN(0u))`): a stored `uint` read as the `bool` it holds.
fn bool_of_uint_expr(
    e: ast::Expr,
    width: u32,
    span: Option<lang_util::position::NodeSpan>,
) -> ast::Expr {
    let zero = ast::Expr::new(ast::ExprData::UIntConst(0), span);
    if width == 1 {
        let cmp = ast::Expr::new(
            ast::ExprData::Binary(
                ast::BinaryOp::new(ast::BinaryOpData::NonEqual, span),
                Box::new(e),
                Box::new(zero),
            ),
            span,
        );
        return cmp;
    }
    let zeros = call(&format!("uvec{width}"), vec![zero], span, false);
    call("notEqual", vec![e, zeros], span, false)
}

/// GLSL helpers for what naga cannot write or would change: GL's rounded array layer, and exact
/// `isnan`/`isinf` on the bits (NaN: exponent all ones and a non-zero mantissa; infinity:
/// exponent all ones, mantissa zero), for float and each vector width.
fn polyfills(isnan: &str, isinf: &str, layer: &str) -> String {
    let mut out = format!(
        "// GL rounds an array texture's layer coordinate.\nvec3 {layer}(vec3 p) {{ return vec3(p.xy, floor(p.z + 0.5)); }}\nvec4 {layer}(vec4 p) {{ return vec4(p.xy, floor(p.z + 0.5), p.w); }}\n// isnan/isinf on the bits (naga cannot write them to WGSL).\n"
    );
    for (name, scalar_op, vector_op) in [(isnan, ">", "greaterThan"), (isinf, "==", "equal")] {
        out.push_str(&format!(
            "bool {name}(float x) {{ return (floatBitsToUint(x) & 0x7fffffffu) {scalar_op} 0x7f800000u; }}\n"
        ));
        for n in 2..=4 {
            out.push_str(&format!(
                "bvec{n} {name}(vec{n} x) {{ return {vector_op}(floatBitsToUint(x) & uvec{n}(0x7fffffffu), uvec{n}(0x7f800000u)); }}\n"
            ));
        }
    }
    out
}

/// Records which parameters of each user function are combined samplers, so call sites can be
/// split before bodies are rewritten.
pub fn sampler_functions(unit: &ast::TranslationUnit) -> HashMap<String, BTreeSet<usize>> {
    let mut out: HashMap<String, BTreeSet<usize>> = HashMap::new();
    for decl in &unit.0 {
        let proto = match &**decl {
            ast::ExternalDeclarationData::FunctionDefinition(f) => &f.prototype,
            ast::ExternalDeclarationData::Declaration(d) => match &**d {
                ast::DeclarationData::FunctionPrototype(p) => p,
                _ => continue,
            },
            _ => continue,
        };
        for (i, p) in proto.parameters.iter().enumerate() {
            let ty = match &**p {
                ast::FunctionParameterDeclarationData::Named(_, d) => &d.ty,
                ast::FunctionParameterDeclarationData::Unnamed(_, t) => t,
            };
            if analyze::sampler_type(&ty.ty).is_some() {
                out.entry(proto.name.0.to_string()).or_default().insert(i);
            }
        }
    }
    out
}
