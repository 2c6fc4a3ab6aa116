//! Small reads of naga IR that several passes share: where an expression came from, and walks
//! over a function's statements.
//!
//! Consumes a naga [`Function`]; produces byte ranges into the stage's source and statement
//! visits. Nothing here changes the IR.

use naga::{Block, Expression, Function, Handle, Statement};

/// The expression's span in the stage's source. naga's GLSL frontend gives built-in calls
/// (texture sampling, `normalize`, `dFdx`) none, so for those an operand's, which is on the same
/// line.
pub fn expression_span(f: &Function, h: Handle<Expression>) -> Option<std::ops::Range<usize>> {
    let mut h = h;
    for _ in 0..8 {
        if let Some(r) = f
            .expressions
            .get_span(h)
            .to_range()
            .filter(|r| !r.is_empty())
        {
            return Some(r);
        }
        h = match f.expressions[h] {
            Expression::ImageSample { coordinate, .. } => coordinate,
            Expression::Derivative { expr, .. } => expr,
            Expression::Binary { left, .. } => left,
            Expression::Unary { expr, .. } | Expression::As { expr, .. } => expr,
            Expression::Relational { argument, .. } => argument,
            Expression::Math { arg, .. } => arg,
            Expression::Load { pointer } => pointer,
            Expression::Swizzle { vector, .. } => vector,
            Expression::AccessIndex { base, .. } | Expression::Access { base, .. } => base,
            _ => return None,
        };
    }
    None
}

/// Calls `visit` on every statement of `block`, nested ones included, in order.
pub fn for_each_statement(block: &Block, visit: &mut dyn FnMut(&Statement)) {
    for s in block.iter() {
        visit(s);
        match s {
            Statement::Block(b) => for_each_statement(b, visit),
            Statement::If { accept, reject, .. } => {
                for_each_statement(accept, visit);
                for_each_statement(reject, visit);
            }
            Statement::Loop {
                body, continuing, ..
            } => {
                for_each_statement(body, visit);
                for_each_statement(continuing, visit);
            }
            Statement::Switch { cases, .. } => {
                for c in cases {
                    for_each_statement(&c.body, visit);
                }
            }
            _ => {}
        }
    }
}
