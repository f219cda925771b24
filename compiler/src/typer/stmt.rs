//! Typing function bodies and statements (MTASC's `type_expr` and `type_function`).

use super::scope::FnScope;
use super::types::{ClassId, Ty};
use super::{Typer, R};
use crate::ast::{walk_stmt, Block, ForInTarget, ForInit, Function, Member, Step, Stmt, StmtKind, VarDecl, Visitor};
use crate::error::Pos;

#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum FunctionKind {
    Method { is_static: bool, is_constructor: bool, is_setter: bool },
    Lambda,
}

/// MTASC's `has_return`: whether a statement returns a value somewhere (not counting
/// nested functions). `any`: a bare `return;` counts too.
pub(super) fn has_return(s: &Stmt, any: bool) -> bool {
    /// Ends the walk at the first return that counts.
    struct FindReturn {
        any: bool,
    }
    impl<'a> Visitor<'a, ()> for FindReturn {
        fn stmt(&mut self, s: &'a Stmt) -> Result<Step, ()> {
            match &s.kind {
                StmtKind::Return(Some(_)) => Err(()),
                StmtKind::Return(None) if self.any => Err(()),
                _ => Ok(Step::Into),
            }
        }
        // Statements are not inside expressions: no need to look there.
        fn expr(&mut self, _: &'a crate::ast::Expr) -> Result<Step, ()> {
            Ok(Step::Over)
        }
        fn function(&mut self, _: &'a Function) -> Result<Step, ()> {
            Ok(Step::Over)
        }
    }
    walk_stmt(&mut FindReturn { any }, s).is_err()
}

impl<'a> Typer<'a> {
    /// The body of member function `member` of `class`.
    pub(super) fn type_method(&mut self, class: ClassId, member: usize) -> R<()> {
        let module = self.classes.get(class).module.clone();
        let Member::Function(f) = &module.class.members[member] else { return Ok(()) };
        if f.func.body.is_some() {
            self.note_verbose(|| format!("Typing {}.{}", module.class.path.dotted(), f.name));
        }
        let saved = std::mem::replace(&mut self.current, class);
        let is_constructor = !f.is_static && f.name == module.class.path.name;
        let is_setter = f.kind == crate::ast::AccessorKind::Setter;
        let kind = FunctionKind::Method { is_static: f.is_static, is_constructor, is_setter };
        let result = self.type_function(&f.func, f.pos, kind);
        self.current = saved;
        result.map(|_| ())
    }

    /// The initializer of member variable `member` of `class`, typed as in a static
    /// function (as MTASC does: no unqualified instance members, no `this`).
    pub(super) fn type_var_init(&mut self, class: ClassId, member: usize) -> R<()> {
        let module = self.classes.get(class).module.clone();
        let Member::Var(v) = &module.class.members[member] else { return Ok(()) };
        let Some(init) = &v.init else { return Ok(()) };
        let saved = std::mem::replace(&mut self.current, class);
        self.scopes.push(FnScope::new(true, false, false));
        let result = self.check_var_init(class, &v.name, v.is_static, init, v.pos);
        self.scopes.pop();
        self.current = saved;
        result
    }

    fn check_var_init(&mut self, class: ClassId, name: &str, is_static: bool, init: &crate::ast::Expr, pos: Pos) -> R<()> {
        let c = self.classes.get(class);
        let declared = if is_static { c.statics.get(name) } else { c.fields.get(name) };
        let declared = declared.map_or(Ty::Dyn, |f| f.ty.clone());
        let t = self.type_val(init)?;
        self.unify(&t, &declared, pos)
    }

    /// Types a function (method, local function or function expression); its type. Its
    /// scope is recorded for the code generator.
    pub(super) fn type_function(&mut self, f: &Function, pos: Pos, kind: FunctionKind) -> R<Ty> {
        let (scope, is_constructor, is_setter) = match kind {
            FunctionKind::Method { is_static, is_constructor, is_setter } => {
                (FnScope::new(is_static, false, is_constructor), is_constructor, is_setter)
            }
            FunctionKind::Lambda => (FnScope::new(true, true, false), false, false),
        };
        self.scopes.push(scope);
        let result = self.type_function_in_scope(f, pos);
        let scope = self.scopes.pop().expect("pushed above");
        if f.body.is_some() {
            let subclass = is_constructor && self.classes.get(self.current).superclass.is_some();
            let registers = self.registers();
            let class = self.classes.get_mut(self.current);
            let function_scope = scope.facts.finish(registers, subclass, is_setter, &mut class.package_hidden);
            class.functions.insert(f.pos, function_scope);
        }
        result
    }

    fn type_function_in_scope(&mut self, f: &Function, pos: Pos) -> R<Ty> {
        let returns = self.return_type(f, pos)?;
        self.scope_mut().returns = returns.clone();
        let mut params = Vec::with_capacity(f.params.len());
        for p in &f.params {
            let t = self.type_opt(p.ty.as_ref(), pos)?;
            self.define_local(&p.name, t.clone(), pos)?;
            params.push(t);
        }
        if let Some(body) = &f.body {
            self.hoist_functions(&body.stmts)?;
            self.type_block(body)?;
        }
        Ok(Ty::Function(params, Box::new(returns)))
    }

    fn type_block(&mut self, b: &Block) -> R<()> {
        self.begin_block();
        let result = self.type_stmts(&b.stmts);
        self.end_block();
        result
    }

    pub(super) fn type_stmts(&mut self, stmts: &[Stmt]) -> R<()> {
        for s in stmts {
            self.type_stmt(s)?;
        }
        Ok(())
    }

    fn type_stmt(&mut self, s: &Stmt) -> R<()> {
        match &s.kind {
            StmtKind::Empty | StmtKind::Break | StmtKind::Continue => Ok(()),
            StmtKind::Var(decls) => self.type_var_decls(decls, s.pos),
            StmtKind::Expr(e) | StmtKind::Throw(e) => self.type_val(e).map(|_| ()),
            StmtKind::Block(b) => self.type_block(b),
            StmtKind::Function(f) => self.type_local_function(f),
            StmtKind::If { cond, then, otherwise } => {
                self.type_condition(cond)?;
                self.type_stmt(then)?;
                match otherwise {
                    Some(o) => self.type_stmt(o),
                    None => Ok(()),
                }
            }
            StmtKind::While { cond, body } | StmtKind::DoWhile { body, cond } => {
                self.type_condition(cond)?;
                self.type_stmt(body)
            }
            StmtKind::For { init, cond, update, body } => {
                self.begin_block();
                let result = self.type_for(init.as_ref(), cond.as_ref(), update, body, s.pos);
                self.end_block();
                result
            }
            StmtKind::ForIn { target, object, body } => {
                self.begin_block();
                let result = self.type_for_in(target, object, body, s.pos);
                self.end_block();
                result
            }
            StmtKind::Switch { subject, cases } => {
                let t = self.type_val(subject)?;
                for case in cases {
                    if let Some(test) = &case.test {
                        let tc = self.type_val(test)?;
                        self.unify(&tc, &t, test.pos)?;
                    }
                    self.begin_block();
                    let result = self.type_stmts(&case.body);
                    self.end_block();
                    result?;
                }
                Ok(())
            }
            StmtKind::Return(None) => {
                let returns = &self.scope().returns;
                if *returns != Ty::Void && *returns != Ty::Dyn {
                    return Err(self.error(s.pos, "Return type cannot be Void"));
                }
                Ok(())
            }
            StmtKind::Return(Some(v)) => {
                let t = self.type_val(v)?;
                let returns = self.scope().returns.clone();
                self.unify(&t, &returns, v.pos)
            }
            StmtKind::Try { body, catches, finally } => {
                self.type_block(body)?;
                let mut untyped_seen = false;
                for c in catches {
                    if untyped_seen {
                        return Err(self.error(c.body.pos, "Misplaced catch will fail to catch any exception"));
                    }
                    untyped_seen = c.ty.is_none();
                    let t = self.type_opt(c.ty.as_ref(), c.pos)?;
                    self.begin_block();
                    let result = self.define_local(&c.name, t, c.pos).and_then(|_| self.type_block(&c.body));
                    self.end_block();
                    result?;
                }
                match finally {
                    Some(f) => self.type_block(f),
                    None => Ok(()),
                }
            }
            StmtKind::With { object, body } => {
                let t = self.type_val(object)?;
                if matches!(t, Ty::Void | Ty::Static(_)) {
                    return Err(self.error(s.pos, "Invalid type for 'with' argument"));
                }
                self.scope_mut().withs.push(t);
                let result = self.type_stmt(body);
                self.scope_mut().withs.pop();
                result
            }
        }
    }

    fn type_condition(&mut self, cond: &crate::ast::Expr) -> R<()> {
        let t = self.type_val(cond)?;
        self.no_void(&t, cond.pos)
    }

    /// `var a:T = v, b;` — MTASC reports errors at the whole statement.
    fn type_var_decls(&mut self, decls: &[VarDecl], pos: Pos) -> R<()> {
        for d in decls {
            let inferred = self.opts.infer && d.init.is_some() && d.ty.is_none();
            let mut t = if inferred { Ty::Dyn } else { self.type_opt(d.ty.as_ref(), pos)? };
            if let Some(init) = &d.init {
                let tv = self.type_val(init)?;
                self.unify(&tv, &t, init.pos)?;
                if inferred {
                    t = tv;
                }
            }
            if self.define_local(&d.name, t, pos)? {
                self.classes.get_mut(self.current).renewed_locals.insert(d.pos);
            }
        }
        Ok(())
    }

    /// `function name(...) {...}` in a body (frame code's, see `timeline.rs`): a local
    /// holding a function expression, declared where the body starts (`hoist_functions`).
    fn type_local_function(&mut self, f: &Function) -> R<()> {
        self.type_function(f, f.pos, FunctionKind::Lambda).map(|_| ())
    }

    /// Declares the function statements of a body (not those of functions in it) before
    /// its first statement, as the player defines them before the body runs, and records
    /// them to be defined first.
    pub(super) fn hoist_functions(&mut self, stmts: &[Stmt]) -> R<()> {
        for f in crate::timeline::function_statements(stmts) {
            let signature = self.signature(f, f.pos)?;
            if let Some(name) = &f.name {
                self.define_local(name, signature, f.pos)?;
            }
            self.scope_mut().facts.hoisted.push(f.clone());
        }
        Ok(())
    }

    fn type_for(
        &mut self,
        init: Option<&ForInit>,
        cond: Option<&crate::ast::Expr>,
        update: &[crate::ast::Expr],
        body: &Stmt,
        pos: Pos,
    ) -> R<()> {
        match init {
            Some(ForInit::Var(decls)) => self.type_var_decls(decls, var_decls_pos(decls, pos))?,
            Some(ForInit::Exprs(exprs)) => {
                for e in exprs {
                    self.type_val(e)?;
                }
            }
            None => {}
        }
        if let Some(c) = cond {
            self.type_condition(c)?;
        }
        for u in update {
            self.type_val(u)?;
        }
        self.type_stmt(body)
    }

    fn type_for_in(&mut self, target: &ForInTarget, object: &crate::ast::Expr, body: &Stmt, pos: Pos) -> R<()> {
        let string = self.string();
        match target {
            ForInTarget::Var(d) => {
                let t = self.type_opt(d.ty.as_ref(), d.pos)?;
                self.unify(&string, &t, d.pos)?;
                self.define_local(&d.name, string, d.pos)?;
            }
            ForInTarget::Expr(e) if matches!(e.kind, crate::ast::ExprKind::Ident(_)) => {
                let t = self.type_val(e)?;
                self.unify(&string, &t, e.pos)?;
                self.unify(&t, &string, e.pos)?;
            }
            ForInTarget::Expr(_) => return Err(self.error(pos, "Invalid forin parameter")),
        }
        let t = self.type_val(object)?;
        self.no_void(&t, object.pos)?;
        self.type_stmt(body)
    }
}

/// The span of the declarations of a `for (var ...)`.
fn var_decls_pos(decls: &[VarDecl], fallback: Pos) -> Pos {
    match (decls.first(), decls.last()) {
        (Some(a), Some(b)) => a.pos.union(b.pos),
        _ => fallback,
    }
}
