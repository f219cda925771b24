//! Visiting the sub-expressions of an expression.

use crate::ast::{Expr, ExprKind};

/// The direct sub-expressions of `e`, in source order. A function expression has none:
/// its body runs later, not when the expression is evaluated.
pub(super) fn children(e: &Expr) -> Vec<&Expr> {
    match &e.kind {
        ExprKind::Int(_)
        | ExprKind::Float(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::Null
        | ExprKind::Undefined
        | ExprKind::This
        | ExprKind::Super
        | ExprKind::Ident(_)
        | ExprKind::Function(_) => Vec::new(),
        ExprKind::Field(o, _) | ExprKind::Unary(_, o) | ExprKind::Paren(o) => vec![o],
        ExprKind::Update { target, .. } => vec![target],
        ExprKind::Index(a, b) | ExprKind::Binary(_, a, b) => vec![a, b],
        ExprKind::Assign { target, value, .. } => vec![target, value],
        ExprKind::Call(c, args) | ExprKind::New(c, args) => std::iter::once(&**c).chain(args.iter()).collect(),
        ExprKind::Conditional(a, b, c) => vec![a, b, c],
        ExprKind::Array(items) | ExprKind::Sequence(items) => items.iter().collect(),
        ExprKind::Object(fields) => fields.iter().map(|(_, v)| v).collect(),
    }
}

/// `e` and every expression inside it (not inside function expressions).
pub(super) fn all(e: &Expr) -> Vec<&Expr> {
    let mut out = vec![e];
    let mut i = 0;
    while i < out.len() {
        let next = children(out[i]);
        out.extend(next);
        i += 1;
    }
    out
}
