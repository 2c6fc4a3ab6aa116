//! Writes legalized GLSL text for naga, remembering for every output line which original source
//! span it came from, so naga's errors can be shown at the user's line.
//!
//! Consumes [`Item`]s (generated declarations as text, rewritten AST declarations and function
//! definitions); produces the text and a line → span table. Statements inside functions are
//! written one per line; glsl-lang's transpiler writes the leaves.

use glsl_lang::ast;
use glsl_lang::transpiler::glsl as tg;

use super::parse::Parsed;
use crate::diag::Span;

/// One top-level piece of the legalized stage.
pub enum Item {
    /// Generated text (a binding, the uniform block, a flattened varying), and where it came from.
    Text(String, Option<Span>),
    /// A declaration or function definition carried over (rewritten) from the source.
    Decl(Box<ast::ExternalDeclaration>),
}

/// Legalized GLSL and, per line (0-based), the source span it came from.
pub struct Printed {
    pub text: String,
    pub lines: Vec<Option<Span>>,
}

impl Printed {
    /// The original span of the line holding a byte offset of the legalized text.
    pub fn origin(&self, offset: usize) -> Option<Span> {
        let line = self
            .text
            .get(..offset.min(self.text.len()))?
            .matches('\n')
            .count();
        self.lines.get(line).cloned().flatten()
    }
}

/// Maps glsl-lang spans to diagnostics spans.
pub trait SpanMap {
    fn span(&self, s: Option<lang_util::position::NodeSpan>) -> Option<Span>;
}

impl SpanMap for Parsed {
    fn span(&self, s: Option<lang_util::position::NodeSpan>) -> Option<Span> {
        Parsed::span(self, s)
    }
}

pub fn print(items: &[Item], header: &str, map: &dyn SpanMap) -> Printed {
    let mut p = Printer {
        out: String::new(),
        lines: Vec::new(),
        map,
    };
    p.emit(header, None);
    for item in items {
        match item {
            Item::Text(t, span) => p.emit(t, span.clone()),
            Item::Decl(d) => p.decl(d),
        }
    }
    Printed {
        text: p.out,
        lines: p.lines,
    }
}

struct Printer<'a> {
    out: String,
    lines: Vec<Option<Span>>,
    map: &'a dyn SpanMap,
}

impl Printer<'_> {
    /// Appends text (ending in a newline), attributing each of its lines to `span`.
    fn emit(&mut self, text: &str, span: Option<Span>) {
        for line in text.lines() {
            self.out.push_str(line);
            self.out.push('\n');
            self.lines.push(span.clone());
        }
    }

    fn decl(&mut self, d: &ast::ExternalDeclaration) {
        let span = self.map.span(d.span);
        match &**d {
            ast::ExternalDeclarationData::FunctionDefinition(f) => {
                let mut head = String::new();
                let _ = tg::show_function_prototype(&mut head, &f.prototype, &mut state());
                self.emit(
                    &format!("{} {{", head.trim()),
                    self.map.span(f.prototype.span),
                );
                for s in &f.statement.statement_list {
                    self.statement(s, 1);
                }
                self.emit("}", span);
            }
            ast::ExternalDeclarationData::Declaration(decl) => {
                let mut text = String::new();
                let _ = tg::show_declaration(&mut text, decl, &mut state());
                self.emit(text.trim(), span);
            }
            ast::ExternalDeclarationData::Preprocessor(_) => {}
        }
    }

    fn statement(&mut self, s: &ast::Statement, depth: usize) {
        let indent = "    ".repeat(depth);
        let span = self.map.span(s.span);
        match &**s {
            ast::StatementData::Compound(c) => {
                self.emit(&format!("{indent}{{"), span.clone());
                for s in &c.statement_list {
                    self.statement(s, depth + 1);
                }
                self.emit(&format!("{indent}}}"), span);
            }
            ast::StatementData::Selection(sel) => {
                let cond = expr(&sel.cond);
                self.emit(&format!("{indent}if ({cond})"), span.clone());
                match &*sel.rest {
                    ast::SelectionRestStatementData::Statement(then) => {
                        self.block(then, depth);
                    }
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.block(then, depth);
                        self.emit(&format!("{indent}else"), span);
                        self.block(otherwise, depth);
                    }
                }
            }
            ast::StatementData::Iteration(it) => match &**it {
                ast::IterationStatementData::While(cond, body) => {
                    let mut c = String::new();
                    let _ = tg::show_condition(&mut c, cond, &mut state());
                    self.emit(&format!("{indent}while ({})", c.trim()), span);
                    self.block(body, depth);
                }
                ast::IterationStatementData::DoWhile(body, cond) => {
                    self.emit(&format!("{indent}do"), span.clone());
                    self.block(body, depth);
                    self.emit(&format!("{indent}while ({});", expr(cond)), span);
                }
                ast::IterationStatementData::For(init, rest, body) => {
                    let mut i = String::new();
                    let _ = tg::show_for_init_statement(&mut i, init, &mut state());
                    let mut r = String::new();
                    let _ = tg::show_for_rest_statement(&mut r, rest, &mut state());
                    let i = i.trim();
                    let i = if i.ends_with(';') {
                        i.to_string()
                    } else {
                        format!("{i};")
                    };
                    self.emit(&format!("{indent}for ({i} {})", r.trim()), span);
                    self.block(body, depth);
                }
            },
            _ => {
                let mut text = String::new();
                let _ = tg::show_statement(&mut text, s, &mut state());
                for line in text.trim().lines() {
                    self.emit(&format!("{indent}{line}"), span.clone());
                }
            }
        }
    }

    /// A statement under `if`/`for`/`while`, always braced so the line map stays exact.
    fn block(&mut self, s: &ast::Statement, depth: usize) {
        match &**s {
            ast::StatementData::Compound(_) => self.statement(s, depth),
            _ => {
                let indent = "    ".repeat(depth);
                let span = self.map.span(s.span);
                self.emit(&format!("{indent}{{"), span.clone());
                self.statement(s, depth + 1);
                self.emit(&format!("{indent}}}"), span);
            }
        }
    }
}

fn state() -> tg::FormattingState<'static> {
    tg::FormattingState::default()
}

pub fn expr(e: &ast::Expr) -> String {
    let mut s = String::new();
    let _ = tg::show_expr(&mut s, e, &mut state());
    s
}

pub fn type_non_array(t: &ast::TypeSpecifierNonArray) -> String {
    let mut s = String::new();
    match &**t {
        // A struct declared inline in a uniform declaration: refer to it by name.
        ast::TypeSpecifierNonArrayData::Struct(st) => {
            if let Some(n) = &st.name {
                s.push_str(&n.0);
            }
        }
        _ => {
            let _ = tg::show_type_specifier_non_array(&mut s, t, &mut state());
        }
    }
    s
}

pub fn type_specifier(t: &ast::TypeSpecifier) -> String {
    let mut s = String::new();
    let _ = tg::show_type_specifier(&mut s, t, &mut state());
    s
}

pub fn array_spec(a: &ast::ArraySpecifier) -> String {
    let mut s = String::new();
    let _ = tg::show_array_spec(&mut s, a, &mut state());
    s
}
