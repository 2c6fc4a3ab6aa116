//! The limits pass over the preprocessor's events, before glsl-lang builds a tree: nesting,
//! token counts and macro expansion sizes are bounded here, so hostile input fails fast with
//! E0012 instead of exhausting the parser.

use std::collections::HashMap;

use glsl_lang_pp::processor::event::Event;

use crate::diag::Code;
use crate::limits;

/// An error found before the AST exists: code, message and (glsl-lang file, start, end).
pub(super) struct Early {
    pub(super) code: Code,
    pub(super) message: String,
    pub(super) at: Option<(u32, usize, usize)>,
    pub(super) label: &'static str,
    pub(super) note: Option<String>,
}

impl Early {
    pub(super) fn new(
        code: Code,
        message: impl Into<String>,
        at: Option<(u32, usize, usize)>,
    ) -> Self {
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
pub(super) fn too_deep(at: Option<(u32, usize, usize)>) -> Early {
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

pub(super) fn node_at(span: lang_util::position::NodeSpan) -> Option<(u32, usize, usize)> {
    Some((
        u32::from(span.source_id()),
        u32::from(span.start().offset) as usize,
        u32::from(span.end().offset) as usize,
    ))
}

/// Pass 1 over the preprocessor's events: counts tokens, includes and bracket depth, estimates
/// every macro's expansion when it is defined (so a bomb is refused before it is expanded), and
/// finds unreadable includes and unterminated conditionals.
pub(super) fn prepass<I, E>(events: I) -> Option<Early>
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
pub(super) fn has_directive(text: &str, names: &[&str]) -> bool {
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
pub(super) fn nesting_in_text(text: &str) -> Option<Early> {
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

pub(super) fn is_operator_byte(c: u8) -> bool {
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

pub(super) fn is_operator(token: &str) -> bool {
    !token.is_empty() && token.bytes().all(is_operator_byte)
}

/// The statement-length error at an operator.
pub(super) fn too_long(at: Option<(u32, usize, usize)>) -> Early {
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
pub(super) fn macro_too_large(name: &str, at: Option<(u32, usize, usize)>, grown: bool) -> Early {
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
pub(super) type At = (u32, usize, usize);

/// A macro body as the estimate sees it.
pub(super) struct MacroBody {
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
pub(super) struct MacroSizes {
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
