//! What a function's code generation must know before it starts: its locals (storage is
//! function-wide, as in Flash 8: one register or variable a name), which names are looked
//! up by name at run time (those locals must live in real variables), whether it uses
//! `this`, `super` or `arguments` (preloaded into registers only then), and its local
//! function statements (hoisted to the top, as the player's own compiler does).

use std::collections::BTreeSet;

use rustc_hash::FxHashMap;

use crate::ast::{Block, Expr, ExprKind, ForInTarget, ForInit, Function, NodeId, Stmt, StmtKind};
use crate::tast::Binding;

#[derive(Debug, Default)]
pub struct FunctionFacts<'a> {
    /// Parameters first, then every `var`, for-in variable, catch variable and local
    /// function name of the body, each once, in order of appearance.
    pub locals: Vec<String>,
    /// Names looked up by name at run time: referred to from a nested function (which
    /// shares the variable), or through `with` objects. A local of such a name is kept in
    /// a variable, not a register.
    pub by_name: BTreeSet<String>,
    pub uses_this: bool,
    pub uses_super: bool,
    pub uses_arguments: bool,
    /// Local function statements, in order.
    pub function_statements: Vec<&'a Function>,
}

impl FunctionFacts<'_> {
    pub fn declares(&self, name: &str) -> bool {
        self.locals.iter().any(|l| l == name)
    }
}

pub fn analyze<'a>(function: &'a Function, bindings: &FxHashMap<NodeId, Binding>) -> FunctionFacts<'a> {
    let mut walker = Walker { facts: FunctionFacts::default(), bindings, depth: 0 };
    for param in &function.params {
        walker.declare(&param.name);
    }
    if let Some(body) = &function.body {
        walker.block(body);
    }
    walker.facts
}

/// Facts of code outside any function (a class's variable initialisers).
pub fn analyze_expr<'a>(expr: &'a Expr, bindings: &FxHashMap<NodeId, Binding>) -> FunctionFacts<'a> {
    let mut walker = Walker { facts: FunctionFacts::default(), bindings, depth: 0 };
    walker.expr(expr);
    walker.facts
}

struct Walker<'a, 'b> {
    facts: FunctionFacts<'a>,
    bindings: &'b FxHashMap<NodeId, Binding>,
    /// How many nested functions deep the walk is (0: the function itself).
    depth: u32,
}

impl<'a> Walker<'a, '_> {
    fn declare(&mut self, name: &str) {
        if self.depth == 0 && !self.facts.declares(name) {
            self.facts.locals.push(name.to_string());
        }
    }

    fn block(&mut self, block: &'a Block) {
        for stmt in &block.stmts {
            self.stmt(stmt);
        }
    }

    fn stmt(&mut self, stmt: &'a Stmt) {
        match &stmt.kind {
            StmtKind::Empty | StmtKind::Break | StmtKind::Continue => {}
            StmtKind::Var(decls) => {
                for decl in decls {
                    self.declare(&decl.name);
                    if let Some(init) = &decl.init {
                        self.expr(init);
                    }
                }
            }
            StmtKind::Expr(e) | StmtKind::Throw(e) => self.expr(e),
            StmtKind::Return(e) => {
                if let Some(e) = e {
                    self.expr(e);
                }
            }
            StmtKind::Block(b) => self.block(b),
            StmtKind::Function(f) => {
                if let Some(name) = &f.name {
                    self.declare(name);
                }
                if self.depth == 0 {
                    self.facts.function_statements.push(f);
                }
                self.nested(f);
            }
            StmtKind::If { cond, then, otherwise } => {
                self.expr(cond);
                self.stmt(then);
                if let Some(o) = otherwise {
                    self.stmt(o);
                }
            }
            StmtKind::While { cond, body } | StmtKind::DoWhile { body, cond } => {
                self.expr(cond);
                self.stmt(body);
            }
            StmtKind::For { init, cond, update, body } => {
                match init {
                    Some(ForInit::Var(decls)) => {
                        for decl in decls {
                            self.declare(&decl.name);
                            if let Some(init) = &decl.init {
                                self.expr(init);
                            }
                        }
                    }
                    Some(ForInit::Exprs(exprs)) => exprs.iter().for_each(|e| self.expr(e)),
                    None => {}
                }
                if let Some(c) = cond {
                    self.expr(c);
                }
                update.iter().for_each(|e| self.expr(e));
                self.stmt(body);
            }
            StmtKind::ForIn { target, object, body } => {
                match target {
                    ForInTarget::Var(decl) => self.declare(&decl.name),
                    ForInTarget::Expr(e) => self.expr(e),
                }
                self.expr(object);
                self.stmt(body);
            }
            StmtKind::Switch { subject, cases } => {
                self.expr(subject);
                for case in cases {
                    if let Some(t) = &case.test {
                        self.expr(t);
                    }
                    case.body.iter().for_each(|s| self.stmt(s));
                }
            }
            StmtKind::Try { body, catches, finally } => {
                self.block(body);
                for catch in catches {
                    self.declare(&catch.name);
                    self.block(&catch.body);
                }
                if let Some(f) = finally {
                    self.block(f);
                }
            }
            StmtKind::With { object, body } => {
                self.expr(object);
                self.stmt(body);
            }
        }
    }

    fn nested(&mut self, function: &'a Function) {
        self.depth += 1;
        if let Some(body) = &function.body {
            self.block(body);
        }
        self.depth -= 1;
    }

    fn expr(&mut self, expr: &'a Expr) {
        match &expr.kind {
            ExprKind::This => self.own(|f| f.uses_this = true),
            ExprKind::Super => self.own(|f| f.uses_super = true),
            ExprKind::Ident(name) => self.ident(expr.id, name),
            // Its body runs later, in a function of its own.
            ExprKind::Function(f) => return self.nested(f),
            _ => {}
        }
        for child in expr.children() {
            self.expr(child);
        }
    }

    fn ident(&mut self, id: NodeId, name: &str) {
        if self.depth > 0 {
            self.facts.by_name.insert(name.to_string());
            return;
        }
        match self.bindings.get(&id) {
            Some(Binding::Member(_)) => self.facts.uses_this = true,
            Some(Binding::Local(_)) => {}
            Some(Binding::With(_)) => {
                self.facts.by_name.insert(name.to_string());
            }
            _ if name == "arguments" => self.facts.uses_arguments = true,
            _ => {}
        }
    }

    fn own(&mut self, set: impl FnOnce(&mut FunctionFacts)) {
        if self.depth == 0 {
            set(&mut self.facts);
        }
    }
}
