//! Visiting the sub-expressions of an expression.

use crate::ast::Expr;

/// `e` and every expression inside it (not inside function expressions), in the order
/// they are evaluated: each expression before its parts, the parts left to right.
pub(super) fn in_evaluation_order(e: &Expr) -> Vec<&Expr> {
    let mut out = Vec::new();
    let mut pending = vec![e];
    while let Some(next) = pending.pop() {
        out.push(next);
        pending.extend(next.children().into_iter().rev());
    }
    out
}
