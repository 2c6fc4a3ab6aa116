//! Diagnostics: what every stage of the compiler reports, and the one place they are rendered.
//!
//! Every stage produces [`Diagnostic`]s whose labels are byte ranges into a file held by a
//! [`Sources`] table (the effect file, each GLSL file and include, the legalized GLSL handed to
//! naga). Rendering goes through codespan-reporting, so messages read like rustc's:
//! `error[E0101]: ...`, `--> file:line:col`, the excerpt, labels and notes. The same diagnostics
//! can be written as JSON for editors.

use std::fmt::Write as _;
use std::ops::Range;

use codespan_reporting::diagnostic as cs;
use codespan_reporting::files::SimpleFiles;
use codespan_reporting::term;

mod code;
pub use code::{Class, Code};

/// Index of a file in [`Sources`].
pub type FileId = usize;

/// How bad a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Warning,
    Error,
}

/// A byte range in one file of [`Sources`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Span {
    pub file: FileId,
    pub range: Range<usize>,
}

impl Span {
    pub fn new(file: FileId, range: Range<usize>) -> Self {
        Span { file, range }
    }
}

/// A label under a source excerpt.
#[derive(Clone, Debug)]
pub struct Label {
    pub span: Span,
    pub message: String,
    pub primary: bool,
}

/// One message of the compiler, with a stable code (see the README's diagnostics list).
#[derive(Clone, Debug)]
pub struct Diagnostic {
    pub severity: Severity,
    pub code: Code,
    pub message: String,
    pub labels: Vec<Label>,
    pub notes: Vec<String>,
}

impl Diagnostic {
    pub fn error(code: Code, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            labels: Vec::new(),
            notes: Vec::new(),
        }
    }

    pub fn warning(code: Code, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(code, message)
        }
    }

    /// Adds the primary label; a `None` span (a construct with no source position) adds nothing.
    pub fn with_primary(mut self, span: Option<Span>, message: impl Into<String>) -> Self {
        if let Some(span) = span {
            self.labels.push(Label {
                span,
                message: message.into(),
                primary: true,
            });
        }
        self
    }

    pub fn with_secondary(mut self, span: Option<Span>, message: impl Into<String>) -> Self {
        if let Some(span) = span {
            self.labels.push(Label {
                span,
                message: message.into(),
                primary: false,
            });
        }
        self
    }

    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// The files diagnostics point into, by [`FileId`].
#[derive(Default, Clone, Debug)]
pub struct Sources {
    files: Vec<(String, String)>,
}

impl Sources {
    pub fn new() -> Self {
        Sources::default()
    }

    /// Adds a file (its display name and text) and returns its id. Adding the same name and text
    /// twice returns the first id.
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) -> FileId {
        let name = name.into();
        let text = text.into();
        if let Some(id) = self
            .files
            .iter()
            .position(|(n, t)| *n == name && *t == text)
        {
            return id;
        }
        self.files.push((name, text));
        self.files.len() - 1
    }

    /// Every file's display name, in the order they were added (for a stage file or an
    /// include, its path).
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.iter().map(|(n, _)| n.as_str())
    }

    pub fn name(&self, id: FileId) -> &str {
        self.files.get(id).map_or("<unknown>", |(n, _)| n.as_str())
    }

    pub fn text(&self, id: FileId) -> &str {
        self.files.get(id).map_or("", |(_, t)| t.as_str())
    }

    /// 1-based line and column of a byte offset.
    pub fn line_col(&self, id: FileId, offset: usize) -> (usize, usize) {
        let text = self.text(id);
        let offset = clamp_to_boundary(text, offset);
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let col = before.rfind('\n').map_or(before.chars().count(), |nl| {
            before[nl + 1..].chars().count()
        }) + 1;
        (line, col)
    }

    /// Renders diagnostics as rustc does; `color` adds ANSI colour.
    pub fn render(&self, diagnostics: &[Diagnostic], color: bool) -> String {
        let mut files = SimpleFiles::new();
        for (name, text) in &self.files {
            files.add(name.as_str(), text.as_str());
        }
        let config = term::Config::default();
        let mut out = String::new();
        for d in diagnostics {
            let cs_diag = self.to_codespan(d);
            if color {
                let mut buffer = term::termcolor::Buffer::ansi();
                if term::emit_to_write_style(&mut buffer, &config, &files, &cs_diag).is_ok() {
                    out.push_str(&String::from_utf8_lossy(buffer.as_slice()));
                    continue;
                }
            } else if term::emit_to_string(&mut out, &config, &files, &cs_diag).is_ok() {
                continue;
            }
            // A label outside its file cannot be excerpted: fall back to a plain line.
            let _ = writeln!(
                out,
                "{}[{}]: {}",
                severity_word(d.severity),
                d.code,
                d.message
            );
        }
        out
    }

    /// One JSON object per diagnostic (file, line, column of each label), for editors.
    pub fn to_json(&self, diagnostics: &[Diagnostic]) -> serde_json::Value {
        let items: Vec<serde_json::Value> = diagnostics
            .iter()
            .map(|d| {
                let labels: Vec<serde_json::Value> = d
                    .labels
                    .iter()
                    .map(|l| {
                        let (line, column) = self.line_col(l.span.file, l.span.range.start);
                        let (end_line, end_column) = self.line_col(l.span.file, l.span.range.end);
                        serde_json::json!({
                            "file": self.name(l.span.file),
                            "line": line,
                            "column": column,
                            "end_line": end_line,
                            "end_column": end_column,
                            "byte_start": l.span.range.start,
                            "byte_end": l.span.range.end,
                            "primary": l.primary,
                            "message": l.message,
                        })
                    })
                    .collect();
                serde_json::json!({
                    "severity": d.severity,
                    "code": d.code,
                    "message": d.message,
                    "labels": labels,
                    "notes": d.notes,
                    "rendered": self.render(std::slice::from_ref(d), false),
                })
            })
            .collect();
        serde_json::Value::Array(items)
    }

    fn to_codespan(&self, d: &Diagnostic) -> cs::Diagnostic<usize> {
        let severity = match d.severity {
            Severity::Error => cs::Severity::Error,
            Severity::Warning => cs::Severity::Warning,
        };
        let labels = d
            .labels
            .iter()
            .map(|l| {
                let text = self.text(l.span.file);
                let start = clamp_to_boundary(text, l.span.range.start);
                let end = clamp_to_boundary(text, l.span.range.end.max(start));
                let style = if l.primary {
                    cs::LabelStyle::Primary
                } else {
                    cs::LabelStyle::Secondary
                };
                cs::Label::new(style, l.span.file, start..end).with_message(l.message.clone())
            })
            .collect();
        cs::Diagnostic::new(severity)
            .with_code(d.code.as_str())
            .with_message(d.message.clone())
            .with_labels(labels)
            .with_notes(d.notes.clone())
    }
}

fn severity_word(s: Severity) -> &'static str {
    match s {
        Severity::Error => "error",
        Severity::Warning => "warning",
    }
}

fn clamp_to_boundary(text: &str, offset: usize) -> usize {
    let mut o = offset.min(text.len());
    while o > 0 && !text.is_char_boundary(o) {
        o -= 1;
    }
    o
}
