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
use glsl_lang_pp::processor::event::Event;
use glsl_lang_pp::processor::fs::{FileSystem, Processor};
use glsl_lang_pp::processor::nodes::{Define, DefineObject, ExtensionBehavior, ExtensionName};

use crate::confine::{Root, Violation};
use crate::diag::{Code, Diagnostic, FileId, Sources, Span};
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
    /// glsl-lang file number → our diagnostics file and the offset of its text there (inline
    /// GLSL sits inside the effect file).
    pub files: HashMap<u32, (FileId, usize)>,
    /// Every file read, in order, for the content hash.
    pub inputs: Vec<(PathBuf, String)>,
    /// Global `const int`/`const uint` values, for array sizes (`uniform Light lights[N];`).
    pub int_constants: HashMap<String, i64>,
    /// Struct name → positions of the std140 padding fields [`super::layout`] added.
    pub struct_pads: std::collections::BTreeMap<String, Vec<usize>>,
}

impl Parsed {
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
        std::fs::canonicalize(path)
    }

    fn exists(&self, path: &Path) -> bool {
        path.exists()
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

/// Preprocesses and parses one stage.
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
        let simple = main_text
            .as_deref()
            .is_some_and(|t| !has_directive(t, &["define", "include", "if", "ifdef", "ifndef"]))
            && defines.is_empty();
        let found = match (&main_text, simple) {
            (Some(text), true) => nesting_in_text(text),
            _ => prepass(file.process(state(defines, &keywords))),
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
            file.with_state(state(defines, &keywords))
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
        Ok((unit, version)) => Ok(Parsed {
            int_constants: int_constants(&unit),
            struct_pads: Default::default(),
            unit,
            version,
            files,
            inputs,
        }),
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

/// An error found before the AST exists: code, message and (glsl-lang file, start, end).
struct Early {
    code: Code,
    message: String,
    at: Option<(u32, usize, usize)>,
    label: &'static str,
    note: Option<String>,
}

impl Early {
    fn new(code: Code, message: impl Into<String>, at: Option<(u32, usize, usize)>) -> Self {
        Early {
            code,
            message: message.into(),
            at,
            label: "here",
            note: None,
        }
    }
}

/// The nesting-limit error at a bracket.
fn too_deep(at: Option<(u32, usize, usize)>) -> Early {
    let mut e = Early::new(
        Code::Limit,
        format!(
            "limit exceeded: brackets are nested deeper than {} (MAX_NESTING)",
            limits::MAX_NESTING
        ),
        at,
    );
    e.label = "this bracket is too deep";
    e
}

fn node_at(span: lang_util::position::NodeSpan) -> Option<(u32, usize, usize)> {
    Some((
        u32::from(span.source_id()),
        u32::from(span.start().offset) as usize,
        u32::from(span.end().offset) as usize,
    ))
}

/// Pass 1 over the preprocessor's events: counts tokens, includes and bracket depth, estimates
/// every macro's expansion when it is defined (so a bomb is refused before it is expanded), and
/// finds unreadable includes and unterminated conditionals.
fn prepass<I, E>(events: I) -> Option<Early>
where
    I: Iterator<Item = Result<Event, lang_util::located::Located<E>>>,
    E: std::error::Error,
{
    use glsl_lang_pp::processor::event::DirectiveKind as D;
    let mut tokens = 0usize;
    let mut entered = 0usize;
    let mut depth = 0usize;
    let mut operators = 0usize;
    let mut last_include = None;
    let mut conditionals = Vec::new();
    let mut macros = MacroSizes::default();
    for event in events {
        match event {
            Ok(Event::Token {
                token,
                masked: false,
            }) => {
                if let Some((name, at)) = macros.refresh(limits::MAX_TOKENS as u64) {
                    return Some(macro_too_large(&name, at, true));
                }
                tokens += 1;
                match token.text() {
                    "(" | "{" | "[" => depth += 1,
                    ")" | "}" | "]" => depth = depth.saturating_sub(1),
                    _ => {}
                }
                match token.text() {
                    ";" | "{" | "}" => operators = 0,
                    t if is_operator(t) => operators += 1,
                    _ => {}
                }
                if operators > limits::MAX_STATEMENT_OPERATORS {
                    return Some(too_long(node_at(token.text_range())));
                }
                if depth > limits::MAX_NESTING {
                    return Some(too_deep(node_at(token.text_range())));
                }
                if tokens > limits::MAX_TOKENS {
                    return Some(Early::new(
                        Code::Limit,
                        format!(
                            "limit exceeded: the preprocessed source has more than {} tokens (MAX_TOKENS)",
                            limits::MAX_TOKENS
                        ),
                        node_at(token.text_range()),
                    ));
                }
            }
            Ok(Event::EnterFile { .. }) => {
                entered += 1;
                if entered > limits::MAX_INCLUDES + 1 {
                    let mut e = Early::new(
                        Code::Limit,
                        format!(
                            "limit exceeded: more than {} #include expansions (MAX_INCLUDES); this usually means an include cycle",
                            limits::MAX_INCLUDES
                        ),
                        last_include,
                    );
                    e.label = "included again here";
                    return Some(e);
                }
            }
            Ok(Event::Directive {
                directive,
                masked: false,
            }) => {
                let at = node_at(directive.text_range());
                match directive.kind() {
                    D::Include(_) => last_include = at,
                    D::If(_) | D::IfDef(_) | D::IfNDef(_) => conditionals.push(at),
                    D::EndIf(_) => {
                        conditionals.pop();
                    }
                    D::Define(define) => {
                        let body = match define.kind() {
                            glsl_lang_pp::processor::nodes::DefineKind::Object(o) => {
                                o.body().text().to_string()
                            }
                            glsl_lang_pp::processor::nodes::DefineKind::Function(f) => {
                                f.body().text().to_string()
                            }
                        };
                        if macros.define(define.name(), &body, at) > limits::MAX_TOKENS as u64 {
                            return Some(macro_too_large(define.name(), at, false));
                        }
                    }
                    D::Undef(u) => macros.undefine(u.ident.as_str()),
                    _ => {}
                }
            }
            Ok(Event::Directive {
                directive,
                masked: true,
            }) => {
                // Conditionals nest inside masked regions too.
                match directive.kind() {
                    D::If(_) | D::IfDef(_) | D::IfNDef(_) => {
                        conditionals.push(node_at(directive.text_range()))
                    }
                    D::EndIf(_) => {
                        conditionals.pop();
                    }
                    _ => {}
                }
            }
            Err(e) => {
                let pos = e.pos();
                let file = e.current_file().map(u32::from).unwrap_or(0);
                let mut early = Early::new(
                    Code::Unreadable,
                    format!("cannot read an included file: {}", e.inner()),
                    Some((
                        file,
                        u32::from(pos.start()) as usize,
                        u32::from(pos.end()) as usize,
                    )),
                );
                early.label = "included here";
                return Some(early);
            }
            _ => {}
        }
    }
    if let Some(open) = conditionals.pop() {
        let mut e = Early::new(
            Code::Syntax,
            "unterminated conditional: this `#if` has no `#endif`",
            open,
        );
        e.label = "opened here";
        return Some(e);
    }
    None
}

/// Whether a line of the text is one of these preprocessor directives.
fn has_directive(text: &str, names: &[&str]) -> bool {
    text.lines().any(|line| {
        line.trim_start()
            .strip_prefix('#')
            .map(|rest| {
                let word: String = rest
                    .trim_start()
                    .chars()
                    .take_while(|c| c.is_ascii_alphabetic())
                    .collect();
                names.contains(&word.as_str())
            })
            .unwrap_or(false)
    })
}

/// The bracket-nesting limit checked on raw text (comments skipped), for sources with no macros.
fn nesting_in_text(text: &str) -> Option<Early> {
    let bytes = text.as_bytes();
    let (mut i, mut depth, mut operators) = (0usize, 0usize, 0usize);
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i + 1 < bytes.len() && !(bytes[i] == b'*' && bytes[i + 1] == b'/') {
                    i += 1;
                }
                i += 1;
            }
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > limits::MAX_NESTING {
                    return Some(too_deep(Some((0, i, i + 1))));
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        // A comment that runs to the end of the text leaves `i` at (or past) the end; the
        // fuzzer found the index out of bounds this check prevents.
        let Some(&c) = bytes.get(i) else { break };
        match c {
            b';' | b'{' | b'}' => operators = 0,
            // `a += b`, `a <= b` count twice: the limit is generous enough for that.
            c if is_operator_byte(c) => {
                operators += 1;
                if operators > limits::MAX_STATEMENT_OPERATORS {
                    return Some(too_long(Some((0, i, i + 1))));
                }
            }
            _ => {}
        }
        i += 1;
    }
    None
}

fn is_operator_byte(c: u8) -> bool {
    matches!(
        c,
        b'+' | b'-'
            | b'*'
            | b'/'
            | b'%'
            | b'<'
            | b'>'
            | b'&'
            | b'|'
            | b'^'
            | b'='
            | b'?'
            | b'!'
            | b'~'
    )
}

fn is_operator(token: &str) -> bool {
    !token.is_empty() && token.bytes().all(is_operator_byte)
}

/// The statement-length error at an operator.
fn too_long(at: Option<(u32, usize, usize)>) -> Early {
    let mut e = Early::new(
        Code::Limit,
        format!(
            "limit exceeded: more than {} operators in one statement (MAX_STATEMENT_OPERATORS)",
            limits::MAX_STATEMENT_OPERATORS
        ),
        at,
    );
    e.label = "one operator too many";
    e
}

/// The error for a macro whose estimated expansion is over MAX_TOKENS.
fn macro_too_large(name: &str, at: Option<(u32, usize, usize)>, grown: bool) -> Early {
    let mut e = Early::new(
        Code::Limit,
        format!(
            "limit exceeded: the macro `{name}` expands to more than {} tokens (MAX_TOKENS)",
            limits::MAX_TOKENS
        ),
        at,
    );
    e.label = "a macro that expands without bound";
    if grown {
        e.note = Some("it grew with the macros defined after it".into());
    }
    e
}

/// Where an early error is: (glsl-lang file, start, end).
type At = (u32, usize, usize);

/// A macro body as the estimate sees it.
struct MacroBody {
    /// The identifiers in it, each counted by its own estimate if it is a macro.
    words: Vec<String>,
    /// Its other tokens.
    others: u64,
    at: Option<At>,
    /// When it was defined (the count of definitions before it), to report the first macro
    /// that is too large and to recompute in a fixed order.
    seq: u64,
}

/// Estimates of what each macro expands to, so a macro bomb is refused before it is expanded.
///
/// The preprocessor expands a macro where it is used, with the definitions current there, so
/// a macro defined before the macros it names grows when they are defined. Such a definition
/// marks the estimates stale, and they are recomputed before the next text that could use
/// them. An estimate only refuses early: the token count (MAX_TOKENS) is the bound.
#[derive(Default)]
struct MacroSizes {
    bodies: HashMap<String, MacroBody>,
    /// Definitions seen.
    defined: u64,
    sizes: HashMap<String, u64>,
    /// Identifiers some body names.
    named: std::collections::HashSet<String>,
    stale: bool,
    /// Steps spent recomputing; past [`MacroSizes::BUDGET`] the estimates stop.
    work: u64,
}

impl MacroSizes {
    const BUDGET: u64 = 20_000_000;

    /// Records a definition; its estimate with the definitions current now.
    fn define(&mut self, name: &str, body: &str, at: Option<(u32, usize, usize)>) -> u64 {
        let mut words = Vec::new();
        let mut others = 0u64;
        let mut word = String::new();
        for c in body.chars().chain(std::iter::once(' ')) {
            if c.is_alphanumeric() || c == '_' {
                word.push(c);
            } else {
                if !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                }
                if !c.is_whitespace() {
                    others += 1;
                }
            }
        }
        if self.named.contains(name) {
            self.stale = true;
        }
        self.named.extend(words.iter().cloned());
        let estimate = words.iter().fold(others, |total, w| {
            total.saturating_add(self.sizes.get(w).copied().unwrap_or(1))
        });
        let seq = self.defined;
        self.defined += 1;
        self.bodies.insert(
            name.to_string(),
            MacroBody {
                words,
                others,
                at,
                seq,
            },
        );
        self.sizes.insert(name.to_string(), estimate.max(1));
        estimate.max(1)
    }

    fn undefine(&mut self, name: &str) {
        self.bodies.remove(name);
        self.sizes.remove(name);
        if self.named.contains(name) {
            self.stale = true;
        }
    }

    /// Before text: recomputes stale estimates; the first macro (by definition) now over
    /// `limit`, with its size and where it is defined.
    fn refresh(&mut self, limit: u64) -> Option<(String, Option<At>)> {
        if !self.stale || self.work > Self::BUDGET {
            return None;
        }
        self.stale = false;
        // In definition order: with cycles the estimates depend on the order, and the output
        // must not depend on a hash map's.
        let mut order: Vec<(u64, &str)> = self
            .bodies
            .iter()
            .map(|(n, b)| (b.seq, n.as_str()))
            .collect();
        order.sort_unstable();
        let mut sizes: HashMap<String, u64> = HashMap::new();
        let mut work = 0;
        for (_, name) in &order {
            work += self.visit(name, &mut sizes);
        }
        let first = order
            .iter()
            .find(|(_, n)| sizes.get(*n).is_some_and(|s| *s > limit))
            .map(|(_, n)| (n.to_string(), self.bodies.get(*n).and_then(|b| b.at)));
        self.work += work;
        self.sizes = sizes;
        first
    }

    /// The expansion of `root` and of every macro it names, depth first without recursion; a
    /// macro met inside its own expansion is not expanded again, as the preprocessor does.
    fn visit(&self, root: &str, sizes: &mut HashMap<String, u64>) -> u64 {
        let Some((key, body)) = self.bodies.get_key_value(root) else {
            return 0;
        };
        if sizes.contains_key(root) {
            return 0;
        }
        let mut work = 0u64;
        let mut stack: Vec<(&str, usize, u64)> = vec![(key.as_str(), 0, body.others)];
        let mut active = std::collections::HashSet::from([key.as_str()]);
        while let Some(frame) = stack.last_mut() {
            let (name, next, total) = (frame.0, frame.1, frame.2);
            let words = self
                .bodies
                .get(name)
                .map_or(&[][..], |b| b.words.as_slice());
            let Some(w) = words.get(next) else {
                stack.pop();
                active.remove(name);
                let size = total.max(1);
                sizes.insert(name.to_string(), size);
                if let Some(parent) = stack.last_mut() {
                    parent.2 = parent.2.saturating_add(size);
                }
                continue;
            };
            frame.1 += 1;
            work += 1;
            if let Some(size) = sizes.get(w) {
                frame.2 = frame.2.saturating_add(*size);
            } else if let Some((k, b)) = self.bodies.get_key_value(w)
                && !active.contains(k.as_str())
            {
                active.insert(k.as_str());
                stack.push((k.as_str(), 0, b.others));
            } else {
                frame.2 = frame.2.saturating_add(1);
            }
        }
        work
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

fn state(defines: &[String], keywords: &[&str]) -> ProcessorState {
    let mut builder = ProcessorState::builder().extension(
        ExtensionName::new("GL_GOOGLE_include_directive".into()),
        ExtensionBehavior::Enable,
    );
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

/// The text glsl-lang lexes: `#version 440`/`450` read as `460`, the first version whose
/// Vulkan types (`texture2D`, `sampler`) glsl-lang-pp 0.8 recognises, which Vulkan GLSL
/// tutorials write in 4.50. Same length, so every position stays where the user wrote it.
fn vulkan_lexing(text: &str) -> Cow<'_, str> {
    let (number, es) = declared_version(text);
    if es || !(440..460).contains(&number) {
        return Cow::Borrowed(text);
    }
    let digits = number.to_string();
    let Some(directive) = text.find("version") else {
        return Cow::Borrowed(text);
    };
    match text[directive..].find(&digits) {
        Some(at) => {
            let at = directive + at;
            Cow::Owned(format!("{}460{}", &text[..at], &text[at + digits.len()..]))
        }
        None => Cow::Borrowed(text),
    }
}

/// The `#version` a source declares (number, ES), before it is preprocessed; 1.10 without one.
fn declared_version(text: &str) -> (u32, bool) {
    text.lines()
        .find_map(|l| {
            let l = l
                .trim_start()
                .strip_prefix('#')?
                .trim_start()
                .strip_prefix("version")?;
            let mut words = l.split_whitespace();
            let number: u32 = words.next()?.parse().ok()?;
            let es = number == 100 || words.next() == Some("es");
            Some((number, es))
        })
        .unwrap_or((110, false))
}

/// A word glsl-lang 0.8 always reads as a keyword that earlier GLSL versions leave to the user
/// (`vec4 sample(vec2 uv)` in a 1.50 shader).
struct LaterKeyword {
    word: &'static str,
    /// The first desktop and ES version that reserves it (`u32::MAX`: none does).
    desktop: u32,
    es: u32,
    /// A qualifier or type of GLSL 1.20–1.40 (ES 3.00) that a shader of an earlier version may
    /// still use as one through an extension (`GL_ARB_explicit_attrib_location`,
    /// `GL_EXT_gpu_shader4`): an identifier only where `used_as_qualifier` says it is not used so.
    qualifier: bool,
}

const LATER_KEYWORDS: &[LaterKeyword] = &[
    LaterKeyword {
        word: "sample",
        desktop: 400,
        es: 320,
        qualifier: false,
    },
    LaterKeyword {
        word: "patch",
        desktop: 400,
        es: 320,
        qualifier: false,
    },
    LaterKeyword {
        word: "subroutine",
        desktop: 400,
        es: u32::MAX,
        qualifier: false,
    },
    LaterKeyword {
        word: "precise",
        desktop: 400,
        es: 320,
        qualifier: false,
    },
    LaterKeyword {
        word: "coherent",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "restrict",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "readonly",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "writeonly",
        desktop: 420,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "buffer",
        desktop: 430,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "shared",
        desktop: 430,
        es: 310,
        qualifier: false,
    },
    LaterKeyword {
        word: "resource",
        desktop: u32::MAX,
        es: u32::MAX,
        qualifier: false,
    },
    LaterKeyword {
        word: "centroid",
        desktop: 120,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "smooth",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "flat",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "noperspective",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "layout",
        desktop: 140,
        es: 300,
        qualifier: true,
    },
    LaterKeyword {
        word: "uint",
        desktop: 130,
        es: 300,
        qualifier: true,
    },
];

/// Whether `word` is written as a qualifier or type somewhere in the text (`layout(…)`,
/// `flat in`, `uint n`, through an extension), so that it must stay a keyword even in a version
/// that does not reserve it. An identifier is never followed by another word or by `(` for
/// `layout`.
fn used_as_qualifier(text: &str, word: &str) -> bool {
    let code = without_comments(text);
    let mut rest = code.as_str();
    while let Some(at) = rest.find(word) {
        let before = rest[..at].chars().next_back();
        let after = &rest[at + word.len()..];
        rest = after;
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_')
            || after
                .chars()
                .next()
                .is_some_and(|c| c.is_alphanumeric() || c == '_')
        {
            continue;
        }
        let next = after.trim_start();
        let starts_word = next
            .chars()
            .next()
            .is_some_and(|c| c.is_alphabetic() || c == '_');
        if starts_word || (word == "layout" && next.starts_with('(')) {
            return true;
        }
    }
    false
}

/// The text with its comments blanked out (each comment becomes one space).
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find('/') {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        if let Some(line) = tail.strip_prefix("//") {
            out.push(' ');
            rest = line.find('\n').map_or("", |n| &line[n..]);
        } else if let Some(block) = tail.strip_prefix("/*") {
            out.push(' ');
            rest = block.find("*/").map_or("", |n| &block[n + 2..]);
        } else {
            out.push('/');
            rest = &tail[1..];
        }
    }
    out.push_str(rest);
    out
}

/// The later keywords that the shader's `#version` leaves as identifiers; each is read as
/// `NAME_` (a macro given to the preprocessor, so spans stay on the user's text).
fn later_keywords(text: &str, (number, es): (u32, bool)) -> Vec<&'static str> {
    LATER_KEYWORDS
        .iter()
        .filter(|k| number < if es { k.es } else { k.desktop })
        .filter(|k| !k.qualifier || !used_as_qualifier(text, k.word))
        .map(|k| k.word)
        // A macro for each costs the preprocessor; only words the text (or an include) may use.
        .filter(|word| text.contains(*word) || text.contains("include"))
        .collect()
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
    Diagnostic::error(Code::Unreadable, format!("cannot read `{display}`: {e}"))
}
