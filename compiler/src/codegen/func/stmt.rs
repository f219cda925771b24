//! Statements: blocks, conditionals, loops, switch, return, try and with.

use swf::avm1::types::Action;

use super::place::Target;
use super::{Flow, FlowKind, FnGen, R, SCRATCH};
use crate::ast::{Block, Catch, Expr, ForInTarget, ForInit, Stmt, StmtKind, SwitchCase, TypePath, VarDecl};
use crate::codegen::asm::{Label, PushValue};

impl<'c, 'p> FnGen<'c, 'p> {
    pub fn block(&mut self, block: &Block) -> R {
        block.stmts.iter().try_for_each(|s| self.stmt(s))
    }

    fn stmt(&mut self, stmt: &Stmt) -> R {
        match &stmt.kind {
            StmtKind::Empty | StmtKind::Function(_) => Ok(()),
            StmtKind::Var(decls) => {
                for decl in decls {
                    self.var_decl(decl)?;
                }
                Ok(())
            }
            StmtKind::Expr(e) => self.expr(e, false),
            StmtKind::Block(b) => self.block(b),
            StmtKind::If { cond, then, otherwise } => self.if_stmt(cond, then, otherwise.as_deref()),
            StmtKind::While { cond, body } => self.while_stmt(cond, body),
            StmtKind::DoWhile { body, cond } => self.do_while_stmt(body, cond),
            StmtKind::For { init, cond, update, body } => self.for_stmt(init.as_ref(), cond.as_ref(), update, body),
            StmtKind::ForIn { target, object, body } => self.for_in_stmt(target, object, body),
            StmtKind::Switch { subject, cases } => self.switch_stmt(subject, cases),
            StmtKind::Break => self.break_stmt(stmt.pos),
            StmtKind::Continue => self.continue_stmt(stmt.pos),
            StmtKind::Return(value) => self.return_stmt(value.as_ref()),
            StmtKind::Throw(e) => {
                self.expr(e, true)?;
                self.op(Action::Throw);
                Ok(())
            }
            // At SWF 6 too, as MTASC: Flash Player 6 has no Try and Throw, later players run them.
            StmtKind::Try { body, catches, finally } => self.try_stmt(body, catches, finally.as_ref()),
            StmtKind::With { object, body } => self.with_stmt(object, body),
        }
    }

    fn var_decl(&mut self, decl: &VarDecl) -> R {
        let (name, init) = (decl.name.as_str(), decl.init.as_ref());
        // With a value the new local is assigned at once: only without one does it show.
        if init.is_none() && self.ctx.class.renewed_locals.contains(&decl.pos) {
            self.renew_local(name)?;
        }
        let target = self.local_target(name);
        match (init, &target) {
            (Some(init), _) => self.declare_with(&target, name, |g| g.expr(init, true)),
            // An uninitialised register needs no code; a variable is declared.
            (None, Target::Register(_)) => Ok(()),
            (None, _) => {
                self.push_str(name);
                self.op(Action::DefineLocal2);
                Ok(())
            }
        }
    }

    fn if_stmt(&mut self, cond: &Expr, then: &Stmt, otherwise: Option<&Stmt>) -> R {
        let else_label = self.asm.new_label();
        self.jump_unless(cond, else_label)?;
        self.stmt(then)?;
        match otherwise {
            None => self.asm.place(else_label),
            Some(otherwise) => {
                let end = self.asm.new_label();
                self.asm.jump(end);
                self.asm.place(else_label);
                self.stmt(otherwise)?;
                self.asm.place(end);
            }
        }
        Ok(())
    }

    fn open_flow(&mut self, kind: FlowKind, continue_label: Option<Label>) -> Label {
        let break_label = self.asm.new_label();
        let blocks_open = self.blocks.len();
        self.flows.push(Flow { kind, break_label, broken: false, continue_label, blocks_open });
        break_label
    }

    fn close_flow(&mut self) -> Flow {
        self.flows.pop().expect("flow opened")
    }

    /// Jumps to `label` when `cond` is false: MTASC's `generate_val; ANot; cjmp`.
    fn jump_unless(&mut self, cond: &Expr, label: Label) -> R {
        self.expr(cond, true)?;
        self.op(Action::Not);
        self.asm.jump_if(label);
        Ok(())
    }

    /// A `while` or `for` loop's last part: the body, the jump back to `back`, and the
    /// place its `break`s jump to (MTASC's `do_jmp ctx start_pos; generate_breaks`).
    fn loop_body(&mut self, body: &Stmt, back: Label) -> R {
        self.stmt(body)?;
        self.asm.jump(back);
        let flow = self.close_flow();
        self.asm.place(flow.break_label);
        Ok(())
    }

    fn while_stmt(&mut self, cond: &Expr, body: &Stmt) -> R {
        let start = self.asm.new_label();
        let end = self.open_flow(FlowKind::Loop, Some(start));
        self.asm.place(start);
        self.jump_unless(cond, end)?;
        self.loop_body(body, start)
    }

    fn do_while_stmt(&mut self, body: &Stmt, cond: &Expr) -> R {
        let start = self.asm.new_label();
        let test = self.asm.new_label();
        let end = self.open_flow(FlowKind::Loop, Some(test));
        self.asm.place(start);
        self.stmt(body)?;
        self.asm.place(test);
        self.expr(cond, true)?;
        self.asm.jump_if(start);
        self.close_flow();
        self.asm.place(end);
        Ok(())
    }

    /// MTASC's layout: init; jump test; next: updates; test: cond; body; jump next.
    fn for_stmt(&mut self, init: Option<&ForInit>, cond: Option<&Expr>, update: &[Expr], body: &Stmt) -> R {
        match init {
            Some(ForInit::Var(decls)) => {
                for decl in decls {
                    self.var_decl(decl)?;
                }
            }
            Some(ForInit::Exprs(exprs)) => exprs.iter().try_for_each(|e| self.expr(e, false))?,
            None => {}
        }
        let next = self.asm.new_label();
        let test = self.asm.new_label();
        let end = self.open_flow(FlowKind::Loop, Some(next));
        self.asm.jump(test);
        self.asm.place(next);
        update.iter().try_for_each(|e| self.expr(e, false))?;
        self.asm.place(test);
        if let Some(cond) = cond {
            self.jump_unless(cond, end)?;
        }
        self.loop_body(body, next)
    }

    /// Enumerate2 pushes null then every key; each turn pops one into register 0 until null.
    fn for_in_stmt(&mut self, target: &ForInTarget, object: &Expr, body: &Stmt) -> R {
        self.expr(object, true)?;
        self.op(Action::Enumerate2);
        let start = self.asm.new_label();
        let done = self.asm.new_label();
        let cleanup = self.open_flow(FlowKind::ForIn, Some(start));
        self.asm.place(start);
        self.asm.store_register(SCRATCH);
        self.asm.push_one(PushValue::Null);
        self.op(Action::Equals2);
        self.asm.jump_if(done);
        match target {
            ForInTarget::Var(decl) => {
                let local = self.local_target(&decl.name);
                let name = decl.name.clone();
                self.declare_with(&local, &name, |g| {
                    g.push_register(SCRATCH);
                    Ok(())
                })?;
            }
            ForInTarget::Expr(e) => {
                let target = self.target(e)?;
                self.assign(&target, false, |g| {
                    g.push_register(SCRATCH);
                    Ok(())
                })?;
            }
        }
        self.stmt(body)?;
        self.asm.jump(start);
        let flow = self.close_flow();
        if flow.broken {
            self.asm.jump(done);
            self.asm.place(cleanup);
            self.pop_enumeration();
        }
        self.asm.place(done);
        Ok(())
    }

    /// Pops keys left by Enumerate2 up to and including its null.
    fn pop_enumeration(&mut self) {
        let again = self.asm.new_label();
        self.asm.place(again);
        self.asm.push_one(PushValue::Null);
        self.op(Action::Equals2);
        self.op(Action::Not);
        self.asm.jump_if(again);
    }

    /// Cases compared with StrictEquals in order; bodies laid out in order, falling through.
    fn switch_stmt(&mut self, subject: &Expr, cases: &[SwitchCase]) -> R {
        if self.in_function && self.named_functions() {
            return self.switch_on_stack(subject, cases);
        }
        let temp = self.alloc_temp();
        let subject_register = temp.unwrap_or(SCRATCH);
        self.expr(subject, true)?;
        self.asm.store_register(subject_register);
        self.op(Action::Pop);
        let end = self.open_flow(FlowKind::Switch, None);
        let labels: Vec<Label> = cases.iter().map(|_| self.asm.new_label()).collect();
        for (case, label) in cases.iter().zip(&labels) {
            if let Some(test) = &case.test {
                self.push_register(subject_register);
                self.expr(test, true)?;
                self.op(Action::StrictEquals);
                self.asm.jump_if(*label);
            }
        }
        match cases.iter().position(|c| c.test.is_none()) {
            Some(default) => self.asm.jump(labels[default]),
            None => self.asm.jump(end),
        }
        for (case, label) in cases.iter().zip(&labels) {
            self.asm.place(*label);
            case.body.iter().try_for_each(|s| self.stmt(s))?;
        }
        self.close_flow();
        self.asm.place(end);
        if let Some(t) = temp {
            self.free_temp(t);
        }
        Ok(())
    }

    /// SWF 6 functions share the four global registers with every function they call, so
    /// the subject stays on the stack: each test duplicates it, a match goes through a
    /// stub that pops it before entering the case body.
    fn switch_on_stack(&mut self, subject: &Expr, cases: &[SwitchCase]) -> R {
        self.expr(subject, true)?;
        let end = self.open_flow(FlowKind::Switch, None);
        let labels: Vec<Label> = cases.iter().map(|_| self.asm.new_label()).collect();
        let mut stubs = Vec::new();
        for (case, label) in cases.iter().zip(&labels) {
            if let Some(test) = &case.test {
                let stub = self.asm.new_label();
                self.op(Action::PushDuplicate);
                self.expr(test, true)?;
                self.op(Action::StrictEquals);
                self.asm.jump_if(stub);
                stubs.push((stub, *label));
            }
        }
        self.op(Action::Pop);
        match cases.iter().position(|c| c.test.is_none()) {
            Some(default) => self.asm.jump(labels[default]),
            None => self.asm.jump(end),
        }
        for (stub, label) in stubs {
            self.asm.place(stub);
            self.op(Action::Pop);
            self.asm.jump(label);
        }
        for (case, label) in cases.iter().zip(&labels) {
            self.asm.place(*label);
            case.body.iter().try_for_each(|s| self.stmt(s))?;
        }
        self.close_flow();
        self.asm.place(end);
        Ok(())
    }

    fn return_stmt(&mut self, value: Option<&Expr>) -> R {
        let for_ins = self.flows.iter().filter(|f| f.kind == FlowKind::ForIn).count();
        match value {
            Some(value) if for_ins > 0 => {
                // The value is computed first (it may use the loop variable), kept in a register.
                self.expr(value, true)?;
                self.asm.store_register(SCRATCH);
                self.op(Action::Pop);
                for _ in 0..for_ins {
                    self.pop_enumeration();
                }
                self.push_register(SCRATCH);
            }
            Some(value) => self.expr(value, true)?,
            None => {
                for _ in 0..for_ins {
                    self.pop_enumeration();
                }
                self.asm.push_one(PushValue::Undefined);
            }
        }
        self.op(Action::Return);
        Ok(())
    }

    /// Try with the caught value in register 0; typed catches test it with CastOp in turn,
    /// and a value no catch takes is thrown again.
    fn try_stmt(&mut self, body: &Block, catches: &[Catch], finally: Option<&Block>) -> R {
        let catch_start = self.asm.new_label();
        let finally_start = self.asm.new_label();
        let end = self.asm.new_label();
        self.asm.try_block(catch_start, finally_start, end, !catches.is_empty(), finally.is_some(), SCRATCH);
        self.open_block(finally_start);
        let result = self.try_parts(body, catches, finally, catch_start, finally_start, end);
        self.close_block();
        result
    }

    fn try_parts(&mut self, body: &Block, catches: &[Catch], finally: Option<&Block>, catch_start: Label, finally_start: Label, end: Label) -> R {
        self.block(body)?;
        self.asm.jump(finally_start);
        self.asm.place(catch_start);
        let mut caught_all = false;
        for catch in catches {
            let next = self.asm.new_label();
            let local = self.local_target(&catch.name);
            match &catch.ty {
                Some(ty) if !is_catch_all(&ty.path) => {
                    self.push_class(&ty.path, false);
                    self.push_register(SCRATCH);
                    self.op(Action::CastOp);
                    self.op(Action::PushDuplicate);
                    self.asm.push_one(PushValue::Null);
                    self.op(Action::Equals2);
                    self.asm.jump_if(next);
                    let name = catch.name.clone();
                    // The cast value (still on the stack) is the caught value.
                    match &local {
                        Target::Register(r) => {
                            self.asm.store_register(*r);
                            self.op(Action::Pop);
                        }
                        _ => {
                            self.push_str(&name);
                            self.op(Action::StackSwap);
                            self.op(Action::DefineLocal);
                        }
                    }
                }
                _ => {
                    caught_all = true;
                    let name = catch.name.clone();
                    self.declare_with(&local, &name, |g| {
                        g.push_register(SCRATCH);
                        Ok(())
                    })?;
                }
            }
            self.block(&catch.body)?;
            self.asm.jump(finally_start);
            self.asm.place(next);
            if caught_all {
                break;
            }
            // A failed typed test left its null on the stack.
            self.op(Action::Pop);
        }
        if !catches.is_empty() && !caught_all {
            self.push_register(SCRATCH);
            self.op(Action::Throw);
        }
        self.asm.place(finally_start);
        if let Some(finally) = finally {
            self.set_block_exit(end);
            self.block(finally)?;
        }
        self.asm.place(end);
        Ok(())
    }

    fn with_stmt(&mut self, object: &Expr, body: &Stmt) -> R {
        self.expr(object, true)?;
        let end = self.asm.new_label();
        self.asm.with_block(end);
        self.open_block(end);
        let result = self.stmt(body);
        self.asm.place(end);
        self.close_block();
        result
    }
}

/// `catch (e:Object)` and untyped catches take everything.
fn is_catch_all(path: &TypePath) -> bool {
    path.package.is_empty() && path.name == "Object"
}
