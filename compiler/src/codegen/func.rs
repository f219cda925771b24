//! Expressions and statements of one function body (or of a class's top-level code).

use std::collections::HashMap;
use std::num::NonZeroU8;

use swf::avm1::types::{Action, FunctionFlags};

use super::asm::{Assembler, FunctionCode, FunctionStyle, Label, PushValue};
use super::scope::{self, FunctionFacts};
use super::BlockCtx;
use crate::ast::{
    NodeId, BinaryOp, Block, Catch, Expr, ExprKind, ForInTarget, ForInit, Function, Stmt, StmtKind, SwitchCase, TypePath,
    UnaryOp, UpdateOp,
};
use crate::error::{Diagnostic, Phase, Pos};
use crate::options::TraceMode;
use crate::tast::Binding;

pub type R = Result<(), Diagnostic>;

/// Register 0 is scratch everywhere: assignment values, the for-in key, caught values.
const SCRATCH: u8 = 0;
/// At a class's top level: the class and its prototype (MTASC uses 0 and 1; 0 stays scratch here).
pub const CLASS_REGISTER: u8 = 1;
pub const PROTOTYPE_REGISTER: u8 = 2;
/// The one temporary register left at top level (AVM1 has four global registers).
const TOP_LEVEL_TEMP: u8 = 3;
/// SWF 6, in a function: the hidden local keeping an assignment's value (see `assign`).
const ASSIGNED_VALUE: &str = "#v";
/// The hidden local holding the exit code of a `break`/`continue` leaving Try/With blocks
/// (at SWF 6 in a function, and at top level where the four registers are all spoken for).
const EXIT_CODE: &str = "#e";
/// MTASC keeps locals in variables past this many registers.
const MAX_LOCAL_REGISTER: u8 = 250;

/// Where a local lives.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Storage {
    Register(u8),
    Variable,
}

#[derive(Clone, Copy, PartialEq)]
enum FlowKind {
    Loop,
    /// A for-in loop leaves its remaining keys on the stack, to be popped on early exit.
    ForIn,
    Switch,
}

struct Flow {
    kind: FlowKind,
    break_label: Label,
    /// Whether a `break` jumped to `break_label` (for-in cleanup is only emitted then).
    broken: bool,
    continue_label: Option<Label>,
    /// How many Try/With blocks were open when the loop or switch began: a `break` or
    /// `continue` inside more of them must leave those blocks first.
    blocks_open: usize,
}

/// Where the exit code of a `break`/`continue` crossing Try/With blocks is kept.
#[derive(Clone, Copy, PartialEq)]
enum ExitSlot {
    Register(u8),
    Variable,
}

/// A `break`/`continue` leaving Try/With blocks: its code, where it finally goes, and how
/// many blocks are open there.
#[derive(Clone, Copy, PartialEq)]
struct BlockExit {
    code: i32,
    target: Label,
    blocks_open: usize,
}

/// An open Try or With block. Ruffle runs its bodies as blocks of their own, where a jump
/// past the end only ends the block, so exits jump to `exit_label` (the end of the body
/// being compiled) and are dispatched again right after the block.
struct OpenBlock {
    exit_label: Label,
    exits: Vec<BlockExit>,
}

/// What a function is, for the code it needs beyond its body.
#[derive(Clone, Copy, PartialEq)]
pub enum FunctionKind<'a> {
    Method,
    /// The class has a superclass: `super()` is called first unless the body uses `super`.
    Constructor { has_superclass: bool },
    /// Setters return the property's new value, read back through the getter.
    Setter { property: &'a str },
    Closure,
}

/// An object whose property is read or written.
#[derive(Clone)]
enum Obj<'e> {
    This,
    Super,
    Class(TypePath),
    Register(u8),
    Expr(&'e Expr),
}

#[derive(Clone)]
enum Key<'e> {
    Name(String),
    Register(u8),
    Expr(&'e Expr),
}

/// Something that can be assigned.
#[derive(Clone)]
enum Target<'e> {
    Register(u8),
    Variable(String),
    Property(Obj<'e>, Key<'e>),
    /// `super.name` where the direct superclass declares a getter or setter `name`:
    /// read through `super.__get__name()`, written through `super.__set__name(value)`.
    SuperAccessor(String),
}

pub struct FnGen<'c, 'p> {
    pub ctx: &'c mut BlockCtx<'p>,
    pub asm: Assembler,
    locals: HashMap<String, Storage>,
    this_register: Option<u8>,
    super_register: Option<u8>,
    arguments_register: Option<u8>,
    in_function: bool,
    /// SWF 6, in a `DefineFunction`: `super` is reached through the class, not a register.
    named_super: bool,
    next_register: u8,
    max_register: u8,
    free_temps: Vec<u8>,
    flows: Vec<Flow>,
    blocks: Vec<OpenBlock>,
    /// Targets of block exits; a target's exit code is its index plus one.
    exit_targets: Vec<Label>,
    exit_slot: Option<ExitSlot>,
    with_depth: u32,
    /// For `-trace`: the method being compiled (closures keep their method's name).
    method_name: String,
}

impl<'c, 'p> FnGen<'c, 'p> {
    /// Code outside any function: a class's definition and initialisers.
    pub fn top_level(ctx: &'c mut BlockCtx<'p>) -> FnGen<'c, 'p> {
        FnGen {
            ctx,
            asm: Assembler::new(),
            locals: HashMap::new(),
            this_register: None,
            super_register: None,
            arguments_register: None,
            in_function: false,
            named_super: false,
            next_register: 0,
            max_register: 0,
            free_temps: vec![TOP_LEVEL_TEMP],
            flows: Vec::new(),
            blocks: Vec::new(),
            exit_targets: Vec::new(),
            exit_slot: None,
            with_depth: 0,
            method_name: String::new(),
        }
    }

    /// What the typer bound a node to (borrowed from the class, not from `self`).
    fn binding(&self, id: NodeId) -> Option<&'p Binding> {
        let class: &'p crate::tast::TypedClass = self.ctx.class;
        class.bindings.get(&id)
    }

    fn error(&self, pos: Pos, message: &str) -> Diagnostic {
        Diagnostic::error(Phase::Type, pos, message)
    }

    // ----- small emitters -----

    fn op(&mut self, action: Action<'static>) {
        self.asm.action(action);
    }

    fn push_str(&mut self, text: &str) {
        let value = self.ctx.pool.value(text);
        self.asm.push_one(value);
    }

    fn push_int(&mut self, n: i32) {
        self.asm.push_one(PushValue::Int(n));
    }

    fn push_register(&mut self, r: u8) {
        self.asm.push_one(PushValue::Register(r));
    }

    fn get_variable(&mut self, name: &str) {
        self.push_str(name);
        self.op(Action::GetVariable);
    }

    fn push_this(&mut self) {
        match self.this_register {
            Some(r) => self.push_register(r),
            None => self.get_variable("this"),
        }
    }

    /// SWF 6 (Flash Player 6 has no `DefineFunction2`): functions keep everything in
    /// variables, and registers serve only as brief global temporaries.
    fn named_functions(&self) -> bool {
        self.ctx.opts.version <= 6
    }

    /// SWF 6, in a function: the four registers are shared with every function called (a
    /// setter run by SetMember too), so values that must outlive a call go to hidden locals
    /// of the function's own activation instead. `#` can't start an AS2 identifier.
    fn temps_are_variables(&self) -> bool {
        self.in_function && self.named_functions()
    }

    fn temp_variable(register: u8) -> String {
        format!("#t{register}")
    }

    /// Pushes temporary `r` (a register, or at SWF 6 in a function its hidden local).
    fn push_temp(&mut self, r: u8) {
        if self.temps_are_variables() {
            self.get_variable(&Self::temp_variable(r));
        } else {
            self.push_register(r);
        }
    }

    /// SWF 6: the compiled class's own object, which `super` is found from.
    fn push_own_class_member(&mut self, member: &str) {
        let class: &'p crate::tast::TypedClass = self.ctx.class;
        self.push_class(&class.path);
        self.push_str("prototype");
        self.op(Action::GetMember);
        self.push_str(member);
        self.op(Action::GetMember);
    }

    fn push_super(&mut self, pos: Pos) -> R {
        if self.named_super {
            // The superclass prototype, as the class layout wired it.
            self.push_own_class_member("__proto__");
            return Ok(());
        }
        match self.super_register {
            Some(r) => {
                self.push_register(r);
                Ok(())
            }
            None => Err(self.error(pos, "super is not available here")),
        }
    }

    /// Reaches a class object through its dotted path: `a` GetVariable, `b` GetMember, ...
    /// A package name hidden by a local is reached through `_global` instead.
    pub fn push_class(&mut self, path: &TypePath) {
        let mut segments = path.package.iter().chain(std::iter::once(&path.name));
        let first = segments.next().map(String::as_str).unwrap_or_default();
        if self.locals.contains_key(first) && !path.package.is_empty() {
            self.get_variable("_global");
            self.push_str(first);
            self.op(Action::GetMember);
        } else {
            self.get_variable(first);
        }
        for segment in segments {
            self.push_str(segment);
            self.op(Action::GetMember);
        }
    }

    fn alloc_temp(&mut self) -> Option<u8> {
        if let Some(r) = self.free_temps.pop() {
            return Some(r);
        }
        if self.in_function && self.next_register < 255 {
            let r = self.next_register;
            self.next_register += 1;
            self.max_register = self.max_register.max(r);
            return Some(r);
        }
        None
    }

    fn free_temp(&mut self, r: u8) {
        self.free_temps.push(r);
    }

    // ----- functions -----

    /// Compiles a function to its `DefineFunction2` (not yet emitted).
    pub fn function_code(&mut self, function: &Function, kind: FunctionKind, name: &str) -> Result<FunctionCode, Diagnostic> {
        let class: &'p crate::tast::TypedClass = self.ctx.class;
        let mut facts = scope::analyze(function, &class.bindings);
        let auto_super = matches!(kind, FunctionKind::Constructor { has_superclass: true }) && !facts.uses_super;
        if auto_super {
            facts.uses_super = true;
        }
        if matches!(kind, FunctionKind::Setter { .. }) {
            facts.uses_this = true;
        }
        let method_name = if matches!(kind, FunctionKind::Closure) { self.method_name.clone() } else { name.to_string() };
        let mut inner = FnGen {
            ctx: &mut *self.ctx,
            asm: Assembler::new(),
            locals: HashMap::new(),
            this_register: None,
            super_register: None,
            arguments_register: None,
            in_function: true,
            named_super: false,
            next_register: 1,
            max_register: 0,
            free_temps: Vec::new(),
            flows: Vec::new(),
            blocks: Vec::new(),
            exit_targets: Vec::new(),
            exit_slot: None,
            with_depth: 0,
            method_name,
        };
        let (params, flags) = inner.allocate(function, &facts);
        if auto_super {
            inner.super_call(&[], function.pos, false)?;
        }
        inner.hoisted_functions(&facts)?;
        if let Some(body) = &function.body {
            inner.block(body)?;
        }
        if let FunctionKind::Setter { property } = kind {
            // return this.__get__name();
            inner.push_int(0);
            inner.push_this();
            inner.push_str(&format!("__get__{property}"));
            inner.op(Action::CallMethod);
            inner.op(Action::Return);
        }
        let register_count = inner.max_register.max(inner.next_register.saturating_sub(1)) + 1;
        let style = if inner.named_functions() { FunctionStyle::Named } else { FunctionStyle::Registers };
        let body = inner.asm.finish(false).map_err(|_| inner.ctx.too_large())?;
        Ok(FunctionCode { style, params, register_count, flags, body })
    }

    /// Preloads, parameters and locals into registers (or variables when captured).
    fn allocate(&mut self, function: &Function, facts: &FunctionFacts) -> (Vec<(String, Option<NonZeroU8>)>, FunctionFlags) {
        if self.named_functions() {
            return self.allocate_named(function, facts);
        }
        let mut flags = FunctionFlags::empty();
        let uses_arguments = facts.uses_arguments && !facts.declares("arguments");
        for (used, preload, suppress, slot) in [
            (facts.uses_this, FunctionFlags::PRELOAD_THIS, FunctionFlags::SUPPRESS_THIS, 0),
            (uses_arguments, FunctionFlags::PRELOAD_ARGUMENTS, FunctionFlags::SUPPRESS_ARGUMENTS, 1),
            (facts.uses_super, FunctionFlags::PRELOAD_SUPER, FunctionFlags::SUPPRESS_SUPER, 2),
        ] {
            if used {
                flags |= preload;
                let r = self.take_register();
                match slot {
                    0 => self.this_register = Some(r),
                    1 => self.arguments_register = Some(r),
                    _ => self.super_register = Some(r),
                }
            } else {
                flags |= suppress;
            }
        }
        let mut params = Vec::new();
        for param in &function.params {
            let storage = self.local_storage(&param.name, facts);
            let register = match storage {
                Storage::Register(r) => NonZeroU8::new(r),
                Storage::Variable => None,
            };
            params.push((param.name.clone(), register));
        }
        for local in &facts.locals {
            if !self.locals.contains_key(local) {
                self.local_storage(local, facts);
            }
        }
        (params, flags)
    }

    /// SWF 6: parameters and locals are variables of the activation; `this` and
    /// `arguments` are read with GetVariable, `super` through the class.
    fn allocate_named(&mut self, function: &Function, facts: &FunctionFacts) -> (Vec<(String, Option<NonZeroU8>)>, FunctionFlags) {
        self.named_super = facts.uses_super;
        for local in &facts.locals {
            self.locals.insert(local.clone(), Storage::Variable);
        }
        let params = function.params.iter().map(|p| (p.name.clone(), None)).collect();
        (params, FunctionFlags::empty())
    }

    fn take_register(&mut self) -> u8 {
        let r = self.next_register;
        self.next_register += 1;
        self.max_register = self.max_register.max(r);
        r
    }

    fn local_storage(&mut self, name: &str, facts: &FunctionFacts) -> Storage {
        // A closure must share the variable; inside `with`, the name must go through the scope chain.
        let in_variable = facts.captured.contains(name) || facts.uses_with;
        let storage = if in_variable || self.next_register >= MAX_LOCAL_REGISTER {
            Storage::Variable
        } else {
            Storage::Register(self.take_register())
        };
        self.locals.insert(name.to_string(), storage);
        storage
    }

    /// Local function statements are defined before the body runs.
    fn hoisted_functions(&mut self, facts: &FunctionFacts) -> R {
        for function in &facts.function_statements {
            let Some(name) = &function.name else { continue };
            let target = self.local_target(name);
            let code = self.function_code(function, FunctionKind::Closure, name)?;
            self.declare_with(&target, name, |g| {
                g.asm.function(code);
                Ok(())
            })?;
        }
        Ok(())
    }

    fn local_target(&self, name: &str) -> Target<'static> {
        match self.locals.get(name) {
            Some(Storage::Register(r)) => Target::Register(*r),
            _ => Target::Variable(name.to_string()),
        }
    }

    /// `var name = value`: a register store, or DefineLocal so the variable is the function's own.
    fn declare_with(&mut self, target: &Target, name: &str, value: impl FnOnce(&mut Self) -> R) -> R {
        match target {
            Target::Register(r) => {
                value(self)?;
                self.asm.store_register(*r);
                self.op(Action::Pop);
            }
            _ => {
                self.push_str(name);
                value(self)?;
                self.op(Action::DefineLocal);
            }
        }
        Ok(())
    }

    // ----- statements -----

    pub fn block(&mut self, block: &Block) -> R {
        block.stmts.iter().try_for_each(|s| self.stmt(s))
    }

    fn stmt(&mut self, stmt: &Stmt) -> R {
        match &stmt.kind {
            StmtKind::Empty | StmtKind::Function(_) => Ok(()),
            StmtKind::Var(decls) => {
                for decl in decls {
                    self.var_decl(&decl.name, decl.init.as_ref())?;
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
                self.require_swf7(stmt.pos, "throw")?;
                self.expr(e, true)?;
                self.op(Action::Throw);
                Ok(())
            }
            StmtKind::Try { body, catches, finally } => {
                self.require_swf7(stmt.pos, "try/catch/finally")?;
                self.try_stmt(body, catches, finally.as_ref())
            }
            StmtKind::With { object, body } => self.with_stmt(object, body),
        }
    }

    /// Flash Player 6 has no Try and Throw actions: a construct needing them is refused.
    fn require_swf7(&self, pos: Pos, construct: &str) -> R {
        if self.named_functions() {
            return Err(self.error(pos, &format!("{construct} is not supported by Flash Player 6 (use -version 7 or higher)")));
        }
        Ok(())
    }

    fn var_decl(&mut self, name: &str, init: Option<&Expr>) -> R {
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
        self.expr(cond, true)?;
        self.op(Action::Not);
        self.asm.jump_if(else_label);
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

    fn while_stmt(&mut self, cond: &Expr, body: &Stmt) -> R {
        let start = self.asm.new_label();
        let end = self.open_flow(FlowKind::Loop, Some(start));
        self.asm.place(start);
        self.expr(cond, true)?;
        self.op(Action::Not);
        self.asm.jump_if(end);
        self.stmt(body)?;
        self.asm.jump(start);
        self.close_flow();
        self.asm.place(end);
        Ok(())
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
                    self.var_decl(&decl.name, decl.init.as_ref())?;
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
            self.expr(cond, true)?;
            self.op(Action::Not);
            self.asm.jump_if(end);
        }
        self.stmt(body)?;
        self.asm.jump(next);
        self.close_flow();
        self.asm.place(end);
        Ok(())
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

    fn break_stmt(&mut self, pos: Pos) -> R {
        let Some(flow) = self.flows.last_mut() else {
            return Err(self.error(pos, "break outside a loop or switch"));
        };
        flow.broken = true;
        let (label, blocks_open) = (flow.break_label, flow.blocks_open);
        self.jump_out(label, blocks_open);
        Ok(())
    }

    fn continue_stmt(&mut self, pos: Pos) -> R {
        // The innermost loop is continued: no for-in lies between, so nothing is left to pop.
        match self.flows.iter().rev().find_map(|f| f.continue_label.map(|label| (label, f.blocks_open))) {
            Some((label, blocks_open)) => {
                self.jump_out(label, blocks_open);
                Ok(())
            }
            None => Err(self.error(pos, "continue outside a loop")),
        }
    }

    /// Jumps to `target`, where `blocks_open` Try/With blocks are open: directly when no
    /// more are open here, else through the exit code and the end of the innermost block.
    fn jump_out(&mut self, target: Label, blocks_open: usize) {
        if self.blocks.len() <= blocks_open {
            self.asm.jump(target);
            return;
        }
        let code = self.exit_code(target);
        self.set_exit_slot(code);
        let exit = BlockExit { code, target, blocks_open };
        let innermost = self.blocks.last_mut().expect("a block is open");
        if !innermost.exits.contains(&exit) {
            innermost.exits.push(exit);
        }
        let exit_label = innermost.exit_label;
        self.asm.jump(exit_label);
    }

    fn exit_code(&mut self, target: Label) -> i32 {
        let index = match self.exit_targets.iter().position(|t| *t == target) {
            Some(index) => index,
            None => {
                self.exit_targets.push(target);
                self.exit_targets.len() - 1
            }
        };
        index as i32 + 1
    }

    /// A register of the function's own (never shared with temporaries, so it holds no
    /// stale value), or at SWF 6 and at top level a hidden local.
    fn exit_slot(&mut self) -> ExitSlot {
        if let Some(slot) = self.exit_slot {
            return slot;
        }
        let slot = if self.in_function && !self.named_functions() && self.next_register < 255 {
            let r = self.next_register;
            self.next_register += 1;
            self.max_register = self.max_register.max(r);
            ExitSlot::Register(r)
        } else {
            ExitSlot::Variable
        };
        self.exit_slot = Some(slot);
        slot
    }

    fn set_exit_slot(&mut self, code: i32) {
        match self.exit_slot() {
            ExitSlot::Register(r) => {
                self.push_int(code);
                self.asm.store_register(r);
                self.op(Action::Pop);
            }
            ExitSlot::Variable => {
                self.push_str(EXIT_CODE);
                self.push_int(code);
                self.op(Action::DefineLocal);
            }
        }
    }

    /// Pushes whether the exit code is `code`.
    fn test_exit_slot(&mut self, code: i32) {
        match self.exit_slot() {
            ExitSlot::Register(r) => self.push_register(r),
            ExitSlot::Variable => self.get_variable(EXIT_CODE),
        }
        self.push_int(code);
        self.op(Action::StrictEquals);
    }

    fn open_block(&mut self, exit_label: Label) {
        self.blocks.push(OpenBlock { exit_label, exits: Vec::new() });
    }

    /// Exits from the body compiled next (a catch or finally body) end it at `exit_label`.
    fn set_block_exit(&mut self, exit_label: Label) {
        self.blocks.last_mut().expect("a block is open").exit_label = exit_label;
    }

    /// Right after a Try/With action: every exit taken inside it goes on, to its target
    /// (clearing the code, so that normal completion later takes no exit) or to the end of
    /// the enclosing block. Nothing is emitted when no exit was taken.
    fn close_block(&mut self) {
        let block = self.blocks.pop().expect("a block is open");
        for exit in block.exits {
            if exit.blocks_open == self.blocks.len() {
                let skip = self.asm.new_label();
                self.test_exit_slot(exit.code);
                self.op(Action::Not);
                self.asm.jump_if(skip);
                self.set_exit_slot(0);
                self.asm.jump(exit.target);
                self.asm.place(skip);
            } else {
                self.test_exit_slot(exit.code);
                let enclosing = self.blocks.last_mut().expect("the exit's blocks are open");
                if !enclosing.exits.contains(&exit) {
                    enclosing.exits.push(exit);
                }
                let exit_label = enclosing.exit_label;
                self.asm.jump_if(exit_label);
            }
        }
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
                    self.push_class(&ty.path);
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
        self.with_depth += 1;
        self.open_block(end);
        let result = self.stmt(body);
        self.with_depth -= 1;
        self.asm.place(end);
        self.close_block();
        result
    }

    // ----- expressions -----

    /// Generates `e`; with `want` it leaves exactly one value on the stack, else none.
    pub fn expr(&mut self, e: &Expr, want: bool) -> R {
        match &e.kind {
            ExprKind::Assign { op, target, value } => return self.assign_expr(*op, target, value, want),
            ExprKind::Update { op, prefix, target } => return self.update(*op, *prefix, target, want),
            ExprKind::Call(callee, args) => return self.call(callee, args, e.pos, want),
            ExprKind::Paren(inner) => return self.expr(inner, want),
            ExprKind::Sequence(items) => return self.sequence(items, want),
            _ => {}
        }
        self.value(e)?;
        if !want {
            self.op(Action::Pop);
        }
        Ok(())
    }

    fn sequence(&mut self, items: &[Expr], want: bool) -> R {
        for (i, item) in items.iter().enumerate() {
            self.expr(item, want && i + 1 == items.len())?;
        }
        if items.is_empty() && want {
            self.asm.push_one(PushValue::Undefined);
        }
        Ok(())
    }

    /// Pushes the value of an expression.
    fn value(&mut self, e: &Expr) -> R {
        match &e.kind {
            ExprKind::Int(n) => self.push_int(*n),
            ExprKind::Float(f) => self.asm.push_one(PushValue::Double(*f)),
            ExprKind::String(s) => self.push_str(s),
            ExprKind::Bool(b) => self.asm.push_one(PushValue::Bool(*b)),
            ExprKind::Null => self.asm.push_one(PushValue::Null),
            ExprKind::Undefined => self.asm.push_one(PushValue::Undefined),
            ExprKind::This => self.push_this(),
            ExprKind::Super => self.push_super(e.pos)?,
            ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..) => {
                if let Some(Binding::Class(path)) = self.binding(e.id) {
                    let path = path.clone();
                    self.push_class(&path);
                } else {
                    let target = self.target(e)?;
                    self.get(&target)?;
                }
            }
            ExprKind::New(callee, args) => self.new_expr(callee, args)?,
            ExprKind::Unary(op, operand) => self.unary(*op, operand, e.pos)?,
            ExprKind::Binary(op, a, b) => self.binary(*op, a, b, e.pos)?,
            ExprKind::Conditional(c, a, b) => {
                let then_label = self.asm.new_label();
                let end = self.asm.new_label();
                self.expr(c, true)?;
                self.asm.jump_if(then_label);
                self.expr(b, true)?;
                self.asm.jump(end);
                self.asm.place(then_label);
                self.expr(a, true)?;
                self.asm.place(end);
            }
            ExprKind::Array(items) => {
                for item in items.iter().rev() {
                    self.expr(item, true)?;
                }
                self.push_int(items.len() as i32);
                self.op(Action::InitArray);
            }
            ExprKind::Object(fields) => {
                for (key, value) in fields {
                    self.push_str(key);
                    self.expr(value, true)?;
                }
                self.push_int(fields.len() as i32);
                self.op(Action::InitObject);
            }
            ExprKind::Function(function) => {
                let code = self.function_code(function, FunctionKind::Closure, "")?;
                self.asm.function(code);
            }
            ExprKind::Assign { .. } | ExprKind::Update { .. } | ExprKind::Call(..) | ExprKind::Paren(_) | ExprKind::Sequence(_) => {
                self.expr(e, true)?
            }
        }
        Ok(())
    }

    // ----- names and targets -----

    /// What an identifier, field or index expression designates.
    fn target<'e>(&self, e: &'e Expr) -> Result<Target<'e>, Diagnostic> {
        match &e.kind {
            ExprKind::Ident(name) => Ok(self.ident_target(e, name)),
            ExprKind::Field(object, name) if self.is_super_accessor(object, name) => Ok(Target::SuperAccessor(name.clone())),
            ExprKind::Field(object, name) => Ok(Target::Property(self.object_of(object), Key::Name(name.clone()))),
            ExprKind::Index(object, key) => Ok(Target::Property(self.object_of(object), Key::Expr(key))),
            ExprKind::Paren(inner) => self.target(inner),
            _ => Err(self.error(e.pos, "Invalid assignment target")),
        }
    }

    /// As MTASC: only `super` itself (not parenthesised), only the direct superclass's accessors.
    fn is_super_accessor(&self, object: &Expr, name: &str) -> bool {
        matches!(object.kind, ExprKind::Super) && self.ctx.class.super_accessors.iter().any(|n| n == name)
    }

    fn object_of<'e>(&self, object: &'e Expr) -> Obj<'e> {
        match &object.kind {
            ExprKind::This => Obj::This,
            ExprKind::Super => Obj::Super,
            _ => match self.binding(object.id) {
                Some(Binding::Class(path)) => Obj::Class(path.clone()),
                _ => Obj::Expr(object),
            },
        }
    }

    fn ident_target(&self, e: &Expr, name: &str) -> Target<'static> {
        if let Some(storage) = self.locals.get(name) {
            return match storage {
                Storage::Register(r) => Target::Register(*r),
                Storage::Variable => Target::Variable(name.to_string()),
            };
        }
        if let (Some(r), "arguments") = (self.arguments_register, name) {
            return Target::Register(r);
        }
        if self.with_depth > 0 {
            // Inside `with`, names are looked up through the scope chain, object first.
            return Target::Variable(name.to_string());
        }
        match self.binding(e.id) {
            Some(Binding::Member(member)) => Target::Property(Obj::This, Key::Name(member.clone())),
            Some(Binding::Static { class, name }) => Target::Property(Obj::Class(class.clone()), Key::Name(name.clone())),
            Some(Binding::Class(path)) if !path.package.is_empty() => {
                let mut package = path.package.clone();
                let last = package.pop().unwrap_or_default();
                Target::Property(Obj::Class(TypePath { package, name: last }), Key::Name(path.name.clone()))
            }
            _ => Target::Variable(name.to_string()),
        }
    }

    fn push_object(&mut self, object: &Obj, pos: Pos) -> R {
        match object {
            Obj::This => self.push_this(),
            Obj::Super => self.push_super(pos)?,
            Obj::Class(path) => self.push_class(path),
            Obj::Register(r) => self.push_temp(*r),
            Obj::Expr(e) => self.expr(e, true)?,
        }
        Ok(())
    }

    fn push_key(&mut self, key: &Key) -> R {
        match key {
            Key::Name(name) => self.push_str(name),
            Key::Register(r) => self.push_temp(*r),
            Key::Expr(e) => self.expr(e, true)?,
        }
        Ok(())
    }

    fn get(&mut self, target: &Target) -> R {
        match target {
            Target::Register(r) => self.push_register(*r),
            Target::Variable(name) => self.get_variable(name),
            Target::Property(object, key) => {
                self.push_object(object, Pos::new(self.ctx.class.file, 0, 0))?;
                self.push_key(key)?;
                self.op(Action::GetMember);
            }
            Target::SuperAccessor(name) => self.call_super_accessor(&format!("__get__{name}"), false)?,
        }
        Ok(())
    }

    /// Calls the superclass's accessor function on `this`, with the value on the stack
    /// as its argument when `with_value`; the call's result is left on the stack.
    fn call_super_accessor(&mut self, function: &str, with_value: bool) -> R {
        let argc = i32::from(with_value);
        if self.named_super {
            // SWF 6: C.prototype.__proto__.__get__x.call(this[, value])
            self.push_this();
            self.push_int(argc + 1);
            self.push_own_class_member("__proto__");
            self.push_str(function);
            self.op(Action::GetMember);
            self.push_str("call");
        } else {
            self.push_int(argc);
            self.push_super(Pos::new(self.ctx.class.file, 0, 0))?;
            self.push_str(function);
        }
        self.op(Action::CallMethod);
        Ok(())
    }

    /// Stores the value `value` pushes; with `want` the value stays on the stack.
    fn assign(&mut self, target: &Target, want: bool, value: impl FnOnce(&mut Self) -> R) -> R {
        match target {
            Target::Register(r) => {
                value(self)?;
                self.asm.store_register(*r);
                if !want {
                    self.op(Action::Pop);
                }
                return Ok(());
            }
            Target::SuperAccessor(name) => {
                // As MTASC: the expression's value is what the setter returns (its getter's value).
                value(self)?;
                self.call_super_accessor(&format!("__set__{name}"), true)?;
                if !want {
                    self.op(Action::Pop);
                }
                return Ok(());
            }
            Target::Variable(name) => {
                self.push_str(name);
                value(self)?;
            }
            Target::Property(object, key) => {
                self.push_object(object, Pos::new(self.ctx.class.file, 0, 0))?;
                self.push_key(key)?;
                value(self)?;
            }
        }
        let keep_in_variable = want && self.temps_are_variables();
        if keep_in_variable {
            // A copy in the hidden local: a setter run by the store may use register 0.
            self.op(Action::PushDuplicate);
            self.push_str(ASSIGNED_VALUE);
            self.op(Action::StackSwap);
            self.op(Action::DefineLocal);
        } else if want {
            self.asm.store_register(SCRATCH);
        }
        self.op(if matches!(target, Target::Variable(_)) { Action::SetVariable } else { Action::SetMember });
        if keep_in_variable {
            self.get_variable(ASSIGNED_VALUE);
        } else if want {
            self.push_register(SCRATCH);
        }
        Ok(())
    }

    /// Makes a target cheap to evaluate twice: object and key expressions with possible
    /// side effects go to temporary registers first. Returns the registers to free.
    fn settle<'e>(&mut self, target: Target<'e>) -> Result<(Target<'e>, Vec<u8>), Diagnostic> {
        let Target::Property(object, key) = target else { return Ok((target, Vec::new())) };
        let mut temps = Vec::new();
        let object = match object {
            Obj::Expr(e) => match self.spill(e, &mut temps)? {
                Some(r) => Obj::Register(r),
                None => Obj::Expr(e),
            },
            other => other,
        };
        let key = match key {
            Key::Expr(e) => match self.spill(e, &mut temps)? {
                Some(r) => Key::Register(r),
                None => Key::Expr(e),
            },
            other => other,
        };
        Ok((Target::Property(object, key), temps))
    }

    /// Evaluates `e` into a free temporary register (added to `temps`) when it may
    /// have side effects; None when it is pure or no register is free, so that it
    /// stays an expression.
    fn spill(&mut self, e: &Expr, temps: &mut Vec<u8>) -> Result<Option<u8>, Diagnostic> {
        if is_pure(e) {
            return Ok(None);
        }
        let Some(r) = self.alloc_temp() else { return Ok(None) };
        if self.temps_are_variables() {
            self.push_str(&Self::temp_variable(r));
            self.expr(e, true)?;
            self.op(Action::DefineLocal);
        } else {
            self.expr(e, true)?;
            self.asm.store_register(r);
            self.op(Action::Pop);
        }
        temps.push(r);
        Ok(Some(r))
    }

    fn assign_expr(&mut self, op: Option<BinaryOp>, target: &Expr, value: &Expr, want: bool) -> R {
        let place = self.target(target)?;
        match op {
            None => self.assign(&place, want, |g| g.expr(value, true)),
            Some(op) => {
                let (place, temps) = self.settle(place)?;
                let result = self.assign(&place, want, |g| {
                    g.get(&place)?;
                    g.expr(value, true)?;
                    g.binary_action(op, target.pos)
                });
                temps.into_iter().rev().for_each(|t| self.free_temp(t));
                result
            }
        }
    }

    fn update(&mut self, op: UpdateOp, prefix: bool, target: &Expr, want: bool) -> R {
        let place = self.target(target)?;
        let (place, temps) = self.settle(place)?;
        let step = if op == UpdateOp::Increment { Action::Increment } else { Action::Decrement };
        if want && !prefix {
            // The old value, converted to a number as ++ does, stays under the update.
            self.get(&place)?;
            self.op(Action::ToNumber);
        }
        self.assign(&place, want && prefix, |g| {
            g.get(&place)?;
            g.op(step);
            Ok(())
        })?;
        temps.into_iter().rev().for_each(|t| self.free_temp(t));
        Ok(())
    }

    // ----- operators -----

    fn unary(&mut self, op: UnaryOp, operand: &Expr, pos: Pos) -> R {
        match op {
            UnaryOp::Neg => match &operand.kind {
                ExprKind::Int(n) if *n != i32::MIN && *n != 0 => self.push_int(-n),
                ExprKind::Int(0) => self.asm.push_one(PushValue::Double(-0.0)),
                ExprKind::Float(f) => self.asm.push_one(PushValue::Double(-f)),
                _ => {
                    self.push_int(0);
                    self.expr(operand, true)?;
                    self.op(Action::Subtract);
                }
            },
            UnaryOp::Plus => {
                self.expr(operand, true)?;
                self.op(Action::ToNumber);
            }
            UnaryOp::Not => {
                self.expr(operand, true)?;
                self.op(Action::Not);
            }
            UnaryOp::BitNot => {
                self.expr(operand, true)?;
                self.push_int(-1);
                self.op(Action::BitXor);
            }
            UnaryOp::TypeOf => {
                self.expr(operand, true)?;
                self.op(Action::TypeOf);
            }
            UnaryOp::Void => {
                self.expr(operand, false)?;
                self.asm.push_one(PushValue::Undefined);
            }
            UnaryOp::Delete => self.delete(operand, pos)?,
        }
        Ok(())
    }

    fn delete(&mut self, operand: &Expr, pos: Pos) -> R {
        let inner = strip_parens(operand);
        match &inner.kind {
            ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..) => match self.target(inner)? {
                // A register is no property: nothing is deleted.
                Target::Register(_) => self.asm.push_one(PushValue::Bool(false)),
                Target::Variable(name) => {
                    self.push_str(&name);
                    self.op(Action::Delete2);
                }
                Target::Property(object, key) => {
                    self.push_object(&object, pos)?;
                    self.push_key(&key)?;
                    self.op(Action::Delete);
                }
                Target::SuperAccessor(name) => {
                    self.push_super(pos)?;
                    self.push_str(&name);
                    self.op(Action::Delete);
                }
            },
            _ => {
                self.expr(inner, false)?;
                self.asm.push_one(PushValue::Bool(true));
            }
        }
        Ok(())
    }

    fn binary(&mut self, op: BinaryOp, a: &Expr, b: &Expr, pos: Pos) -> R {
        match op {
            BinaryOp::And | BinaryOp::Or => {
                let end = self.asm.new_label();
                self.expr(a, true)?;
                self.op(Action::PushDuplicate);
                if op == BinaryOp::And {
                    self.op(Action::Not);
                }
                self.asm.jump_if(end);
                self.op(Action::Pop);
                self.expr(b, true)?;
                self.asm.place(end);
                Ok(())
            }
            _ => {
                self.expr(a, true)?;
                self.expr(b, true)?;
                self.binary_action(op, pos)
            }
        }
    }

    /// The actions of a binary operator whose operands are on the stack.
    fn binary_action(&mut self, op: BinaryOp, pos: Pos) -> R {
        let (action, negate) = match op {
            BinaryOp::Add => (Action::Add2, false),
            BinaryOp::Sub => (Action::Subtract, false),
            BinaryOp::Mul => (Action::Multiply, false),
            BinaryOp::Div => (Action::Divide, false),
            BinaryOp::Mod => (Action::Modulo, false),
            BinaryOp::Shl => (Action::BitLShift, false),
            BinaryOp::Shr => (Action::BitRShift, false),
            BinaryOp::UShr => (Action::BitURShift, false),
            BinaryOp::BitAnd => (Action::BitAnd, false),
            BinaryOp::BitOr => (Action::BitOr, false),
            BinaryOp::BitXor => (Action::BitXor, false),
            BinaryOp::Eq => (Action::Equals2, false),
            BinaryOp::NotEq => (Action::Equals2, true),
            BinaryOp::StrictEq => (Action::StrictEquals, false),
            BinaryOp::StrictNotEq => (Action::StrictEquals, true),
            BinaryOp::Lt => (Action::Less2, false),
            BinaryOp::GtEq => (Action::Less2, true),
            BinaryOp::Gt => (Action::Greater, false),
            BinaryOp::LtEq => (Action::Greater, true),
            BinaryOp::InstanceOf => (Action::InstanceOf, false),
            BinaryOp::And | BinaryOp::Or | BinaryOp::In => {
                return Err(self.error(pos, "This operator is not supported by Flash 8"));
            }
        };
        self.op(action);
        if negate {
            self.op(Action::Not);
        }
        Ok(())
    }

    // ----- calls -----

    fn push_args(&mut self, args: &[Expr]) -> R {
        for arg in args.iter().rev() {
            self.expr(arg, true)?;
        }
        self.push_int(args.len() as i32);
        Ok(())
    }

    fn call(&mut self, callee: &Expr, args: &[Expr], pos: Pos, want: bool) -> R {
        let callee = strip_parens(callee);
        if let Some(done) = self.special_call(callee, args, pos, want)? {
            return Ok(done);
        }
        match &callee.kind {
            ExprKind::Super => return self.super_call(args, pos, want),
            ExprKind::Field(object, name) if matches!(object.kind, ExprKind::Super) && self.named_super => {
                self.super_method_call_named(name, args)?;
            }
            ExprKind::Field(object, name) if matches!(object.kind, ExprKind::Super) => {
                self.push_args(args)?;
                self.push_super(pos)?;
                self.push_str(name);
                self.op(Action::CallMethod);
            }
            _ if matches!(self.binding(callee.id), Some(Binding::Class(_))) && args.len() == 1 => {
                let Some(Binding::Class(path)) = self.binding(callee.id).cloned() else { unreachable!() };
                self.cast(&path, &args[0])?;
            }
            ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..) => {
                let target = match self.binding(callee.id) {
                    Some(Binding::Class(path)) => class_as_target(path),
                    _ => self.target(callee)?,
                };
                self.push_args(args)?;
                match target {
                    Target::Register(r) => {
                        self.push_register(r);
                        self.asm.push_one(PushValue::Undefined);
                        self.op(Action::CallMethod);
                    }
                    Target::Variable(name) => {
                        self.push_str(&name);
                        self.op(Action::CallFunction);
                    }
                    Target::Property(object, key) => {
                        self.push_object(&object, pos)?;
                        self.push_key(&key)?;
                        self.op(Action::CallMethod);
                    }
                    // Not reached (`super.name(...)` is a super method call), kept total.
                    accessor @ Target::SuperAccessor(_) => {
                        self.get(&accessor)?;
                        self.asm.push_one(PushValue::Undefined);
                        self.op(Action::CallMethod);
                    }
                }
            }
            _ => {
                self.push_args(args)?;
                self.expr(callee, true)?;
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::CallMethod);
            }
        }
        if !want {
            self.op(Action::Pop);
        }
        Ok(())
    }

    /// `super(args)`: the superclass constructor called on `this`.
    fn super_call(&mut self, args: &[Expr], pos: Pos, want: bool) -> R {
        if self.named_super {
            // SWF 6: C.prototype.__constructor__.call(this, args...)
            self.push_args_then_this(args)?;
            self.push_own_class_member("__constructor__");
            self.push_str("call");
            self.op(Action::CallMethod);
            if !want {
                self.op(Action::Pop);
            }
            return Ok(());
        }
        self.push_args(args)?;
        self.push_super(pos)?;
        self.asm.push_one(PushValue::Undefined);
        self.op(Action::CallMethod);
        if !want {
            self.op(Action::Pop);
        }
        Ok(())
    }

    /// SWF 6: `super.name(args)` as C.prototype.__proto__.name.call(this, args...).
    fn super_method_call_named(&mut self, name: &str, args: &[Expr]) -> R {
        self.push_args_then_this(args)?;
        self.push_own_class_member("__proto__");
        self.push_str(name);
        self.op(Action::GetMember);
        self.push_str("call");
        self.op(Action::CallMethod);
        Ok(())
    }

    /// The arguments of `f.call(this, args...)`: the args reversed, `this`, their count.
    fn push_args_then_this(&mut self, args: &[Expr]) -> R {
        for arg in args.iter().rev() {
            self.expr(arg, true)?;
        }
        self.push_this();
        self.push_int(args.len() as i32 + 1);
        Ok(())
    }

    /// `Type(value)`: conversions for the primitive types, CastOp for classes.
    fn cast(&mut self, path: &TypePath, value: &Expr) -> R {
        let primitive = if path.package.is_empty() { Some(path.name.as_str()) } else { None };
        match primitive {
            Some("String") => {
                self.expr(value, true)?;
                self.op(Action::ToString);
            }
            Some("Number") => {
                self.expr(value, true)?;
                self.op(Action::ToNumber);
            }
            Some("Boolean") => {
                self.expr(value, true)?;
                self.op(Action::Not);
                self.op(Action::Not);
            }
            // Flash 6 has no CastOp: the value passes unchanged.
            _ if self.ctx.opts.version <= 6 => self.expr(value, true)?,
            _ => {
                self.push_class(path);
                self.expr(value, true)?;
                self.op(Action::CastOp);
            }
        }
        Ok(())
    }

    fn new_expr(&mut self, callee: &Expr, args: &[Expr]) -> R {
        let callee = strip_parens(callee);
        let target = match (&callee.kind, self.binding(callee.id)) {
            (_, Some(Binding::Class(path))) => Some(class_as_target(path)),
            (ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..), _) => Some(self.target(callee)?),
            _ => None,
        };
        self.push_args(args)?;
        match target {
            Some(Target::Variable(name)) => {
                self.push_str(&name);
                self.op(Action::NewObject);
            }
            Some(Target::Register(r)) => {
                self.push_register(r);
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::NewMethod);
            }
            Some(Target::Property(object, key)) => {
                self.push_object(&object, callee.pos)?;
                self.push_key(&key)?;
                self.op(Action::NewMethod);
            }
            // `new super.name()`: the getter's value is constructed.
            Some(accessor @ Target::SuperAccessor(_)) => {
                self.get(&accessor)?;
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::NewMethod);
            }
            None => {
                self.expr(callee, true)?;
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::NewMethod);
            }
        }
        Ok(())
    }

    /// The top-level functions MTASC compiles to dedicated actions. `Some(())` when handled.
    fn special_call(&mut self, callee: &Expr, args: &[Expr], pos: Pos, want: bool) -> Result<Option<()>, Diagnostic> {
        let ExprKind::Ident(name) = &callee.kind else { return Ok(None) };
        if self.locals.contains_key(name) || !matches!(self.binding(callee.id), None | Some(Binding::Global(_))) {
            return Ok(None);
        }
        let one = |g: &mut Self, action: Action<'static>| -> R {
            g.expr(&args[0], true)?;
            g.op(action);
            Ok(())
        };
        let leaves_value = match (name.as_str(), args.len()) {
            ("trace", _) => return self.trace(args, pos, want).map(Some),
            ("typeof", 1) => one(self, Action::TypeOf).map(|_| true)?,
            ("chr", 1) => one(self, Action::AsciiToChar).map(|_| true)?,
            ("ord", 1) => one(self, Action::CharToAscii).map(|_| true)?,
            ("int", 1) => one(self, Action::ToInteger).map(|_| true)?,
            ("string", 1) => one(self, Action::ToString).map(|_| true)?,
            ("random", 1) => one(self, Action::RandomNumber).map(|_| true)?,
            ("eval", 1) => one(self, Action::GetVariable).map(|_| true)?,
            ("targetPath", 1) => one(self, Action::TargetPath).map(|_| true)?,
            ("getTimer", 0) => {
                self.op(Action::GetTime);
                true
            }
            ("getVersion", 0) => {
                self.get_variable("/:$version");
                true
            }
            ("stopAllSounds", 0) => {
                self.op(Action::StopSounds);
                false
            }
            ("instanceof", 2) => {
                self.expr(&args[0], true)?;
                self.expr(&args[1], true)?;
                self.op(Action::InstanceOf);
                true
            }
            ("fscommand", 1 | 2) => {
                self.push_str("FSCommand:");
                self.expr(&args[0], true)?;
                self.op(Action::StringAdd);
                match args.get(1) {
                    Some(arg) => self.expr(arg, true)?,
                    None => self.push_str(""),
                }
                self.asm.raw(0x9A, vec![0]);
                false
            }
            ("getURL" | "loadMovie" | "loadVariables", _) => {
                self.get_url(name, args, pos)?;
                false
            }
            _ => return Ok(None),
        };
        match (leaves_value, want) {
            (true, false) => self.op(Action::Pop),
            (false, true) => self.asm.push_one(PushValue::Undefined),
            _ => {}
        }
        Ok(Some(()))
    }

    fn get_url(&mut self, name: &str, args: &[Expr], pos: Pos) -> R {
        match args {
            [url] if name == "getURL" => {
                self.expr(url, true)?;
                self.push_str("_self");
            }
            [url, target, ..] => {
                self.expr(url, true)?;
                self.expr(target, true)?;
            }
            _ => return Err(self.error(pos, "Malformed expression")),
        }
        let method = match args.get(2).map(|a| &strip_parens(a).kind) {
            None => 0,
            Some(ExprKind::String(m)) if m.eq_ignore_ascii_case("GET") => 1,
            Some(ExprKind::String(m)) if m.eq_ignore_ascii_case("POST") => 2,
            Some(_) => return Err(self.error(pos, "Malformed expression")),
        };
        let kind = match name {
            "loadMovie" => 0x40,
            "loadVariables" => 0xC0,
            _ => 0,
        };
        self.asm.raw(0x9A, vec![kind | method]);
        Ok(())
    }

    /// `trace(x)`: the Trace action, nothing with `-trace no`, or a call to the `-trace`
    /// function with the class, method, file and line appended.
    fn trace(&mut self, args: &[Expr], pos: Pos, want: bool) -> R {
        match self.ctx.opts.trace.clone() {
            TraceMode::Removed => {}
            TraceMode::Action => {
                let [arg] = args else { return Err(self.error(pos, "Malformed expression")) };
                self.expr(arg, true)?;
                self.op(Action::Trace);
            }
            TraceMode::Function(function) => {
                let (file, line) = self.ctx.file_and_line(pos);
                let place = format!("{}::{}", self.ctx.class.path.dotted(), self.method_name);
                self.push_int(line as i32);
                self.push_str(&file);
                self.push_str(&place);
                for arg in args.iter().rev() {
                    self.expr(arg, true)?;
                }
                self.push_int(args.len() as i32 + 3);
                let mut parts: Vec<String> = function.split('.').map(str::to_string).collect();
                let last = parts.pop().unwrap_or_default();
                if parts.is_empty() {
                    self.push_str(&last);
                    self.op(Action::CallFunction);
                } else {
                    let name = parts.pop().unwrap_or_default();
                    self.push_class(&TypePath { package: parts, name });
                    self.push_str(&last);
                    self.op(Action::CallMethod);
                }
                self.op(Action::Pop);
            }
        }
        if want {
            self.asm.push_one(PushValue::Undefined);
        }
        Ok(())
    }
}

/// A class called or constructed: `C` by name, `a.b.C` as member `C` of `a.b`.
fn class_as_target(path: &TypePath) -> Target<'static> {
    if path.package.is_empty() {
        return Target::Variable(path.name.clone());
    }
    let mut package = path.package.clone();
    let last = package.pop().unwrap_or_default();
    Target::Property(Obj::Class(TypePath { package, name: last }), Key::Name(path.name.clone()))
}

/// `catch (e:Object)` and untyped catches take everything.
fn is_catch_all(path: &TypePath) -> bool {
    path.package.is_empty() && path.name == "Object"
}

fn strip_parens(e: &Expr) -> &Expr {
    match &e.kind {
        ExprKind::Paren(inner) => strip_parens(inner),
        _ => e,
    }
}

/// Expressions that may be evaluated twice without changing anything.
fn is_pure(e: &Expr) -> bool {
    strip_parens(e).kind.is_leaf()
}
