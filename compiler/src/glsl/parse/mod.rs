//! Reads one classic GLSL stage: preprocessing (`#define`, `#if`, `#include` relative to the
//! including file) and parsing with glsl-lang, under limits that stop include loops and macro
//! bombs before they exhaust memory.
//!
//! Consumes the stage's source (a file or inline text) and the enabled feature defines; produces
//! the glsl-lang AST, the `#version` it declared, and every file it read (registered in the
//! diagnostics' [`Sources`] so spans can be shown, and hashed into the bundle).

use std::borrow::Cow;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use glsl_lang::ast;
use glsl_lang::lexer::full::fs::PreprocessorExt;
use glsl_lang::parse::{IntoParseBuilderExt, ParseOptions};
use glsl_lang_pp::processor::ProcessorState;
use glsl_lang_pp::processor::fs::{FileSystem, Processor};
use glsl_lang_pp::processor::nodes::{Define, DefineObject, ExtensionBehavior, ExtensionName};

use crate::confine::{Root, Violation};
use crate::diag::{Code, Diagnostic, FileId, Sources, Span};
use crate::limits;

mod direct;
mod limits_pass;
mod version;

use limits_pass::{Early, has_directive, nesting_in_text, prepass};
use version::{declared_version, later_keywords, vulkan_lexing};

/// The `#version` line of a stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Version {
    pub number: u16,
    pub es: bool,
}

impl Version {
    /// GLSL 1.x's `attribute`/`varying` world (and ES 1.00).
    pub fn is_legacy(self) -> bool {
        if self.es {
            self.number < 300
        } else {
            self.number < 130
        }
    }
}

/// A parsed stage.
pub struct Parsed {
    pub unit: ast::TranslationUnit,
    pub version: Version,
    /// glsl-lang file number → our diagnostics file and the offset of its text there (inline
    /// GLSL sits inside the effect file).
    pub files: HashMap<u32, (FileId, usize)>,
    /// Every file read, in order, for the content hash.
    pub inputs: Vec<(PathBuf, String)>,
    /// Global `const int`/`const uint` values, for array sizes (`uniform Light lights[N];`).
    pub int_constants: HashMap<String, i64>,
    /// Struct name → positions of the std140 padding fields [`super::layout`] added.
    pub struct_pads: std::collections::BTreeMap<String, Vec<usize>>,
    /// See [`Parsed::vulkan_flavoured`].
    vulkan_flavoured: bool,
}

impl Parsed {
    /// Whether the stage is Vulkan GLSL (GL_KHR_vulkan_glsl) rather than OpenGL's (decided once,
    /// by [`vulkan_flavoured`], when the stage is parsed).
    pub fn vulkan_flavoured(&self) -> bool {
        self.vulkan_flavoured
    }

    /// The diagnostics span of a glsl-lang node span.
    pub fn span(&self, span: Option<lang_util::position::NodeSpan>) -> Option<Span> {
        let s = span?;
        let (file, base) = *self.files.get(&u32::from(s.source_id()))?;
        Some(Span::new(
            file,
            base + u32::from(s.start().offset) as usize..base + u32::from(s.end().offset) as usize,
        ))
    }
}

/// Where the stage's text comes from.
pub enum Input<'a> {
    File(&'a Path),
    /// Inline text, with the folder its includes are relative to, a display name, and where the
    /// text sits in another file of the sources (a string in the effect file), if it does.
    Inline {
        origin: Option<(FileId, usize)>,
        text: &'a str,
        dir: &'a Path,
        name: &'a str,
    },
}

/// Reads files for the preprocessor, remembering each, refusing oversized ones and, under a
/// root, refusing paths outside it before they are opened.
#[derive(Default, Clone)]
struct TrackedFs {
    read: Rc<RefCell<Vec<(PathBuf, String)>>>,
    root: Option<Root>,
    refused: Rc<RefCell<Option<Violation>>>,
}

impl FileSystem for TrackedFs {
    type Error = std::io::Error;

    fn canonicalize(&self, path: &Path) -> Result<PathBuf, Self::Error> {
        if let Some(root) = &self.root
            && let Err(v) = root.check(path, &path.display().to_string())
        {
            let message = v.to_string();
            *self.refused.borrow_mut() = Some(v);
            return Err(std::io::Error::other(message));
        }
        crate::files::canonicalize(path)
    }

    fn exists(&self, path: &Path) -> bool {
        crate::files::canonicalize(path).is_ok()
    }

    fn read(&self, path: &Path) -> Result<Cow<'_, str>, Self::Error> {
        let bytes = crate::confine::read_file(path, limits::MAX_SOURCE_BYTES as u64)?;
        let text = String::from_utf8(bytes)
            .map_err(|_| std::io::Error::other("the file is not valid UTF-8"))?;
        let lexed = vulkan_lexing(&text).into_owned();
        self.read.borrow_mut().push((path.to_path_buf(), text));
        Ok(Cow::Owned(lexed))
    }
}

/// Preprocesses and parses one stage (directly, where preprocessing could change nothing).
///
/// # Errors
/// A missing or unreadable file, a preprocessor error, a syntax error, or a limit exceeded; each
/// with its position where there is one.
pub fn parse(
    input: Input<'_>,
    defines: &[String],
    sources: &mut Sources,
    root: Option<&Root>,
) -> Result<Parsed, Diagnostic> {
    let mut parsed = match direct::parse(&input, defines, sources, root) {
        Some(parsed) => parsed,
        None => preprocess_and_parse(input, defines, sources, root)?,
    };
    fold_layout_constants(&mut parsed);
    parsed.vulkan_flavoured = vulkan_flavoured(parsed.version, &parsed.inputs);
    Ok(parsed)
}

/// Whether the stage is Vulkan GLSL (GL_KHR_vulkan_glsl) rather than OpenGL's: GLSL 4.50 or
/// later that uses what only Vulkan has (descriptor sets, push constants, specialization
/// constants, `gl_VertexIndex`/`gl_InstanceIndex`, separate textures and samplers, subpass
/// inputs). Its window origin is the top-left corner, as WebGPU's is; OpenGL's GLSL of any
/// version counts `gl_FragCoord.y` and `dFdy` from the bottom.
fn vulkan_flavoured(version: Version, inputs: &[(PathBuf, String)]) -> bool {
    if version.es || version.number < 450 {
        return false;
    }
    // Words only Vulkan GLSL has, and the separate texture and sampler types as declared
    // (`uniform texture2D t;`: `texture2D` alone is also a compatibility-profile function).
    const VULKAN_ONLY: &[&str] = &[
        "push_constant",
        "constant_id",
        "gl_VertexIndex",
        "gl_InstanceIndex",
        "subpassInput",
        "subpassInputMS",
    ];
    const SEPARATE: &[&str] = &[
        "texture2D",
        "texture2DArray",
        "textureCube",
        "texture3D",
        "sampler",
        "samplerShadow",
    ];
    inputs.iter().any(|(_, text)| {
        let words: Vec<&str> = text
            .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '='))
            .filter(|w| !w.is_empty())
            .collect();
        words.iter().enumerate().any(|(i, w)| {
            VULKAN_ONLY.contains(w)
                || w.starts_with("set=")
                || (*w == "set" && words.get(i + 1).is_some_and(|n| n.starts_with('=')))
                || (*w == "uniform" && words.get(i + 1).is_some_and(|n| SEPARATE.contains(n)))
        })
    })
}

/// Layout qualifiers take integer constant expressions (`layout(location = BASE + 1)`, a
/// `const int` or arithmetic) from GLSL 4.40 and ESSL 3.10, and a name given twice takes its
/// last value (4.20): each becomes its one literal, which is what the rest of effectc and naga
/// read.
fn fold_layout_constants(parsed: &mut Parsed) {
    struct Fold<'a>(&'a HashMap<String, i64>);
    impl glsl_lang::visitor::VisitorMut for Fold<'_> {
        fn visit_layout_qualifier(
            &mut self,
            l: &mut ast::LayoutQualifier,
        ) -> glsl_lang::visitor::Visit {
            for id in &mut l.ids {
                if let ast::LayoutQualifierSpecData::Identifier(_, Some(value)) = &mut **id
                    && !matches!(
                        ***value,
                        ast::ExprData::IntConst(_) | ast::ExprData::UIntConst(_)
                    )
                    && let Some(v) = const_int(value, self.0, 0)
                    && let Ok(v) = i32::try_from(v)
                {
                    let span = value.span;
                    **value = ast::Expr::new(ast::ExprData::IntConst(v), span);
                }
            }
            // Each name's last occurrence only.
            let name = |id: &ast::LayoutQualifierSpec| match &**id {
                ast::LayoutQualifierSpecData::Identifier(n, Some(_)) => Some(n.0.to_string()),
                _ => None,
            };
            let names: Vec<Option<String>> = l.ids.iter().map(name).collect();
            let mut at = 0;
            l.ids.retain(|_| {
                let keep = names[at]
                    .as_ref()
                    .is_none_or(|n| !names[at + 1..].contains(&Some(n.clone())));
                at += 1;
                keep
            });
            glsl_lang::visitor::Visit::Parent
        }
    }
    let constants = parsed.int_constants.clone();
    glsl_lang::visitor::HostMut::visit_mut(&mut parsed.unit, &mut Fold(&constants));
}

/// The full path: glsl-lang's preprocessor, then its parser.
fn preprocess_and_parse(
    input: Input<'_>,
    defines: &[String],
    sources: &mut Sources,
    root: Option<&Root>,
) -> Result<Parsed, Diagnostic> {
    let fs = TrackedFs {
        root: root.cloned(),
        ..TrackedFs::default()
    };
    let mut processor = Processor::new_with_fs(fs.clone());
    let (display, dir) = match &input {
        Input::File(p) => (
            p.display().to_string(),
            p.parent().unwrap_or(Path::new(".")),
        ),
        Input::Inline { dir, name, .. } => (name.to_string(), *dir),
    };

    // Pass 1: expand the token stream once, counting, so include loops and macro bombs are
    // refused with an error instead of running away. glsl-lang caches what it read, so the real
    // parse below costs no second read.
    let mut pass1_error: Option<Early> = None;
    let keywords: Vec<&'static str>;
    let vulkan: bool;
    let es: bool;
    {
        let file = match &input {
            Input::File(p) => processor.parse(p).map_err(|e| read_error(&display, &e))?,
            Input::Inline { text, dir, .. } => {
                if text.len() > limits::MAX_SOURCE_BYTES {
                    return Err(Diagnostic::error(
                        Code::TooLarge,
                        format!(
                            "{display}: the source is {} bytes; the limit for shader sources is {} bytes",
                            text.len(),
                            limits::MAX_SOURCE_BYTES
                        ),
                    ));
                }
                processor.parse_source(&vulkan_lexing(text), dir)
            }
        };
        // Without `#define`, `#include` or conditionals nothing can expand, so a bracket count on
        // the text does the same job as the whole expansion, at a fraction of the cost.
        let main_text = match &input {
            Input::Inline { text, .. } => Some(text.to_string()),
            Input::File(_) => fs.read.borrow().last().map(|(_, t)| t.clone()),
        };
        let version = main_text.as_deref().map(declared_version);
        keywords = match (&main_text, version) {
            (Some(text), Some(v)) => later_keywords(text, v),
            _ => Vec::new(),
        };
        // GLSL 4.40+ is what Vulkan GLSL is written in (and all naga reads): its separate
        // `texture2D`/`sampler` types are types there, not the 1.x function names.
        vulkan = version.is_some_and(|(n, es)| !es && n >= 440);
        es = version.is_some_and(|(_, es)| es);
        let simple = main_text
            .as_deref()
            .is_some_and(|t| !has_directive(t, &["define", "include", "if", "ifdef", "ifndef"]))
            && defines.is_empty();
        let found = match (&main_text, simple) {
            (Some(text), true) => nesting_in_text(text),
            _ => prepass(file.process(state(defines, &keywords, es))),
        };
        if let Some(mut e) = found {
            if let Some(v) = fs.refused.borrow().as_ref() {
                e.code = Code::Outside;
                e.message = v.to_string();
                e.note = Some(Violation::help());
            }
            pass1_error = Some(e);
        }
    }

    // Pass 2: the real parse (skipped when pass 1 refused the input).
    let file = match &input {
        Input::File(p) => processor.open(p).map_err(|e| read_error(&display, &e))?,
        Input::Inline { text, .. } => processor.open_source(&vulkan_lexing(text), dir),
    };
    let opts = ParseOptions {
        default_version: 110,
        target_vulkan: vulkan,
        ..ParseOptions::default()
    };
    let result = if pass1_error.is_some() {
        None
    } else {
        Some(
            file.with_state(state(defines, &keywords, es))
                .builder::<ast::TranslationUnit>()
                .opts(&opts)
                .parse(),
        )
    };
    // Take what is needed out of the result, ending its borrow of the processor.
    let outcome: Result<(ast::TranslationUnit, Version), Early> = match result {
        None => {
            Err(pass1_error.unwrap_or_else(|| Early::new(Code::Internal, "internal error", None)))
        }
        Some(Ok((unit, _ctx, lexer))) => {
            let version = lexer
                .into_directives()
                .directives()
                .iter()
                .find_map(|d| match d.kind() {
                    glsl_lang_pp::processor::event::DirectiveKind::Version(v) => Some(Version {
                        number: v.number,
                        es: matches!(
                            v.parsed_profile,
                            Some(glsl_lang_pp::processor::nodes::VersionProfile::Es)
                        ) || v.number == 100,
                    }),
                    _ => None,
                })
                .unwrap_or(Version {
                    number: 110,
                    es: false,
                });
            Ok((unit, version))
        }
        Some(Err(err)) => {
            let pos = err.pos();
            let start = u32::from(pos.start()) as usize;
            let end = (u32::from(pos.end()) as usize).max(start + 1);
            let message = format!("GLSL syntax error: {}", err.inner());
            Err(Early {
                code: Code::Syntax,
                message,
                at: Some((err.current_file().map(u32::from).unwrap_or(0), start, end)),
                label: "here",
                note: None,
            })
        }
    };

    // Register every file glsl-lang knows, so spans in any of them can be shown.
    let inputs = fs.read.borrow().clone();
    let mut files = HashMap::new();
    let main_text = match &input {
        Input::Inline { text, .. } => Some(text.to_string()),
        Input::File(_) => None,
    };
    for id in 0..64u32 {
        let fid = lang_util::FileId::new(id);
        use lang_util::located::FileIdResolver;
        let path = processor.resolve(fid).map(Path::to_path_buf);
        let text = match &path {
            Some(p) => inputs
                .iter()
                .find(|(q, _)| same_file(q, p))
                .map(|(_, t)| t.clone()),
            // Inline text is registered twice (pass 1 and pass 2), as blocks 0 and 1.
            None if id <= 1 => main_text.clone(),
            None => None,
        };
        let Some(text) = text else { continue };
        if let (
            None,
            Input::Inline {
                origin: Some(origin),
                ..
            },
        ) = (&path, &input)
        {
            files.insert(id, *origin);
            continue;
        }
        let name = match &path {
            Some(_) if id == 0 => display.clone(),
            Some(p) => relative_name(p, dir, &display),
            None => display.clone(),
        };
        files.insert(id, (sources.add(name, text), 0));
    }

    match outcome {
        Ok((mut unit, version)) => {
            // The later keywords were lexed as `word_` (a macro each); the user's names are
            // put back, so effect files, diagnostics and reflection speak of `layout`, not
            // `layout_`. The legalizer renames them again for naga, and records it.
            restore_keyword_names(&mut unit, &keywords);
            Ok(Parsed {
                int_constants: int_constants(&unit),
                struct_pads: Default::default(),
                vulkan_flavoured: false,
                unit,
                version,
                files,
                inputs,
            })
        }
        Err(early) => {
            let mut diag = Diagnostic::error(early.code, early.message);
            if let Some(note) = early.note {
                diag = diag.with_note(note);
            }
            let at = early.at.and_then(|(f, start, end)| {
                files
                    .get(&f)
                    .map(|(id, base)| (*id, base + start, base + end))
            });
            Err(match at {
                Some((f, start, end)) => {
                    let text = sources.text(f);
                    let len = text.len();
                    // A directive's range ends after its newline; stop the label at the line end.
                    let start = start.min(len);
                    let end = text[start..end.min(len)]
                        .find('\n')
                        .map_or(end.min(len), |nl| (start + nl).max(start + 1).min(len));
                    diag.with_primary(Some(Span::new(f, start..end)), early.label)
                }
                None => diag.with_note(format!("in {display}")),
            })
        }
    }
}

/// The global integer constants, each evaluated with the ones declared before it.
fn int_constants(unit: &ast::TranslationUnit) -> HashMap<String, i64> {
    let mut out = HashMap::new();
    for decl in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(d) = &**decl else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &**d else {
            continue;
        };
        let head = &list.head;
        let is_const = head
            .ty
            .qualifier
            .as_ref()
            .is_some_and(|q| {
                q.qualifiers.iter().any(|q| {
                    matches!(&**q, ast::TypeQualifierSpecData::Storage(s) if matches!(**s, ast::StorageQualifierData::Const))
                })
            });
        let is_int = matches!(
            *head.ty.ty.ty,
            ast::TypeSpecifierNonArrayData::Int | ast::TypeSpecifierNonArrayData::UInt
        );
        if !is_const || !is_int || head.array_specifier.is_some() {
            continue;
        }
        let declarators = head
            .name
            .iter()
            .map(|n| (n, &head.initializer))
            .chain(list.tail.iter().map(|t| (&t.ident.ident, &t.initializer)));
        for (name, init) in declarators {
            if let Some(init) = init
                && let ast::InitializerData::Simple(e) = &**init
                && let Some(v) = const_int(e, &out, 0)
            {
                out.insert(name.0.to_string(), v);
            }
        }
    }
    out
}

/// An integer constant expression's value: literals, earlier constants, arithmetic.
pub fn const_int(e: &ast::Expr, constants: &HashMap<String, i64>, depth: usize) -> Option<i64> {
    use ast::BinaryOpData as B;
    if depth > 64 {
        return None;
    }
    let sub = |e: &ast::Expr| const_int(e, constants, depth + 1);
    match &**e {
        ast::ExprData::IntConst(n) => Some(i64::from(*n)),
        ast::ExprData::UIntConst(n) => Some(i64::from(*n)),
        ast::ExprData::Variable(v) => constants.get(v.0.as_str()).copied(),
        ast::ExprData::Unary(op, a) => match **op {
            ast::UnaryOpData::Minus => sub(a)?.checked_neg(),
            ast::UnaryOpData::Add => sub(a),
            _ => None,
        },
        ast::ExprData::Binary(op, a, b) => {
            let (a, b) = (sub(a)?, sub(b)?);
            match **op {
                B::Add => a.checked_add(b),
                B::Sub => a.checked_sub(b),
                B::Mult => a.checked_mul(b),
                B::Div => a.checked_div(b),
                B::Mod => a.checked_rem(b),
                B::LShift => u32::try_from(b).ok().and_then(|b| a.checked_shl(b)),
                B::RShift => u32::try_from(b).ok().and_then(|b| a.checked_shr(b)),
                _ => None,
            }
        }
        ast::ExprData::FunCall(f, args) if args.len() == 1 => match &**f {
            ast::FunIdentifierData::TypeSpecifier(t)
                if matches!(
                    *t.ty,
                    ast::TypeSpecifierNonArrayData::Int | ast::TypeSpecifierNonArrayData::UInt
                ) =>
            {
                sub(&args[0])
            }
            _ => None,
        },
        _ => None,
    }
}

/// Renames every identifier `word_` back to `word` for the later keywords lexed so.
fn restore_keyword_names(unit: &mut ast::TranslationUnit, keywords: &[&str]) {
    struct Restore<'a>(&'a [&'a str]);
    impl glsl_lang::visitor::VisitorMut for Restore<'_> {
        fn visit_identifier(&mut self, id: &mut ast::Identifier) -> glsl_lang::visitor::Visit {
            if let Some(word) = id.0.strip_suffix('_')
                && let Some(k) = self.0.iter().find(|k| **k == word)
            {
                id.0 = (*k).into();
            }
            glsl_lang::visitor::Visit::Children
        }
        fn visit_type_name(&mut self, t: &mut ast::TypeName) -> glsl_lang::visitor::Visit {
            if let Some(word) = t.0.strip_suffix('_')
                && let Some(k) = self.0.iter().find(|k| **k == word)
            {
                t.0 = (*k).into();
            }
            glsl_lang::visitor::Visit::Children
        }
    }
    if !keywords.is_empty() {
        use glsl_lang::visitor::HostMut;
        unit.visit_mut(&mut Restore(keywords));
    }
}

/// The preprocessor's state: the feature defines, later keywords renamed, and for ESSL the
/// macros its specification predefines (`GL_ES`, and `GL_FRAGMENT_PRECISION_HIGH`, since every
/// WebGPU device has highp floats in both stages).
fn state(defines: &[String], keywords: &[&str], es: bool) -> ProcessorState {
    let mut builder = ProcessorState::builder().extension(
        ExtensionName::new("GL_GOOGLE_include_directive".into()),
        ExtensionBehavior::Enable,
    );
    let predefined: &[&str] = if es {
        &["GL_ES", "GL_FRAGMENT_PRECISION_HIGH"]
    } else {
        &[]
    };
    for p in predefined {
        builder = builder.definition(Define::object((*p).into(), DefineObject::one(), true));
    }
    for d in defines {
        builder = builder.definition(Define::object(
            d.as_str().into(),
            DefineObject::one(),
            false,
        ));
    }
    for k in keywords {
        if let Ok(body) = format!("{k}_").parse::<DefineObject>() {
            builder = builder.definition(Define::object((*k).into(), body, false));
        }
    }
    builder.finish()
}

fn same_file(a: &Path, b: &Path) -> bool {
    a == b
        || match (crate::files::canonicalize(a), crate::files::canonicalize(b)) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        }
}

fn relative_name(path: &Path, dir: &Path, main: &str) -> String {
    let main_dir = Path::new(main).parent().unwrap_or(Path::new(""));
    match path.strip_prefix(dir) {
        Ok(rel) => main_dir.join(rel).display().to_string(),
        Err(_) => path.display().to_string(),
    }
}

fn read_error(display: &str, e: &std::io::Error) -> Diagnostic {
    Diagnostic::error(Code::Unreadable, format!("cannot read `{display}`: {e}"))
}
