//! Reads one classic GLSL stage: preprocessing (`#define`, `#if`, `#include` relative to the
//! including file) and parsing with glsl-lang, under limits that stop include loops and macro
//! bombs before they exhaust memory.
//!
//! Consumes the stage's source (a file or inline text) and the enabled feature defines; produces
//! the glsl-lang AST, the `#version` it declared, and every file it read (registered in the
//! diagnostics' [`Sources`] so spans can be shown, and hashed into the bundle).

use std::borrow::Cow;
use std::cell::RefCell;
use std::rc::Rc;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glsl_lang::ast;
use glsl_lang::lexer::full::fs::PreprocessorExt;
use glsl_lang::parse::{IntoParseBuilderExt, ParseOptions};
use glsl_lang_pp::processor::ProcessorState;
use glsl_lang_pp::processor::event::Event;
use glsl_lang_pp::processor::fs::{FileSystem, Processor};
use glsl_lang_pp::processor::nodes::{Define, DefineObject, ExtensionBehavior, ExtensionName};

use crate::diag::{Diagnostic, FileId, Sources, Span};
use crate::limits;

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
    /// glsl-lang file number → our diagnostics file.
    pub files: HashMap<u32, FileId>,
    /// Every file read, in order, for the content hash.
    pub inputs: Vec<(PathBuf, String)>,
}

impl Parsed {
    /// The diagnostics span of a glsl-lang node span.
    pub fn span(&self, span: Option<lang_util::position::NodeSpan>) -> Option<Span> {
        let s = span?;
        let file = *self.files.get(&u32::from(s.source_id()))?;
        Some(Span::new(
            file,
            u32::from(s.start().offset) as usize..u32::from(s.end().offset) as usize,
        ))
    }
}

/// Where the stage's text comes from.
pub enum Input<'a> {
    File(&'a Path),
    /// Inline text, with the folder its includes are relative to and a display name.
    Inline {
        text: &'a str,
        dir: &'a Path,
        name: &'a str,
    },
}

/// Reads files for the preprocessor, remembering each and refusing oversized ones.
#[derive(Default, Clone)]
struct TrackedFs {
    read: Rc<RefCell<Vec<(PathBuf, String)>>>,
}

impl FileSystem for TrackedFs {
    type Error = std::io::Error;

    fn canonicalize(&self, path: &Path) -> Result<PathBuf, Self::Error> {
        std::fs::canonicalize(path)
    }

    fn exists(&self, path: &Path) -> bool {
        path.exists()
    }

    fn read(&self, path: &Path) -> Result<Cow<'_, str>, Self::Error> {
        let meta = std::fs::metadata(path)?;
        if meta.len() > limits::MAX_SOURCE_BYTES as u64 {
            return Err(std::io::Error::other(format!(
                "the file is {} bytes; the limit for shader sources is {} bytes",
                meta.len(),
                limits::MAX_SOURCE_BYTES
            )));
        }
        let bytes = std::fs::read(path)?;
        let text = String::from_utf8(bytes)
            .map_err(|_| std::io::Error::other("the file is not valid UTF-8"))?;
        self.read.borrow_mut().push((path.to_path_buf(), text.clone()));
        Ok(Cow::Owned(text))
    }
}

/// Preprocesses and parses one stage.
///
/// # Errors
/// A missing or unreadable file, a preprocessor error, a syntax error, or a limit exceeded; each
/// with its position where there is one.
pub fn parse(
    input: Input<'_>,
    defines: &[String],
    sources: &mut Sources,
) -> Result<Parsed, Diagnostic> {
    let fs = TrackedFs::default();
    let mut processor = Processor::new_with_fs(fs.clone());
    let (display, dir) = match &input {
        Input::File(p) => (p.display().to_string(), p.parent().unwrap_or(Path::new("."))),
        Input::Inline { dir, name, .. } => (name.to_string(), *dir),
    };

    // Pass 1: expand the token stream once, counting, so include loops and macro bombs are
    // refused with an error instead of running away. glsl-lang caches what it read, so the real
    // parse below costs no second read.
    {
        let file = match &input {
            Input::File(p) => processor.parse(p).map_err(|e| read_error(&display, &e))?,
            Input::Inline { text, dir, .. } => {
                if text.len() > limits::MAX_SOURCE_BYTES {
                    return Err(Diagnostic::error(
                        "E0011",
                        format!(
                            "{display}: the source is {} bytes; the limit for shader sources is {} bytes",
                            text.len(),
                            limits::MAX_SOURCE_BYTES
                        ),
                    ));
                }
                processor.parse_source(text, dir)
            }
        };
        let mut tokens = 0usize;
        let mut entered = 0usize;
        let mut depth = 0usize;
        for event in file.process(state(defines)) {
            match event {
                Ok(Event::Token { token, masked: false }) => {
                    tokens += 1;
                    match token.text() {
                        "(" | "{" | "[" => depth += 1,
                        ")" | "}" | "]" => depth = depth.saturating_sub(1),
                        _ => {}
                    }
                    if depth > limits::MAX_NESTING {
                        return Err(limit_error(
                            &display,
                            format!("brackets are nested deeper than {}", limits::MAX_NESTING),
                        ));
                    }
                    if tokens > limits::MAX_TOKENS {
                        return Err(limit_error(
                            &display,
                            format!(
                                "the preprocessed source has more than {} tokens (a macro expanding without bound?)",
                                limits::MAX_TOKENS
                            ),
                        ));
                    }
                }
                Ok(Event::EnterFile { .. }) => {
                    entered += 1;
                    if entered > limits::MAX_INCLUDES + 1 {
                        return Err(limit_error(
                            &display,
                            format!(
                                "more than {} #include expansions (an include cycle?)",
                                limits::MAX_INCLUDES
                            ),
                        ));
                    }
                }
                _ => {}
            }
        }
    }

    // Pass 2: the real parse.
    let file = match &input {
        Input::File(p) => processor.open(p).map_err(|e| read_error(&display, &e))?,
        Input::Inline { text, .. } => processor.open_source(text, dir),
    };
    let opts = ParseOptions {
        default_version: 110,
        ..ParseOptions::default()
    };
    let result = file
        .with_state(state(defines))
        .builder::<ast::TranslationUnit>()
        .opts(&opts)
        .parse();
    // Take what is needed out of the result, ending its borrow of the processor.
    let outcome: Result<(ast::TranslationUnit, Version), (Option<u32>, usize, usize, String)> =
        match result {
            Ok((unit, _ctx, lexer)) => {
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
            Err(err) => {
                let pos = err.pos();
                let start = u32::from(pos.start()) as usize;
                let end = (u32::from(pos.end()) as usize).max(start + 1);
                let message = match err.inner() {
                    lang_util::error::ParseErrorKind::LexicalError {
                        error: glsl_lang::lexer::full::LexicalError::Io(io),
                    } => format!("cannot read an included file: {}", io.inner()),
                    other => other.to_string(),
                };
                Err((err.current_file().map(u32::from), start, end, message))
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
            None if id == 0 => main_text.clone(),
            None => None,
        };
        let Some(text) = text else { continue };
        let name = match &path {
            Some(p) if id == 0 => {
                let _ = p;
                display.clone()
            }
            Some(p) => relative_name(p, dir, &display),
            None => display.clone(),
        };
        files.insert(id, sources.add(name, text));
    }

    match outcome {
        Ok((unit, version)) => Ok(Parsed {
            unit,
            version,
            files,
            inputs,
        }),
        Err((file, start, end, message)) => {
            let file = file.and_then(|f| files.get(&f).copied());
            let diag = Diagnostic::error("E0010", format!("GLSL syntax error: {message}"));
            Err(match file {
                Some(f) => {
                    let len = sources.text(f).len();
                    diag.with_primary(Some(Span::new(f, start.min(len)..end.min(len))), "here")
                }
                None => diag.with_note(format!("in {display}")),
            })
        }
    }
}

fn state(defines: &[String]) -> ProcessorState {
    let mut builder = ProcessorState::builder().extension(
        ExtensionName::new("GL_GOOGLE_include_directive".into()),
        ExtensionBehavior::Enable,
    );
    for d in defines {
        builder = builder.definition(Define::object(d.as_str().into(), DefineObject::one(), false));
    }
    builder.finish()
}

fn same_file(a: &Path, b: &Path) -> bool {
    a == b
        || match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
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
    Diagnostic::error("E0002", format!("cannot read `{display}`: {e}"))
}

fn limit_error(display: &str, what: String) -> Diagnostic {
    Diagnostic::error("E0012", format!("{display}: limit exceeded: {what}"))
}

impl super::show::SpanMap for Parsed {
    fn span(&self, s: Option<lang_util::position::NodeSpan>) -> Option<Span> {
        Parsed::span(self, s)
    }
}
