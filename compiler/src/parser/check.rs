//! MTASC's check of statements, run on each file once it is parsed.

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
                    check_block(&body.stmts)?;
                }
            }
        }
    }
    Ok(())
}

fn check_block(stmts: &[Stmt]) -> PResult<()> {
    stmts.iter().try_for_each(check_statement)
}

fn check_statement(s: &Stmt) -> PResult<()> {
    match &s.kind {
        StmtKind::Expr(e) => check_effect(e),
        StmtKind::Block(b) => check_block(&b.stmts),
        StmtKind::For { init, body, .. } => {
            if let Some(ForInit::Exprs(exprs)) = init {
                exprs.iter().try_for_each(check_effect)?;
            }
            check_statement(body)
        }
        StmtKind::ForIn { body, .. } | StmtKind::While { body, .. } | StmtKind::DoWhile { body, .. } | StmtKind::With { body, .. } => {
            check_statement(body)
        }
        StmtKind::If { then, otherwise, .. } => {
            check_statement(then)?;
            otherwise.as_deref().map_or(Ok(()), check_statement)
        }
        StmtKind::Switch { cases, .. } => cases.iter().try_for_each(|c| check_block(&c.body)),
        StmtKind::Try { body, catches, finally } => {
            check_block(&body.stmts)?;
            catches.iter().try_for_each(|c| check_block(&c.body.stmts))?;
            finally.as_ref().map_or(Ok(()), |f| check_block(&f.stmts))
        }
        StmtKind::Function(f) => f.body.as_ref().map_or(Ok(()), |b| check_block(&b.stmts)),
        StmtKind::Empty
        | StmtKind::Var(_)
        | StmtKind::Break
        | StmtKind::Continue
        | StmtKind::Return(_)
        | StmtKind::Throw(_) => Ok(()),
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
