//! Visiting the sub-expressions of an expression.

use crate::ast::Expr;

/// `e` and every expression inside it (not inside function expressions).
pub(super) fn all(e: &Expr) -> Vec<&Expr> {
    let mut out = vec![e];
    let mut i = 0;
    while i < out.len() {
        let next = out[i].children();
        out.extend(next);
        i += 1;
    }
    out
}
