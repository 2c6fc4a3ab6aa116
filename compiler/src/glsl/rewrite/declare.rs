//! The legalized stage's global declarations: uniforms into the shared block, samplers split
//! into textures and samplers at their unit's bindings, inputs and outputs at their locations
//! (matrices as columns), global initializers moved into `main`.

use super::*;

/// A struct uniform the block holds as its storage twin, read by this stage through a private
/// copy of the user's type.
pub(super) struct Unpacked {
    /// The block member.
    pub(super) member: String,
    /// The private global the stage's code reads instead.
    pub(super) private: String,
    /// The user's struct type.
    pub(super) ty: String,
    pub(super) array: Option<u32>,
}

#[allow(clippy::too_many_arguments)]
pub(super) fn emit_block(
    items: &mut Vec<Item>,
    plan: &Plan,
    structs_defined: &BTreeSet<String>,
    glsl_name: &dyn Fn(&str) -> String,
    span: Option<Span>,
    unpacked: &[Unpacked],
    private_inits: &mut Vec<String>,
) {
    if plan.block.is_empty() {
        return;
    }
    // Struct types the other stage declared and this one does not, each after the structs its
    // fields use.
    let mut done = structs_defined.clone();
    for name in plan.structs.keys() {
        define_struct(name, plan, &mut done, items, &span, 0);
    }
    // Storage twins, each after the twins its fields hold.
    let mut twins = Vec::new();
    for name in plan.twins.keys() {
        order_twins(name, plan, &mut twins, 0);
    }
    for name in &twins {
        items.push(Item::Text(
            twin_definition(name, plan, glsl_name),
            span.clone(),
        ));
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
        // A twin has its struct's std140 layout: it stores each field in as many bytes.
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
        let stored = plan.twins.get(&u.ty).cloned().unwrap_or(stored);
        text.push_str(&format!(
            "    {stored} {}{array};\n",
            block_member(&glsl_name(&u.name))
        ));
    }
    text.push_str("};");
    items.push(Item::Text(text, span.clone()));
    if unpacked.is_empty() {
        return;
    }
    for name in &twins {
        items.push(Item::Text(
            unpack_function(name, plan, glsl_name),
            span.clone(),
        ));
    }
    for u in unpacked {
        let unpack = unpack_name(&u.ty);
        let (array, init) = match u.array {
            None => (
                String::new(),
                format!("{} = {unpack}({});", u.private, u.member),
            ),
            Some(n) => (
                format!("[{n}]"),
                format!(
                    "for (int effectc_i = 0; effectc_i < {n}; effectc_i++) {{ {}[effectc_i] = {unpack}({}[effectc_i]); }}",
                    u.private, u.member
                ),
            ),
        };
        items.push(Item::Text(
            format!("{} {}{array};", u.ty, u.private),
            span.clone(),
        ));
        private_inits.push(init);
    }
}

/// The fields of a struct: (name, type, array length), padding included.
fn fields_of<'p>(
    name: &str,
    plan: &'p Plan,
) -> impl Iterator<Item = (&'p String, &'p String, Option<u32>)> {
    let types = plan.struct_fields.get(name).into_iter().flatten();
    let names = plan.struct_field_names.get(name).into_iter().flatten();
    names.zip(types).map(|(n, (ty, array))| (n, ty, *array))
}

/// Lists `name`'s twin after the twins of its fields.
fn order_twins(name: &str, plan: &Plan, out: &mut Vec<String>, depth: usize) {
    if depth > 64 || out.iter().any(|n| n == name) || !plan.twins.contains_key(name) {
        return;
    }
    for (_, ty, _) in fields_of(name, plan) {
        order_twins(ty, plan, out, depth + 1);
    }
    out.push(name.to_string());
}

/// `struct effectc_std140_L { vec3 p; vec4 w[2]; uint on; };`: the user's struct with each
/// field stored as the block can hold it.
fn twin_definition(name: &str, plan: &Plan, glsl_name: &dyn Fn(&str) -> String) -> String {
    let mut text = format!("struct {} {{\n", twin_name(name));
    for (field, ty, array) in fields_of(name, plan) {
        let stored = plan
            .twins
            .get(ty)
            .cloned()
            .unwrap_or_else(|| stored_type(ty, array));
        let array = array.map(|n| format!("[{n}]")).unwrap_or_default();
        text.push_str(&format!("    {stored} {}{array};\n", glsl_name(field)));
    }
    text.push_str("};");
    text
}

/// `L effectc_unpack_L(effectc_std140_L s)`: the twin's fields converted back, element by
/// element where the twin stores an array differently.
fn unpack_function(name: &str, plan: &Plan, glsl_name: &dyn Fn(&str) -> String) -> String {
    let mut text = format!(
        "{name} {}({} s) {{\n    {name} r;\n",
        unpack_name(name),
        twin_name(name)
    );
    for (field, ty, array) in fields_of(name, plan) {
        let f = glsl_name(field);
        let nested = plan.twins.contains_key(ty);
        let packing = packing(ty, array);
        // The value of one stored element (`at` indexes an array).
        let value = |at: &str| {
            let stored = format!("s.{f}{at}");
            if nested {
                return format!("{}({stored})", unpack_name(ty));
            }
            match packing {
                Some(Packing::Bool(n)) => bool_of_uint_text(&stored, n),
                Some(Packing::BoolArray(n)) => {
                    bool_of_uint_text(&format!("{stored}.{}", bool_lanes(n)), n)
                }
                Some(Packing::Padded(_, swizzle)) => format!("{stored}.{swizzle}"),
                None => stored,
            }
        };
        match array {
            Some(n) if nested || packing.is_some() => text.push_str(&format!(
                "    for (int i = 0; i < {n}; i++) {{ r.{f}[i] = {}; }}\n",
                value("[i]")
            )),
            _ => text.push_str(&format!("    r.{f} = {};\n", value(""))),
        }
    }
    text.push_str("    return r;\n}");
    text
}

/// Defines a struct the other stage declared, after the structs of its fields.
fn define_struct(
    name: &str,
    plan: &Plan,
    done: &mut BTreeSet<String>,
    items: &mut Vec<Item>,
    span: &Option<Span>,
    depth: usize,
) {
    // Struct nesting is bounded by the parser's limits; the depth guard keeps a cycle (which
    // GLSL cannot express) from recursing.
    if depth > 64 || !done.insert(name.to_string()) {
        return;
    }
    for (ty, _) in plan.struct_fields.get(name).into_iter().flatten() {
        if plan.structs.contains_key(ty) {
            define_struct(ty, plan, done, items, span, depth + 1);
        }
    }
    if let Some(text) = plan.structs.get(name) {
        items.push(Item::Text(text.clone(), span.clone()));
    }
}

/// A `uniform`/`in`/`out` declaration list at global scope; returns its replacement text.
#[allow(clippy::too_many_arguments)]
/// A Vulkan-GLSL texture or sampler declaration: at its effect unit's binding where the plan
/// moved it, else as written.
pub(super) fn separate_declaration(list: &ast::InitDeclaratorList, plan: &Plan) -> String {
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
pub(super) fn move_initializers(
    list: &mut ast::InitDeclaratorList,
    inits: &mut Vec<ast::Statement>,
) {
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
pub(super) fn is_literal(e: &ast::Expr) -> bool {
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
pub(super) fn global_list(
    list: ast::InitDeclaratorList,
    stage: Stage,
    plan: &Plan,
    namer: &mut Namer,
    private_inits: &mut Vec<String>,
    private_finals: &mut Vec<String>,
    global_inits: &mut Vec<ast::Statement>,
    parsed: &Parsed,
    original: &dyn Fn(&str) -> String,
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
                // The plan knows the user's name; a reserved one was renamed since.
                let location = location_for(stage, is_input, &original(&name), plan);
                let Some(location) = location else {
                    // A fragment input no vertex output feeds was reported by validation; a
                    // standalone shader numbers its own.
                    continue;
                };
                // A fragment output of fewer than four components: OpenGL stores what it has
                // into the colour buffer (the rest as 0, alpha 1, as drivers do); WebGPU refuses
                // a pipeline whose output is narrower than its target, so it is written as a
                // vec4 at every return of main.
                let pad = match ty.as_str() {
                    "float" => Some(", 0.0, 0.0, 1.0"),
                    "vec2" => Some(", 0.0, 1.0"),
                    "vec3" => Some(", 1.0"),
                    _ => None,
                };
                if stage == Stage::Fragment
                    && !is_input
                    && array_len.is_none()
                    && let Some(pad) = pad
                {
                    let wide = namer.fresh(&format!("{name}_rgba"));
                    out.push_str(&format!(
                        "layout(location = {location}) out vec4 {wide};\n{ty} {name};\n"
                    ));
                    private_finals.push(format!("{wide} = vec4({name}{pad});"));
                    continue;
                }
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

/// The location the plan gives a stage input or output.
pub fn location_for(stage: Stage, is_input: bool, name: &str, plan: &Plan) -> Option<u32> {
    match (stage, is_input) {
        (Stage::Vertex, true) => plan.attributes.get(name).copied(),
        (Stage::Fragment, false) => plan.frag_outputs.get(name).copied(),
        _ => plan.varyings.get(name).copied(),
    }
}

/// Writes one stage input or output at `location`. WebGPU has no matrix inputs or outputs, so a
/// matrix travels as columns and a private global of the original name is rebuilt from them.
#[allow(clippy::too_many_arguments)]
pub(super) fn declare_io(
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
pub(super) fn global_block(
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
        // A block with its own binding in Vulkan GLSL stays as written (see `analyze`).
        Some(SQ::Uniform)
            if analyze::layout_int(&q, "binding").is_some() && parsed.vulkan_flavoured() =>
        {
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
