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
    matrix_columns, packing, sampler_binding, std140, stored_type, texture_binding, twin_name,
    unpack_name,
};
use crate::diag::{Code, Diagnostic, Span};
use crate::plan::Plan;

mod declare;
mod expr;

pub use declare::location_for;
use declare::*;
use expr::*;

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
    // Later keywords a classic shader may use as names (see glsl::parse's LATER_KEYWORDS).
    "centroid",
    "smooth",
    "flat",
    "noperspective",
    "layout",
    "uint",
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
        // The shared block is written into every stage, also one that never names a member.
        if namer.taken.contains(*name) || plan.block.iter().any(|u| u.name == *name) {
            let fresh = namer.fresh(&format!("{name}_"));
            reserved.insert(name.to_string(), fresh);
        }
    }
    let glsl_name = |n: &str| reserved.get(n).cloned().unwrap_or_else(|| n.to_string());
    let original = |n: &str| {
        reserved
            .iter()
            .find(|(_, fresh)| fresh.as_str() == n)
            .map_or_else(|| n.to_string(), |(name, _)| name.clone())
    };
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

    // The shared uniform block: every stage declares all members so the layouts agree. A struct
    // uniform held as its storage twin is read through a private copy of the user's type.
    let mut unpacked: Vec<declare::Unpacked> = Vec::new();
    for u in &plan.block {
        let member = block_member(&glsl_name(&u.name));
        if plan.twins.contains_key(&u.ty) && info.uniforms.iter().any(|d| d.name == u.name) {
            let private = namer.fresh(&format!("effectc_{member}"));
            globals.unpacked.insert(member.clone(), private.clone());
            unpacked.push(declare::Unpacked {
                member: member.clone(),
                private,
                ty: u.ty.clone(),
                array: u.array,
            });
        }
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
                    emit_block(
                        &mut items,
                        plan,
                        &structs_defined,
                        &glsl_name,
                        span.clone(),
                        &unpacked,
                        &mut private_inits,
                    );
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
                            &original,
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
        emit_block(
            &mut items,
            plan,
            &structs_defined,
            &glsl_name,
            None,
            &unpacked,
            &mut private_inits,
        );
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
    /// Struct uniforms held as storage twins: block member → the private copy code reads.
    unpacked: HashMap<String, String>,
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

/// The lanes of a `uvec4` that hold a `bool` array element of `width` lanes: `x` … `xyzw`.
fn bool_lanes(width: u32) -> &'static str {
    ["x", "xy", "xyz", "xyzw"][(width as usize).clamp(1, 4) - 1]
}

/// [`bool_of_uint_expr`] as GLSL text, for the declarations the legalizer writes.
fn bool_of_uint_text(e: &str, width: u32) -> String {
    if width == 1 {
        format!("{e} != 0u")
    } else {
        format!("notEqual({e}, uvec{width}(0u))")
    }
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
