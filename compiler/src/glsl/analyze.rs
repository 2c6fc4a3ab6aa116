//! Reads what a classic GLSL stage declares at global scope: combined samplers (also inside
//! uniform structs), loose uniforms, struct types, vertex inputs, varyings and fragment outputs.
//!
//! Consumes a parsed stage; produces a [`StageInfo`] with original names and source spans. The
//! effect-level plan (units, the shared uniform block, varying locations) and the effect
//! validation are computed from these, before any rewriting.

use std::collections::{BTreeMap, BTreeSet};

use glsl_lang::ast::{self, StorageQualifierData as SQ, TypeSpecifierNonArrayData as TS};
use glsl_lang::visitor::{Host, Visit, Visitor};

use super::parse::{Parsed, Version};
use super::show;
use crate::Stage;
use crate::diag::{Code, Diagnostic, Span};
use crate::effect::Value;

/// What a sampler uniform samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SamplerType {
    Sampler2D,
    SamplerCube,
    Sampler2DArray,
    /// Depth textures sampled with a comparison (`texture(s, vec3(uv, ref))`, `shadow2D`).
    Sampler2DShadow,
    SamplerCubeShadow,
    Sampler2DArrayShadow,
}

impl SamplerType {
    pub fn glsl(self) -> &'static str {
        match self {
            SamplerType::Sampler2D => "sampler2D",
            SamplerType::SamplerCube => "samplerCube",
            SamplerType::Sampler2DArray => "sampler2DArray",
            SamplerType::Sampler2DShadow => "sampler2DShadow",
            SamplerType::SamplerCubeShadow => "samplerCubeShadow",
            SamplerType::Sampler2DArrayShadow => "sampler2DArrayShadow",
        }
    }
    /// The Vulkan-GLSL texture type of its texture half.
    pub fn texture_glsl(self) -> &'static str {
        match self {
            SamplerType::Sampler2D | SamplerType::Sampler2DShadow => "texture2D",
            SamplerType::SamplerCube | SamplerType::SamplerCubeShadow => "textureCube",
            SamplerType::Sampler2DArray | SamplerType::Sampler2DArrayShadow => "texture2DArray",
        }
    }
    /// The Vulkan-GLSL type of its sampler half.
    pub fn sampler_glsl(self) -> &'static str {
        if self.is_shadow() {
            "samplerShadow"
        } else {
            "sampler"
        }
    }
    pub fn is_shadow(self) -> bool {
        matches!(
            self,
            SamplerType::Sampler2DShadow
                | SamplerType::SamplerCubeShadow
                | SamplerType::Sampler2DArrayShadow
        )
    }
    /// The texture kind an effect declares for it.
    pub fn kind(self) -> crate::effect::TextureKind {
        use crate::effect::TextureKind as K;
        match self {
            SamplerType::Sampler2D => K::Tex2D,
            SamplerType::SamplerCube => K::Cube,
            SamplerType::Sampler2DArray => K::Tex2DArray,
            SamplerType::Sampler2DShadow => K::Depth2D,
            SamplerType::SamplerCubeShadow => K::DepthCube,
            SamplerType::Sampler2DArrayShadow => K::Depth2DArray,
        }
    }

    /// The combined sampler type that samples an effect kind.
    pub fn of_kind(kind: crate::effect::TextureKind) -> SamplerType {
        use crate::effect::TextureKind as K;
        match kind {
            K::Tex2D => SamplerType::Sampler2D,
            K::Cube => SamplerType::SamplerCube,
            K::Tex2DArray => SamplerType::Sampler2DArray,
            K::Depth2D => SamplerType::Sampler2DShadow,
            K::DepthCube => SamplerType::SamplerCubeShadow,
            K::Depth2DArray => SamplerType::Sampler2DArrayShadow,
        }
    }
}

/// A combined sampler uniform (`uniform sampler2D diffuse;`, or `material.diffuse` in a struct).
#[derive(Clone, Debug)]
pub struct SamplerDecl {
    /// The name as the application knows it (`glGetUniformLocation`).
    pub name: String,
    pub ty: SamplerType,
    /// The texture's type as a WGSL or SPIR-V stage writes it (`texture_cube<f32>`), for
    /// messages; `None` in GLSL, where `ty` is what was written.
    pub written: Option<String>,
    /// The texture global of a WGSL or SPIR-V stage (`diffuseMap_texture`); `None` in GLSL.
    pub global: Option<String>,
    pub span: Option<Span>,
}

impl SamplerDecl {
    /// The type as the stage's language writes it.
    pub fn type_text(&self) -> String {
        self.written
            .clone()
            .unwrap_or_else(|| self.ty.glsl().to_string())
    }
}

/// A loose (non-opaque) uniform, headed for the shared uniform block.
#[derive(Clone, Debug)]
pub struct UniformDecl {
    pub name: String,
    /// The GLSL type as declared, without array (`vec3`, `bool`, `Light`).
    pub ty: String,
    /// Array length, if an array (`uniform vec3 lights[4]`).
    pub array: Option<u32>,
    /// The struct type's name, if the type is a struct.
    pub struct_name: Option<String>,
    /// A constant initializer (`uniform float x = 1.0;`).
    pub default: Option<Value>,
    pub span: Option<Span>,
}

/// A stage input or output (attribute, varying, fragment output).
#[derive(Clone, Debug)]
pub struct Varying {
    /// The name that matches across stages (`Block.member` flattened to `Block_member`).
    pub name: String,
    /// The GLSL type (`vec3`, `mat3`).
    pub ty: String,
    pub array: Option<u32>,
    pub interpolation: Option<String>,
    pub location: Option<u32>,
    pub span: Option<Span>,
}

/// Global declarations of one stage.
#[derive(Clone, Debug)]
pub struct StageInfo {
    pub stage: Stage,
    pub version: Version,
    pub samplers: Vec<SamplerDecl>,
    pub uniforms: Vec<UniformDecl>,
    /// Struct definitions by name, as GLSL text with their sampler fields removed.
    pub structs: BTreeMap<String, String>,
    pub inputs: Vec<Varying>,
    pub outputs: Vec<Varying>,
    /// `gl_FragColor` is written.
    pub uses_frag_color: bool,
    /// `gl_FragData[n]` indices written.
    pub frag_data: BTreeSet<u32>,
    /// Names of user-declared functions.
    pub functions: BTreeSet<String>,
    /// Struct name → its non-sampler fields (type, array length), for std140 layout.
    pub struct_fields: BTreeMap<String, Vec<(String, Option<u32>)>>,
    /// Struct name → the names of the fields `struct_fields` lists, in the same order.
    pub struct_field_names: BTreeMap<String, Vec<String>>,
    /// Vulkan-GLSL textures and samplers declared apart (`uniform texture2D t;`).
    pub separate: Vec<SeparateDecl>,
    /// (texture, sampler) pairs that `sampler2D(t, s)`-style constructors join, in order.
    pub pairs: Vec<(String, String)>,
    /// Semantics the compatibility profile implies for the globals [`super::compat`] declared.
    pub implicit: BTreeMap<String, super::compat::Implicit>,
    /// Varyings link with the other stage by location (WGSL, SPIR-V), not by name (GLSL).
    pub links_by_location: bool,
}

impl StageInfo {
    /// A stage with no declarations yet.
    pub fn described(stage: Stage, version: Version) -> StageInfo {
        StageInfo {
            stage,
            version,
            samplers: Vec::new(),
            uniforms: Vec::new(),
            structs: BTreeMap::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            uses_frag_color: false,
            frag_data: BTreeSet::new(),
            functions: BTreeSet::new(),
            struct_fields: BTreeMap::new(),
            struct_field_names: BTreeMap::new(),
            separate: Vec::new(),
            pairs: Vec::new(),
            implicit: BTreeMap::new(),
            links_by_location: false,
        }
    }
}

/// A Vulkan-GLSL texture or sampler declared on its own:
/// `layout(set = 1, binding = 0) uniform texture2D t;`, `… uniform sampler s;`.
#[derive(Clone, Debug)]
pub struct SeparateDecl {
    pub name: String,
    /// The texture's kind as a combined sampler type; `None` for a sampler.
    pub texture: Option<SamplerType>,
    /// `layout(set, binding)` as written.
    pub set: Option<u32>,
    pub binding: Option<u32>,
    pub span: Option<Span>,
}

/// A struct type's fields, split into samplers and the rest.
#[derive(Clone, Debug, Default)]
pub struct StructShape {
    pub samplers: Vec<(String, SamplerType)>,
    pub plain: usize,
}

/// Struct name → shape, for the structs declared in a unit.
pub fn struct_shapes(unit: &ast::TranslationUnit) -> BTreeMap<String, StructShape> {
    let mut shapes = BTreeMap::new();
    for decl in &unit.0 {
        if let Some(s) = struct_of_decl(decl) {
            let Some(name) = &s.name else { continue };
            let mut shape = StructShape::default();
            for field in &s.fields {
                match sampler_type(&field.ty.ty) {
                    Some(t) => {
                        for id in &field.identifiers {
                            shape.samplers.push((id.ident.0.to_string(), t));
                        }
                    }
                    None => shape.plain += field.identifiers.len(),
                }
            }
            shapes.insert(name.0.to_string(), shape);
        }
    }
    shapes
}

/// The struct specifier a global declaration defines, if any.
pub fn struct_of_decl(decl: &ast::ExternalDeclaration) -> Option<&ast::StructSpecifier> {
    let ast::ExternalDeclarationData::Declaration(d) = &**decl else {
        return None;
    };
    let ast::DeclarationData::InitDeclaratorList(list) = &**d else {
        return None;
    };
    match &*list.head.ty.ty.ty {
        TS::Struct(s) => Some(s),
        _ => None,
    }
}

/// A Vulkan-GLSL separate texture (`Some(kind)`) or sampler (`None`) type.
pub fn separate_type(ty: &ast::TypeSpecifierNonArray) -> Option<Option<SamplerType>> {
    match **ty {
        TS::Texture2D => Some(Some(SamplerType::Sampler2D)),
        TS::TextureCube => Some(Some(SamplerType::SamplerCube)),
        TS::Texture2DArray => Some(Some(SamplerType::Sampler2DArray)),
        TS::Sampler | TS::SamplerShadow => Some(None),
        _ => None,
    }
}

/// Every `sampler2D(t, s)` / `samplerCube(t, s)` of the unit: (texture, sampler) names, each
/// pair once, in order.
fn sampler_pairs(unit: &ast::TranslationUnit) -> Vec<(String, String)> {
    struct Pairs(Vec<(String, String)>);
    impl Visitor for Pairs {
        fn visit_expr(&mut self, e: &ast::Expr) -> Visit {
            if let ast::ExprData::FunCall(f, args) = &**e
                && let ast::FunIdentifierData::TypeSpecifier(t) = &**f
                && sampler_type(&t.ty).is_some()
                && let [a, b] = args.as_slice()
                && let (ast::ExprData::Variable(tex), ast::ExprData::Variable(smp)) = (&**a, &**b)
            {
                let pair = (tex.0.to_string(), smp.0.to_string());
                if !self.0.contains(&pair) {
                    self.0.push(pair);
                }
            }
            Visit::Children
        }
    }
    let mut p = Pairs(Vec::new());
    unit.visit(&mut p);
    p.0
}

/// An integer `layout(NAME = N)` of a qualifier.
pub fn layout_int(q: &Option<ast::TypeQualifier>, name: &str) -> Option<u32> {
    q.as_ref()?
        .qualifiers
        .iter()
        .find_map(|spec| match &**spec {
            ast::TypeQualifierSpecData::Layout(l) => l.ids.iter().find_map(|id| match &**id {
                ast::LayoutQualifierSpecData::Identifier(n, Some(value)) if n.0 == name => {
                    match &***value {
                        ast::ExprData::IntConst(n) => u32::try_from(*n).ok(),
                        ast::ExprData::UIntConst(n) => Some(*n),
                        _ => None,
                    }
                }
                _ => None,
            }),
            _ => None,
        })
}

pub fn sampler_type(ty: &ast::TypeSpecifierNonArray) -> Option<SamplerType> {
    match **ty {
        TS::Sampler2D => Some(SamplerType::Sampler2D),
        TS::SamplerCube => Some(SamplerType::SamplerCube),
        TS::Sampler2DArray => Some(SamplerType::Sampler2DArray),
        TS::Sampler2DShadow => Some(SamplerType::Sampler2DShadow),
        TS::SamplerCubeShadow => Some(SamplerType::SamplerCubeShadow),
        TS::Sampler2DArrayShadow => Some(SamplerType::Sampler2DArrayShadow),
        _ => None,
    }
}

/// An opaque type this compiler does not translate (shadow samplers, 3D textures, images).
pub fn unsupported_opaque(ty: &ast::TypeSpecifierNonArray) -> Option<String> {
    if matches!(**ty, TS::TypeName(_) | TS::Struct(_)) {
        return None;
    }
    let text = show::type_non_array(ty);
    let opaque = text.contains("sampler") || text.contains("image") || text.starts_with("texture");
    (opaque && sampler_type(ty).is_none()).then_some(text)
}

pub fn storage(q: &Option<ast::TypeQualifier>) -> Option<SQ> {
    q.as_ref()?
        .qualifiers
        .iter()
        .find_map(|spec| match &**spec {
            ast::TypeQualifierSpecData::Storage(s) => match &**s {
                SQ::Uniform => Some(SQ::Uniform),
                SQ::In => Some(SQ::In),
                SQ::Out => Some(SQ::Out),
                SQ::Attribute => Some(SQ::Attribute),
                SQ::Varying => Some(SQ::Varying),
                SQ::Const => Some(SQ::Const),
                SQ::Buffer => Some(SQ::Buffer),
                SQ::Shared => Some(SQ::Shared),
                _ => None,
            },
            _ => None,
        })
}

pub fn interpolation(q: &Option<ast::TypeQualifier>) -> Option<String> {
    q.as_ref()?
        .qualifiers
        .iter()
        .find_map(|spec| match &**spec {
            ast::TypeQualifierSpecData::Interpolation(i) => Some(
                match **i {
                    ast::InterpolationQualifierData::Smooth => "smooth",
                    ast::InterpolationQualifierData::Flat => "flat",
                    ast::InterpolationQualifierData::NoPerspective => "noperspective",
                }
                .to_string(),
            ),
            _ => None,
        })
}

pub fn location(q: &Option<ast::TypeQualifier>) -> Option<u32> {
    layout_int(q, "location")
}

pub fn array_len(
    spec: &Option<ast::ArraySpecifier>,
    parsed: &Parsed,
) -> Result<Option<u32>, Diagnostic> {
    let Some(spec) = spec else { return Ok(None) };
    match spec.dimensions.as_slice() {
        [dim] => match &**dim {
            ast::ArraySpecifierDimensionData::ExplicitlySized(e) => {
                match super::parse::const_int(e, &parsed.int_constants, 0) {
                    Some(n) if n > 0 && n <= i64::from(i32::MAX) => Ok(Some(n as u32)),
                    _ => Err(Diagnostic::error(
                        Code::ArraySize,
                        "array sizes of uniforms and varyings must be positive integer constant expressions",
                    )
                    .with_primary(parsed.span(spec.span), "this size")
                    .with_note("literals, macros and `const int` globals declared before, with + - * / % << >>, are constant here")),
                }
            }
            ast::ArraySpecifierDimensionData::Unsized => Err(Diagnostic::error(
                Code::ArraySize,
                "an unsized array cannot be a uniform or varying",
            )
            .with_primary(parsed.span(spec.span), "no size")),
        },
        _ => Err(
            Diagnostic::error(Code::ArraySize, "arrays of arrays are not supported here")
                .with_primary(parsed.span(spec.span), "several dimensions"),
        ),
    }
}

/// Analyzes a parsed stage's globals.
///
/// # Errors
/// Constructs that cannot be taken to WebGPU (shadow samplers, arrays of samplers, storage
/// buffers, matrix-typed or unsized varyings), with their spans.
pub fn analyze(parsed: &Parsed, stage: Stage) -> Result<StageInfo, Vec<Diagnostic>> {
    let mut info = StageInfo {
        pairs: sampler_pairs(&parsed.unit),
        ..StageInfo::described(stage, parsed.version)
    };
    let mut errors = Vec::new();
    let shapes = struct_shapes(&parsed.unit);

    for decl in &parsed.unit.0 {
        match &**decl {
            ast::ExternalDeclarationData::FunctionDefinition(f) => {
                info.functions.insert(f.prototype.name.0.to_string());
            }
            ast::ExternalDeclarationData::Declaration(d) => match &**d {
                ast::DeclarationData::InitDeclaratorList(list) => {
                    if let Some(s) = struct_of_decl(decl)
                        && let Some(name) = &s.name
                    {
                        info.structs
                            .insert(name.0.to_string(), struct_without_samplers(s));
                        let mut fields = Vec::new();
                        let mut names = Vec::new();
                        for field in &s.fields {
                            if sampler_type(&field.ty.ty).is_some() {
                                continue;
                            }
                            for id in &field.identifiers {
                                let spec =
                                    id.array_spec.clone().or(field.ty.array_specifier.clone());
                                let n = array_len(&spec, parsed).ok().flatten();
                                fields.push((show::type_non_array(&field.ty.ty), n));
                                names.push(id.ident.0.to_string());
                            }
                        }
                        info.struct_fields.insert(name.0.to_string(), fields);
                        info.struct_field_names.insert(name.0.to_string(), names);
                    }
                    if let Err(e) = analyze_list(parsed, stage, list, &shapes, &mut info) {
                        errors.push(e);
                    }
                }
                ast::DeclarationData::Block(block) => {
                    if let Err(e) = analyze_block(parsed, block, &mut info) {
                        errors.push(e);
                    }
                }
                _ => {}
            },
            ast::ExternalDeclarationData::Preprocessor(_) => {}
        }
    }

    // gl_FragColor / gl_FragData use.
    let mut finder = FragOutputs::default();
    parsed.unit.visit(&mut finder);
    info.uses_frag_color = finder.frag_color;
    info.frag_data = finder.frag_data;
    if finder.dynamic_frag_data {
        errors.push(
            Diagnostic::error(
                Code::DynamicFragData,
                "gl_FragData must be indexed with a constant",
            )
            .with_primary(parsed.span(finder.dynamic_span), "not a constant index"),
        );
    }

    if errors.is_empty() {
        Ok(info)
    } else {
        Err(errors)
    }
}

/// One declarator of a list: name, array size, span, initializer.
type Declarator<'a> = (
    String,
    Option<ast::ArraySpecifier>,
    Option<Span>,
    Option<&'a ast::Initializer>,
);

fn analyze_list(
    parsed: &Parsed,
    stage: Stage,
    list: &ast::InitDeclaratorList,
    shapes: &BTreeMap<String, StructShape>,
    info: &mut StageInfo,
) -> Result<(), Diagnostic> {
    let head = &list.head;
    let qualifier = &head.ty.qualifier;
    let Some(st) = storage(qualifier) else {
        return Ok(());
    };
    // Every declarator of the list: `uniform float a, b[2];`
    let mut names: Vec<Declarator> = Vec::new();
    if let Some(name) = &head.name {
        names.push((
            name.0.to_string(),
            head.array_specifier
                .clone()
                .or_else(|| head.ty.ty.array_specifier.clone()),
            parsed.span(name.span),
            head.initializer.as_ref(),
        ));
    }
    for tail in &list.tail {
        names.push((
            tail.ident.ident.0.to_string(),
            tail.ident
                .array_spec
                .clone()
                .or_else(|| head.ty.ty.array_specifier.clone()),
            parsed.span(tail.ident.ident.span),
            tail.initializer.as_ref(),
        ));
    }
    let ty = &head.ty.ty.ty;
    let ty_text = show::type_non_array(ty);

    match st {
        SQ::Buffer | SQ::Shared => Err(Diagnostic::error(
            Code::StorageBuffer,
            "storage buffers and shared memory are not part of classic effects",
        )
        .with_primary(parsed.span(head.span), "declared here")),
        SQ::Uniform => {
            if let Some(texture) = separate_type(ty) {
                for (name, array, span, _) in names {
                    if array.is_some() {
                        return Err(Diagnostic::error(
                            Code::SamplerArray,
                            "arrays of textures or samplers are not supported: declare one per texture unit",
                        )
                        .with_primary(span, "an array"));
                    }
                    info.separate.push(SeparateDecl {
                        name,
                        texture,
                        set: layout_int(&head.ty.qualifier, "set"),
                        binding: layout_int(&head.ty.qualifier, "binding"),
                        span,
                    });
                }
                return Ok(());
            }
            if let Some(other) = unsupported_opaque(ty) {
                return Err(Diagnostic::error(
                    Code::SamplerType,
                    format!("`{other}` is not supported: effects sample sampler2D and samplerCube"),
                )
                .with_primary(parsed.span(head.ty.span), "this type"));
            }
            for (name, array, span, init) in names {
                if let Some(t) = sampler_type(ty) {
                    if array.is_some() {
                        return Err(Diagnostic::error(
                            Code::SamplerArray,
                            "arrays of samplers are not supported: declare one sampler per texture unit",
                        )
                        .with_primary(span, "an array of samplers"));
                    }
                    info.samplers.push(SamplerDecl {
                        name,
                        ty: t,
                        written: None,
                        global: None,
                        span,
                    });
                    continue;
                }
                let struct_name = match &**ty {
                    TS::TypeName(n) => Some(n.0.to_string()),
                    TS::Struct(s) => s.name.as_ref().map(|n| n.0.to_string()),
                    _ => None,
                };
                let shape = struct_name.as_ref().and_then(|n| shapes.get(n));
                if let Some(shape) = shape {
                    if !shape.samplers.is_empty() && array.is_some() {
                        return Err(Diagnostic::error(
                            Code::SamplerArray,
                            "arrays of structs that contain samplers are not supported",
                        )
                        .with_primary(span, "an array of structs with samplers"));
                    }
                    for (field, t) in &shape.samplers {
                        info.samplers.push(SamplerDecl {
                            name: format!("{name}.{field}"),
                            ty: *t,
                            written: None,
                            global: None,
                            span: span.clone(),
                        });
                    }
                    if shape.plain == 0 {
                        continue;
                    }
                }
                let array = array_len(&array, parsed)?;
                info.uniforms.push(UniformDecl {
                    name,
                    ty: ty_text.clone(),
                    array,
                    struct_name,
                    default: init.and_then(|i| constant_value(i, &ty_text)),
                    span,
                });
            }
            Ok(())
        }
        SQ::In | SQ::Out | SQ::Attribute | SQ::Varying => {
            let is_input = match st {
                SQ::In | SQ::Attribute => true,
                SQ::Varying => stage == Stage::Fragment,
                _ => false,
            };
            for (name, array, span, _) in names {
                let array = array_len(&array, parsed)?;
                let v = Varying {
                    name,
                    ty: ty_text.clone(),
                    array,
                    interpolation: interpolation(qualifier),
                    location: location(qualifier),
                    span,
                };
                if is_input {
                    info.inputs.push(v);
                } else {
                    info.outputs.push(v);
                }
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

fn analyze_block(
    parsed: &Parsed,
    block: &ast::Block,
    info: &mut StageInfo,
) -> Result<(), Diagnostic> {
    let q = Some(block.qualifier.clone());
    let Some(st) = storage(&q) else { return Ok(()) };
    if block.name.0.starts_with("gl_") {
        return Ok(());
    }
    match st {
        SQ::In | SQ::Out => {
            if block
                .identifier
                .as_ref()
                .is_some_and(|i| i.array_spec.is_some())
            {
                return Err(Diagnostic::error(
                    Code::ArrayedBlock,
                    "arrayed interface blocks belong to geometry and tessellation stages, which WebGPU does not have",
                )
                .with_primary(parsed.span(block.span), "this block"));
            }
            let block_interp = interpolation(&q);
            for field in &block.fields {
                let ty = show::type_non_array(&field.ty.ty);
                for id in &field.identifiers {
                    let name = flattened_block_member(block, &id.ident.0);
                    let v = Varying {
                        name,
                        ty: ty.clone(),
                        array: array_len(
                            &id.array_spec.clone().or(field.ty.array_specifier.clone()),
                            parsed,
                        )?,
                        interpolation: interpolation(&field.qualifier).or(block_interp.clone()),
                        location: None,
                        span: parsed.span(id.ident.span),
                    };
                    if st == SQ::In {
                        info.inputs.push(v);
                    } else {
                        info.outputs.push(v);
                    }
                }
            }
            Ok(())
        }
        // `uniform Matrices { mat4 projection; mat4 view; };` (LearnOpenGL): without an instance
        // name its members are globals, so they join the shared block like loose uniforms.
        // A block with its own `layout(binding = N)` in Vulkan GLSL keeps it, as written; in
        // OpenGL's GLSL (4.20, ESSL 3.10) the binding is a UBO binding point, which the effect's
        // binding model replaces, as it does a sampler's.
        SQ::Uniform if layout_int(&q, "binding").is_some() && parsed.vulkan_flavoured() => Ok(()),
        // With an instance name (`uniform Material { … } material;`), each member joins it as
        // `Material.member`, GL's name for it, so the stages match by block name as GL does.
        SQ::Uniform
            if block
                .identifier
                .as_ref()
                .is_none_or(|i| i.array_spec.is_none()) =>
        {
            let prefix = block
                .identifier
                .as_ref()
                .map(|_| format!("{}.", block.name.0))
                .unwrap_or_default();
            for field in &block.fields {
                let ty = show::type_non_array(&field.ty.ty);
                let struct_name = match &*field.ty.ty {
                    TS::TypeName(n) => Some(n.0.to_string()),
                    _ => None,
                };
                for id in &field.identifiers {
                    let spec = id.array_spec.clone().or(field.ty.array_specifier.clone());
                    info.uniforms.push(UniformDecl {
                        name: format!("{prefix}{}", id.ident.0),
                        ty: ty.clone(),
                        array: array_len(&spec, parsed)?,
                        struct_name: struct_name.clone(),
                        default: None,
                        span: parsed.span(id.ident.span),
                    });
                }
            }
            Ok(())
        }
        SQ::Buffer => Err(Diagnostic::error(
            Code::StorageBuffer,
            "storage buffers are not part of classic effects",
        )
        .with_primary(parsed.span(block.span), "declared here")),
        _ => Ok(()),
    }
}

/// The varying name of an interface block member: members of a named block are matched across
/// stages by block name and member name, so `VS_OUT { vec3 n; }` gives `VS_OUT_n`; members of a
/// block without an instance name are globals and keep their names.
pub fn flattened_block_member(block: &ast::Block, member: &str) -> String {
    if block.identifier.is_some() {
        format!("{}_{}", block.name.0, member)
    } else {
        member.to_string()
    }
}

/// Reads a literal initializer (`1.0`, `vec3(1.0, 0.5, 0.0)`, `true`) as a default value.
pub fn constant_value(init: &ast::Initializer, ty: &str) -> Option<Value> {
    let ast::InitializerData::Simple(e) = &**init else {
        return None;
    };
    let scalar = |e: &ast::Expr| -> Option<f32> {
        match &**e {
            ast::ExprData::FloatConst(f) => Some(*f),
            ast::ExprData::IntConst(i) => Some(*i as f32),
            ast::ExprData::UIntConst(u) => Some(*u as f32),
            ast::ExprData::DoubleConst(d) => Some(*d as f32),
            ast::ExprData::Unary(op, inner) if matches!(**op, ast::UnaryOpData::Minus) => {
                match &***inner {
                    ast::ExprData::FloatConst(f) => Some(-*f),
                    ast::ExprData::IntConst(i) => Some(-(*i as f32)),
                    _ => None,
                }
            }
            _ => None,
        }
    };
    match (ty, &***e) {
        ("bool", ast::ExprData::BoolConst(b)) => Some(Value::Bool(*b)),
        ("int", ast::ExprData::IntConst(i)) => Some(Value::Int(*i)),
        ("uint", ast::ExprData::UIntConst(u)) => Some(Value::UInt(*u)),
        ("int", _) => scalar(e).map(|f| Value::Int(f as i32)),
        ("float", _) => scalar(e).map(Value::Float),
        ("vec2" | "vec3" | "vec4", ast::ExprData::FunCall(_, args)) => {
            let v: Option<Vec<f32>> = args.iter().map(scalar).collect();
            let v = v?;
            let n = match ty {
                "vec2" => 2,
                "vec3" => 3,
                _ => 4,
            };
            let get = |i: usize| {
                if v.len() == 1 {
                    v.first().copied()
                } else {
                    v.get(i).copied()
                }
            };
            if v.len() != 1 && v.len() != n {
                return None;
            }
            match n {
                2 => Some(Value::Vec2((get(0)?, get(1)?))),
                3 => Some(Value::Vec3((get(0)?, get(1)?, get(2)?))),
                _ => Some(Value::Vec4((get(0)?, get(1)?, get(2)?, get(3)?))),
            }
        }
        _ => None,
    }
}

#[derive(Default)]
struct FragOutputs {
    frag_color: bool,
    frag_data: BTreeSet<u32>,
    dynamic_frag_data: bool,
    dynamic_span: Option<lang_util::position::NodeSpan>,
}

impl Visitor for FragOutputs {
    fn visit_expr(&mut self, e: &ast::Expr) -> Visit {
        match &**e {
            ast::ExprData::Variable(v) if v.0 == "gl_FragColor" => self.frag_color = true,
            ast::ExprData::Bracket(base, index) => {
                if let ast::ExprData::Variable(v) = &***base
                    && v.0 == "gl_FragData"
                {
                    match &***index {
                        ast::ExprData::IntConst(n) if *n >= 0 => {
                            self.frag_data.insert(*n as u32);
                        }
                        ast::ExprData::UIntConst(n) => {
                            self.frag_data.insert(*n);
                        }
                        _ => {
                            self.dynamic_frag_data = true;
                            self.dynamic_span = e.span;
                        }
                    }
                    return Visit::Parent;
                }
            }
            _ => {}
        }
        Visit::Children
    }
}

/// A struct definition as GLSL, without its sampler fields (they become separate bindings).
pub fn struct_without_samplers(s: &ast::StructSpecifier) -> String {
    let mut out = String::new();
    out.push_str("struct ");
    if let Some(n) = &s.name {
        out.push_str(&n.0);
    }
    out.push_str(" {\n");
    for field in &s.fields {
        if sampler_type(&field.ty.ty).is_some() {
            continue;
        }
        let ty = show::type_specifier(&field.ty);
        let names: Vec<String> = field
            .identifiers
            .iter()
            .map(|id| {
                let mut n = id.ident.0.to_string();
                if let Some(a) = &id.array_spec {
                    n.push_str(&show::array_spec(a));
                }
                n
            })
            .collect();
        out.push_str(&format!("    {ty} {};\n", names.join(", ")));
    }
    out.push_str("};");
    out
}
