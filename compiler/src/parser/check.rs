//! MTASC's check of statements (`check_sign` in its `expr.ml`), run on each file once it is
//! parsed.

use super::*;

/// MTASC's `check_sign`, run on each file once parsed: an expression standing as a
/// statement must do something (assign, call, `++`/`--`, `?:`); `x;`, `new C();`,
/// `a + b;` are `parse error Invalid Expression`. Function expressions' bodies are not
/// looked into, as in MTASC.
pub(super) fn check_module(module: &Module) -> PResult<()> {
    for class in std::iter::once(&module.class).chain(&module.more_classes) {
        for member in &class.members {
            if let Member::Function(f) = member {
                if let Some(body) = &f.func.body {
                    walk_stmts(&mut StatementCheck, &body.stmts)?;
                }
            }
        }
    }
    Ok(())
}

/// The same check of a frame's statements (`-timeline`).
pub(super) fn check_frame(code: &FrameCode) -> PResult<()> {
    walk_stmts(&mut StatementCheck, &code.stmts)
}

/// MTASC's `check_expr`: every statement, local function statements' included;
/// expressions are not walked into, so neither are function expressions.
struct StatementCheck;

impl Visitor<'_, Diagnostic> for StatementCheck {
    fn stmt(&mut self, s: &Stmt) -> PResult<Step> {
        match &s.kind {
            StmtKind::Expr(e) => check_effect(e)?,
            StmtKind::For { init: Some(ForInit::Exprs(exprs)), .. } => exprs.iter().try_for_each(check_effect)?,
            _ => {}
        }
        Ok(Step::Into)
    }

    fn expr(&mut self, _: &Expr) -> PResult<Step> {
        Ok(Step::Over)
    }
}

/// MTASC's `check_val`. `typeof`, `delete` and `instanceof` are calls to MTASC, so they pass.
fn check_effect(e: &Expr) -> PResult<()> {
    match &e.kind {
        ExprKind::Assign { .. }
        | ExprKind::Call(..)
        | ExprKind::Update { .. }
        | ExprKind::Conditional(..)
        | ExprKind::Unary(UnaryOp::TypeOf | UnaryOp::Delete, _)
        | ExprKind::Binary(BinaryOp::InstanceOf, ..) => Ok(()),
        ExprKind::Paren(inner) => check_effect(inner),
        _ => Err(Diagnostic::error(Phase::Parse, e.pos, "Invalid Expression")),
    }
}
