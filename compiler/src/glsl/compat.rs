//! GLSL 1.10/1.20's compatibility-profile built-ins (`gl_Vertex`, `gl_ModelViewMatrix`,
//! `gl_LightSource[n]`, `gl_TexCoord[n]`, `ftransform()`, …), which the fixed-function pipeline
//! fed and course material still uses, become ordinary declarations before anything else reads
//! the stage: attributes and uniforms with an implicit semantic (the effect file needs no entry
//! for them; the runtime fills them from the scene), and varyings.
//!
//! Consumes a parsed stage; rewrites its AST in place (each use becomes a reference to an
//! `effectc_*` global, declared at the top of the unit) and produces the implicit semantics.

use std::collections::BTreeMap;

use glsl_lang::ast;
use glsl_lang::visitor::{HostMut, Visit, VisitorMut};

use super::parse::Parsed;
use crate::Stage;
use crate::diag::{Code, Diagnostic};
use crate::effect::{
    AttributeSemantic, FogField, LightField, LightProductField, MaterialField, UniformSemantic,
};

/// GL's `gl_MaxLights` and `gl_MaxTextureCoords` (the minimums the specification asks for).
pub const MAX_LIGHTS: u32 = 8;
pub const MAX_TEXTURE_COORDS: u32 = 8;

/// A semantic the compatibility profile implies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Implicit {
    Attribute(AttributeSemantic),
    Uniform(UniformSemantic),
}

/// Lowers the stage's compatibility built-ins; returns the implicit semantics of the globals
/// it declared (by name).
///
/// # Errors
/// `gl_TexCoord` indexed by a value that is not constant (E0217), with its span.
pub fn lower(
    parsed: &mut Parsed,
    stage: Stage,
) -> Result<BTreeMap<String, Implicit>, Vec<Diagnostic>> {
    let window = redeclared_window(parsed);
    let mut l = Lowering {
        stage,
        // Vulkan GLSL's window origin is the top-left corner already; OpenGL's (every version,
        // ES too) the bottom-left, unless the stage redeclares `gl_FragCoord` with
        // `origin_upper_left`.
        window_origin_bottom_left: !parsed.vulkan_flavoured() && !window.origin_upper_left,
        pixel_center_integer: window.pixel_center_integer,
        declarations: BTreeMap::new(),
        implicit: BTreeMap::new(),
        texcoord_indices: Vec::new(),
    };
    parsed.unit.visit_mut(&mut l);
    let mut errors = Vec::new();
    for span in l.texcoord_indices.drain(..) {
        errors.push(
            Diagnostic::error(
                Code::DynamicTexCoord,
                "`gl_TexCoord` indexed by a value that is not a constant",
            )
            .with_primary(parsed.span(span), "this index")
            .with_note(
                "each texture coordinate set is a varying of its own; index it with a literal",
            ),
        );
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let text: String = l.declarations.values().map(|d| format!("{d}\n")).collect();
    let injected = if text.is_empty() {
        Vec::new()
    } else {
        use glsl_lang::parse::Parsable;
        match ast::TranslationUnit::parse(&text) {
            Ok(unit) => unit.0,
            Err(_) => {
                return Err(vec![Diagnostic::error(
                    Code::Internal,
                    format!("internal error: effectc's declarations do not parse:\n{text}"),
                )]);
            }
        }
    };
    // Before the first declaration that is not a preprocessor line (`#version` stays first).
    let at = parsed
        .unit
        .0
        .iter()
        .position(|d| !matches!(**d, ast::ExternalDeclarationData::Preprocessor(_)))
        .unwrap_or(parsed.unit.0.len());
    parsed.unit.0.splice(at..at, injected);
    Ok(l.implicit)
}

/// What a fragment stage's redeclaration of `gl_FragCoord` asks of its window coordinates.
#[derive(Default)]
struct Window {
    origin_upper_left: bool,
    pixel_center_integer: bool,
}

/// Removes the stage's redeclarations of built-ins that only qualify them —
/// `layout(origin_upper_left, pixel_center_integer) in vec4 gl_FragCoord;` and
/// `layout(depth_greater) out float gl_FragDepth;` (a hint that changes no value) — which naga
/// would read as declarations of user varyings; returns what the `gl_FragCoord` one asks.
fn redeclared_window(parsed: &mut Parsed) -> Window {
    let mut window = Window::default();
    parsed.unit.0.retain(|d| {
        let ast::ExternalDeclarationData::Declaration(decl) = &**d else {
            return true;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &**decl else {
            return true;
        };
        let Some(name) = list.head.name.as_ref().map(|n| n.0.as_str()) else {
            return true;
        };
        if !list.tail.is_empty() || !matches!(name, "gl_FragCoord" | "gl_FragDepth") {
            return true;
        }
        if name == "gl_FragCoord" {
            let layout_ids = list
                .head
                .ty
                .qualifier
                .iter()
                .flat_map(|q| &q.qualifiers)
                .filter_map(|q| match &**q {
                    ast::TypeQualifierSpecData::Layout(l) => Some(&l.ids),
                    _ => None,
                })
                .flatten();
            for id in layout_ids {
                if let ast::LayoutQualifierSpecData::Identifier(n, None) = &**id {
                    match n.0.as_str() {
                        "origin_upper_left" => window.origin_upper_left = true,
                        "pixel_center_integer" => window.pixel_center_integer = true,
                        _ => {}
                    }
                }
            }
        }
        false
    });
    window
}

struct Lowering {
    stage: Stage,
    /// Whether `gl_FragCoord` counts from the bottom-left corner (OpenGL's GLSL).
    window_origin_bottom_left: bool,
    /// Whether `gl_FragCoord` puts pixel centres on integers (`pixel_center_integer`).
    pixel_center_integer: bool,
    /// Name → its declaration, in name order (stable output).
    declarations: BTreeMap<String, String>,
    implicit: BTreeMap<String, Implicit>,
    /// Spans of `gl_TexCoord` indices that are not constant.
    texcoord_indices: Vec<Option<lang_util::position::NodeSpan>>,
}

fn var(name: &str, span: Option<lang_util::position::NodeSpan>) -> ast::Expr {
    ast::Expr::new(
        ast::ExprData::Variable(ast::Identifier::new(ast::IdentifierData(name.into()), span)),
        span,
    )
}

fn call(
    name: &str,
    args: Vec<ast::Expr>,
    span: Option<lang_util::position::NodeSpan>,
) -> ast::Expr {
    let id = ast::Identifier::new(ast::IdentifierData(name.into()), span);
    let callee = ast::Expr::new(ast::ExprData::Variable(id), span);
    ast::Expr::new(
        ast::ExprData::FunCall(
            ast::FunIdentifier::new(ast::FunIdentifierData::Expr(Box::new(callee)), span),
            args,
        ),
        span,
    )
}

/// The uniform semantic of a compatibility matrix, its type and its global's name.
fn matrix(name: &str) -> Option<(UniformSemantic, &'static str, &'static str)> {
    Some(match name {
        "gl_ModelViewMatrix" => (
            UniformSemantic::ModelToView,
            "mat4",
            "effectc_ModelViewMatrix",
        ),
        "gl_ProjectionMatrix" => (
            UniformSemantic::ViewToClip,
            "mat4",
            "effectc_ProjectionMatrix",
        ),
        "gl_ModelViewProjectionMatrix" => (
            UniformSemantic::ModelToClip,
            "mat4",
            "effectc_ModelViewProjectionMatrix",
        ),
        "gl_NormalMatrix" => (
            UniformSemantic::ViewNormalMatrix,
            "mat3",
            "effectc_NormalMatrix",
        ),
        _ => return None,
    })
}

/// A vertex attribute of the compatibility profile: semantic, type, global name.
fn attribute(name: &str) -> Option<(AttributeSemantic, &'static str, String)> {
    let (semantic, ty) = match name {
        "gl_Vertex" => (AttributeSemantic::Position, "vec4"),
        "gl_Normal" => (AttributeSemantic::Normal, "vec3"),
        "gl_Color" => (AttributeSemantic::Color, "vec4"),
        "gl_SecondaryColor" => (AttributeSemantic::SecondaryColor, "vec4"),
        "gl_FogCoord" => (AttributeSemantic::FogCoord, "float"),
        _ => {
            let n: u32 = name.strip_prefix("gl_MultiTexCoord")?.parse().ok()?;
            (AttributeSemantic::tex_coord(n)?, "vec4")
        }
    };
    Some((semantic, ty, format!("effectc_{}", &name[3..])))
}

/// A varying of the compatibility profile, as the vertex stage writes it: type and global name.
fn vertex_output(name: &str) -> Option<(&'static str, &'static str)> {
    Some(match name {
        "gl_FrontColor" => ("vec4", "effectc_FrontColor"),
        "gl_BackColor" => ("vec4", "effectc_BackColor"),
        "gl_FrontSecondaryColor" => ("vec4", "effectc_FrontSecondaryColor"),
        "gl_BackSecondaryColor" => ("vec4", "effectc_BackSecondaryColor"),
        "gl_FogFragCoord" => ("float", "effectc_FogFragCoord"),
        _ => return None,
    })
}

/// A fragment input of the compatibility profile (without two-sided lighting, GL's default, the
/// fragment colour is the front colour).
fn fragment_input(name: &str) -> Option<(&'static str, &'static str)> {
    Some(match name {
        "gl_Color" => ("vec4", "effectc_FrontColor"),
        "gl_SecondaryColor" => ("vec4", "effectc_FrontSecondaryColor"),
        "gl_FogFragCoord" => ("float", "effectc_FogFragCoord"),
        _ => return None,
    })
}

/// `gl_LightSource[i].FIELD` and the other structured state: the field's semantic and type.
fn light_field(field: &str) -> Option<(LightField, &'static str)> {
    use LightField as F;
    Some(match field {
        "ambient" => (F::Ambient, "vec4"),
        "diffuse" => (F::Diffuse, "vec4"),
        "specular" => (F::Specular, "vec4"),
        "position" => (F::Position, "vec4"),
        "halfVector" => (F::HalfVector, "vec4"),
        "spotDirection" => (F::SpotDirection, "vec3"),
        "spotExponent" => (F::SpotExponent, "float"),
        "spotCutoff" => (F::SpotCutoff, "float"),
        "spotCosCutoff" => (F::SpotCosCutoff, "float"),
        "constantAttenuation" => (F::ConstantAttenuation, "float"),
        "linearAttenuation" => (F::LinearAttenuation, "float"),
        "quadraticAttenuation" => (F::QuadraticAttenuation, "float"),
        _ => return None,
    })
}

fn material_field(field: &str) -> Option<(MaterialField, &'static str)> {
    use MaterialField as F;
    Some(match field {
        "emission" => (F::Emission, "vec4"),
        "ambient" => (F::Ambient, "vec4"),
        "diffuse" => (F::Diffuse, "vec4"),
        "specular" => (F::Specular, "vec4"),
        "shininess" => (F::Shininess, "float"),
        _ => return None,
    })
}

fn product_field(field: &str) -> Option<LightProductField> {
    Some(match field {
        "ambient" => LightProductField::Ambient,
        "diffuse" => LightProductField::Diffuse,
        "specular" => LightProductField::Specular,
        _ => return None,
    })
}

impl Lowering {
    fn uniform(&mut self, name: &str, ty: &str, array: Option<u32>, semantic: UniformSemantic) {
        let array = array.map(|n| format!("[{n}]")).unwrap_or_default();
        self.declarations
            .insert(name.to_string(), format!("uniform {ty} {name}{array};"));
        self.implicit
            .insert(name.to_string(), Implicit::Uniform(semantic));
    }

    fn varying(&mut self, name: &str, ty: &str, output: bool) {
        let dir = if output { "out" } else { "in" };
        self.declarations
            .insert(name.to_string(), format!("{dir} {ty} {name};"));
    }

    /// The replacement for a plain compatibility identifier.
    fn identifier(
        &mut self,
        name: &str,
        span: Option<lang_util::position::NodeSpan>,
    ) -> Option<ast::Expr> {
        if name == "gl_MaxLights" || name == "gl_MaxTextureCoords" {
            let n = if name == "gl_MaxLights" {
                MAX_LIGHTS
            } else {
                MAX_TEXTURE_COORDS
            };
            return Some(ast::Expr::new(ast::ExprData::IntConst(n as i32), span));
        }
        if let Some((semantic, ty, global)) = matrix(name) {
            self.uniform(global, ty, None, semantic);
            return Some(var(global, span));
        }
        // `gl_ModelViewMatrixInverse`, `…Transpose`, `…InverseTranspose`.
        for (suffix, wrap) in [
            ("InverseTranspose", &["inverse", "transpose"][..]),
            ("Inverse", &["inverse"][..]),
            ("Transpose", &["transpose"][..]),
        ] {
            if let Some(base) = name.strip_suffix(suffix)
                && let Some((semantic, ty, global)) = matrix(base)
            {
                self.uniform(global, ty, None, semantic);
                let mut e = var(global, span);
                for f in wrap {
                    e = call(f, vec![e], span);
                }
                return Some(e);
            }
        }
        if self.stage == Stage::Vertex {
            if let Some((semantic, ty, global)) = attribute(name) {
                self.declarations
                    .insert(global.clone(), format!("in {ty} {global};"));
                self.implicit
                    .insert(global.clone(), Implicit::Attribute(semantic));
                return Some(var(&global, span));
            }
            if let Some((ty, global)) = vertex_output(name) {
                self.varying(global, ty, true);
                return Some(var(global, span));
            }
        } else if let Some((ty, global)) = fragment_input(name) {
            self.varying(global, ty, false);
            return Some(var(global, span));
        } else if name == "gl_FragCoord"
            && (self.window_origin_bottom_left || self.pixel_center_integer)
        {
            // GL's window origin is its bottom-left corner, WebGPU's framebuffer origin the
            // top-left one (the picture is the same): y counts rows from the bottom again. With
            // `pixel_center_integer`, centres are at whole numbers instead of halves.
            let centre = if self.pixel_center_integer {
                " - 0.5"
            } else {
                ""
            };
            let y = if self.window_origin_bottom_left {
                self.uniform("effectc_Viewport", "vec2", None, UniformSemantic::Viewport);
                format!("effectc_Viewport.y - gl_FragCoord.y{centre}")
            } else {
                format!("gl_FragCoord.y{centre}")
            };
            self.declarations.insert(
                "effectc_fragCoord".into(),
                format!(
                    "vec4 effectc_fragCoord() {{ return vec4(gl_FragCoord.x{centre}, {y}, gl_FragCoord.zw); }}"
                ),
            );
            return Some(call("effectc_fragCoord", Vec::new(), span));
        }
        None
    }

    /// `STRUCT.field` of gl_LightModel, gl_FrontMaterial/gl_BackMaterial and the light-model
    /// products.
    fn dot(
        &mut self,
        base: &str,
        field: &str,
        span: Option<lang_util::position::NodeSpan>,
    ) -> Option<ast::Expr> {
        let (global, ty, semantic) = match base {
            "gl_LightModel" if field == "ambient" => (
                "effectc_LightModel_ambient".to_string(),
                "vec4",
                UniformSemantic::GlLightModelAmbient,
            ),
            "gl_FrontMaterial" | "gl_BackMaterial" => {
                let (f, ty) = material_field(field)?;
                (
                    format!("effectc_Material_{field}"),
                    ty,
                    UniformSemantic::GlMaterial(f),
                )
            }
            "gl_Fog" => {
                let (f, ty) = match field {
                    "color" => (FogField::Color, "vec4"),
                    "density" => (FogField::Density, "float"),
                    "start" => (FogField::Start, "float"),
                    "end" => (FogField::End, "float"),
                    "scale" => (FogField::Scale, "float"),
                    _ => return None,
                };
                (
                    format!("effectc_Fog_{field}"),
                    ty,
                    UniformSemantic::GlFog(f),
                )
            }
            "gl_FrontLightModelProduct" | "gl_BackLightModelProduct" if field == "sceneColor" => (
                "effectc_LightModelProduct_sceneColor".to_string(),
                "vec4",
                UniformSemantic::GlLightModelProduct,
            ),
            _ => return None,
        };
        self.uniform(&global, ty, None, semantic);
        Some(var(&global, span))
    }

    /// `ARRAY[i].field` of gl_LightSource and the light products: a uniform array per field.
    fn indexed_dot(
        &mut self,
        base: &str,
        index: &ast::Expr,
        field: &str,
        span: Option<lang_util::position::NodeSpan>,
    ) -> Option<ast::Expr> {
        let (global, ty, semantic) = match base {
            "gl_LightSource" => {
                let (f, ty) = light_field(field)?;
                (
                    format!("effectc_LightSource_{field}"),
                    ty,
                    UniformSemantic::GlLight(f),
                )
            }
            "gl_FrontLightProduct" | "gl_BackLightProduct" => {
                let f = product_field(field)?;
                (
                    format!("effectc_LightProduct_{field}"),
                    "vec4",
                    UniformSemantic::GlLightProduct(f),
                )
            }
            _ => return None,
        };
        self.uniform(&global, ty, Some(MAX_LIGHTS), semantic);
        Some(ast::Expr::new(
            ast::ExprData::Bracket(Box::new(var(&global, span)), Box::new(index.clone())),
            span,
        ))
    }
}

fn variable_name(e: &ast::Expr) -> Option<&str> {
    match &**e {
        ast::ExprData::Variable(v) => Some(v.0.as_str()),
        _ => None,
    }
}

impl VisitorMut for Lowering {
    fn visit_expr(&mut self, e: &mut ast::Expr) -> Visit {
        let span = e.span;
        let replacement = match &**e {
            ast::ExprData::Variable(v) => self.identifier(v.0.as_str(), span),
            ast::ExprData::Dot(base, field) => match &***base {
                ast::ExprData::Bracket(array, index) => variable_name(array)
                    .and_then(|a| self.indexed_dot(a, index, field.0.as_str(), span)),
                _ => variable_name(base).and_then(|b| self.dot(b, field.0.as_str(), span)),
            },
            ast::ExprData::Bracket(array, index) => match variable_name(array) {
                Some("gl_TexCoord") => match &***index {
                    ast::ExprData::IntConst(n) if (0..MAX_TEXTURE_COORDS as i32).contains(n) => {
                        let global = format!("effectc_TexCoord{n}");
                        self.varying(&global, "vec4", self.stage == Stage::Vertex);
                        Some(var(&global, span))
                    }
                    _ => {
                        self.texcoord_indices.push(index.span);
                        None
                    }
                },
                Some(
                    name @ ("gl_TextureMatrix"
                    | "gl_TextureMatrixInverse"
                    | "gl_TextureMatrixTranspose"
                    | "gl_TextureMatrixInverseTranspose"),
                ) => {
                    self.uniform(
                        "effectc_TextureMatrix",
                        "mat4",
                        Some(MAX_TEXTURE_COORDS),
                        UniformSemantic::TextureMatrix,
                    );
                    let mut e = ast::Expr::new(
                        ast::ExprData::Bracket(
                            Box::new(var("effectc_TextureMatrix", span)),
                            index.clone(),
                        ),
                        span,
                    );
                    let suffix = &name["gl_TextureMatrix".len()..];
                    if suffix.starts_with("Inverse") {
                        e = call("inverse", vec![e], span);
                    }
                    if suffix.ends_with("Transpose") {
                        e = call("transpose", vec![e], span);
                    }
                    Some(e)
                }
                _ => None,
            },
            ast::ExprData::FunCall(f, args) if args.is_empty() => match &**f {
                ast::FunIdentifierData::Expr(callee)
                    if variable_name(callee) == Some("ftransform")
                        && self.stage == Stage::Vertex =>
                {
                    let mvp = self.identifier("gl_ModelViewProjectionMatrix", span);
                    let vertex = self.identifier("gl_Vertex", span);
                    match (mvp, vertex) {
                        (Some(m), Some(v)) => Some(ast::Expr::new(
                            ast::ExprData::Binary(
                                ast::BinaryOp::new(ast::BinaryOpData::Mult, span),
                                Box::new(m),
                                Box::new(v),
                            ),
                            span,
                        )),
                        _ => None,
                    }
                }
                _ => None,
            },
            _ => None,
        };
        if let Some(r) = replacement {
            *e = r;
        }
        Visit::Children
    }
}
