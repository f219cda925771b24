//! Visiting the sub-expressions of an expression.

use crate::ast::{walk_expr, Expr, Function, Step, Visitor};

/// `e` and every expression inside it (not inside function expressions), in the order
/// they are evaluated: each expression before its parts, the parts left to right.
pub(super) fn in_evaluation_order(e: &Expr) -> Vec<&Expr> {
    struct Collect<'a>(Vec<&'a Expr>);
    impl<'a> Visitor<'a> for Collect<'a> {
        fn expr(&mut self, e: &'a Expr) -> Result<Step, std::convert::Infallible> {
            self.0.push(e);
            Ok(Step::Into)
        }
        fn function(&mut self, _: &'a Function) -> Result<Step, std::convert::Infallible> {
            Ok(Step::Over)
        }
    }
    let mut collect = Collect(Vec::new());
    let Ok(()) = walk_expr(&mut collect, e);
    collect.0
}
