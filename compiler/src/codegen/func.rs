//! One function body (or a class's top-level code) to AVM1 actions: the generator, its
//! registers and locals, and function set-up. Statements, block exits, places (name
//! access), expressions and calls are its submodules.

use rustc_hash::FxHashMap;
use std::num::NonZeroU8;

use swf::avm1::types::{Action, FunctionFlags};

use super::asm::{Assembler, FunctionCode, FunctionStyle, Label, PushValue};
use super::BlockCtx;
use crate::ast::{Expr, ExprKind, Function, NodeId};
use crate::error::{Diagnostic, Phase, Pos};
use crate::tast::{Binding, FunctionScope};
use exits::{ExitSlot, OpenBlock};
use place::Target;

mod call;
mod exits;
mod expr;
mod place;
mod stmt;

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

/// Where a local lives: the typer's [`crate::tast::Storage`], with the register's number.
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

/// What a function is, for the code it needs beyond its body.
#[derive(Clone, Copy, PartialEq)]
pub enum FunctionKind<'a> {
    Method,
    /// Setters return the property's new value, read back through the getter.
    Setter { property: &'a str },
    Closure,
}

pub struct FnGen<'c, 'p> {
    pub ctx: &'c mut BlockCtx<'p>,
    pub asm: Assembler,
    locals: FxHashMap<String, Storage>,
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
    /// For `-trace`: the method being compiled (closures keep their method's name).
    method_name: String,
}

impl<'c, 'p> FnGen<'c, 'p> {
    /// Code outside any function: a class's definition and initialisers.
    pub fn top_level(ctx: &'c mut BlockCtx<'p>) -> FnGen<'c, 'p> {
        FnGen::new(ctx, false, String::new())
    }

    /// A generator with nothing allocated yet. In a function, registers are counted from
    /// 1 (0 is scratch); at top level the one free temporary register is kept.
    fn new(ctx: &'c mut BlockCtx<'p>, in_function: bool, method_name: String) -> FnGen<'c, 'p> {
        FnGen {
            ctx,
            asm: Assembler::new(),
            locals: FxHashMap::default(),
            this_register: None,
            super_register: None,
            arguments_register: None,
            in_function,
            named_super: false,
            next_register: if in_function { 1 } else { 0 },
            max_register: 0,
            free_temps: if in_function { Vec::new() } else { vec![TOP_LEVEL_TEMP] },
            flows: Vec::new(),
            blocks: Vec::new(),
            exit_targets: Vec::new(),
            exit_slot: None,
            method_name,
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

    /// SWF 6: the compiled class's own object, which `super` is found from.
    fn push_own_class_member(&mut self, member: &str) {
        let class: &'p crate::tast::TypedClass = self.ctx.class;
        let hidden = class.path.package.first().is_some_and(|root| self.is_variable_local(root));
        self.push_class(&class.path, hidden);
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

    /// Compiles a function to its `DefineFunction2` (not yet emitted), in the scope the
    /// typer gave it.
    pub fn function_code(&mut self, function: &Function, kind: FunctionKind, name: &str) -> Result<FunctionCode, Diagnostic> {
        let class: &'p crate::tast::TypedClass = self.ctx.class;
        let Some(scope) = class.functions.get(&function.pos) else {
            return Err(Diagnostic::error(Phase::Type, function.pos, "internal error: a function the typer did not see"));
        };
        let method_name = if matches!(kind, FunctionKind::Closure) { self.method_name.clone() } else { name.to_string() };
        let mut inner = FnGen::new(&mut *self.ctx, true, method_name);
        let (params, flags) = inner.allocate(function, scope);
        if scope.implicit_super_call {
            inner.super_call(&[], function.pos, false)?;
        }
        inner.hoisted_functions(scope)?;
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

    /// A frame's actions (frame code, `-timeline`), as the Flash 8 IDE wrote them: its
    /// function statements defined first, every `var` and function of the frame a variable
    /// of the timeline (DefineLocal), no register kept between statements.
    pub fn frame_actions(&mut self, frame: &Function) -> R {
        let class: &'p crate::tast::TypedClass = self.ctx.class;
        let Some(scope) = class.functions.get(&frame.pos) else {
            return Err(Diagnostic::error(Phase::Type, frame.pos, "internal error: a frame the typer did not see"));
        };
        for local in &scope.locals {
            self.locals.insert(local.name.clone(), Storage::Variable);
        }
        self.hoisted_functions(scope)?;
        match &frame.body {
            Some(body) => self.block(body),
            None => Ok(()),
        }
    }

    /// Preloads, parameters and locals into registers (or variables, where the typer says).
    fn allocate(&mut self, function: &Function, scope: &FunctionScope) -> (Vec<(String, Option<NonZeroU8>)>, FunctionFlags) {
        if self.named_functions() {
            return self.allocate_named(function, scope);
        }
        let mut flags = FunctionFlags::empty();
        for (used, preload, suppress, slot) in [
            (scope.this, FunctionFlags::PRELOAD_THIS, FunctionFlags::SUPPRESS_THIS, 0),
            (scope.arguments, FunctionFlags::PRELOAD_ARGUMENTS, FunctionFlags::SUPPRESS_ARGUMENTS, 1),
            (scope.super_, FunctionFlags::PRELOAD_SUPER, FunctionFlags::SUPPRESS_SUPER, 2),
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
        let storage_of = |name: &str| scope.local(name).map_or(crate::tast::Storage::Variable, |l| l.storage);
        let mut params = Vec::new();
        // Each parameter its own register, even one named twice, as MTASC.
        for param in &function.params {
            let register = match self.local_storage(&param.name, storage_of(&param.name)) {
                Storage::Register(r) => NonZeroU8::new(r),
                Storage::Variable => None,
            };
            params.push((param.name.clone(), register));
        }
        for local in &scope.locals {
            if !self.locals.contains_key(&local.name) {
                self.local_storage(&local.name, local.storage);
            }
        }
        (params, flags)
    }

    /// SWF 6: parameters and locals are variables of the activation; `this` and
    /// `arguments` are read with GetVariable, `super` through the class.
    fn allocate_named(&mut self, function: &Function, scope: &FunctionScope) -> (Vec<(String, Option<NonZeroU8>)>, FunctionFlags) {
        self.named_super = scope.super_;
        for local in &scope.locals {
            self.locals.insert(local.name.clone(), Storage::Variable);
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

    fn local_storage(&mut self, name: &str, storage: crate::tast::Storage) -> Storage {
        let storage = if storage == crate::tast::Storage::Variable || self.next_register >= MAX_LOCAL_REGISTER {
            Storage::Variable
        } else {
            Storage::Register(self.take_register())
        };
        self.locals.insert(name.to_string(), storage);
        storage
    }

    /// Whether a local of this function is kept in a variable under `name`, where a lookup
    /// by name finds it: for the class paths the code generator adds itself (SWF 6's
    /// `super`, the `-trace` function), which the typer never bound.
    fn is_variable_local(&self, name: &str) -> bool {
        self.locals.get(name) == Some(&Storage::Variable)
    }

    /// A `var` without a value that starts a new local of a name whose earlier local has
    /// ended: as MTASC, a register of its own from here on, so it starts undefined (and, in
    /// a loop, keeps its own value from one pass to the next). A local kept in a variable
    /// stays the function's one variable, as MTASC's DefineLocal2 leaves it. At SWF 6,
    /// where locals are variables, it is reset to undefined where it is declared.
    pub(super) fn renew_local(&mut self, name: &str) -> R {
        match self.locals.get(name) {
            Some(Storage::Register(_)) if self.next_register < MAX_LOCAL_REGISTER => {
                let r = self.take_register();
                self.locals.insert(name.to_string(), Storage::Register(r));
            }
            Some(Storage::Variable) if self.named_functions() => {
                self.push_str(name);
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::DefineLocal);
            }
            _ => {}
        }
        Ok(())
    }

    /// Local function statements are defined before the body runs.
    fn hoisted_functions(&mut self, scope: &FunctionScope) -> R {
        for function in &scope.hoisted {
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
}

fn strip_parens(e: &Expr) -> &Expr {
    match &e.kind {
        ExprKind::Paren(inner) => strip_parens(inner),
        _ => e,
    }
}
