//! Local variables of the functions being typed, scoped as MTASC scopes them: a `var` is
//! known from its declaration to the end of its block, and a nested function sees the
//! live locals of the functions around it.
//!
//! Flash 8 scoped every `var` to its whole function, and the book relies on it. That
//! leniency is kept only where MTASC reports an error, each time with a warning: a second
//! `var` of a live local of the same function (an error still when the two declared types
//! conflict), and a local used after its block when no other meaning of the name is in
//! reach (see `type_ident`). A `var` of a name whose block has ended declares a new local.

use rustc_hash::FxHashSet;

use super::types::Ty;
use super::{Typer, R};
use crate::ast::{Function, NodeId};
use crate::error::Pos;
use crate::tast::{FunctionScope, Local as ScopeLocal, Storage};

pub(super) struct Local {
    pub name: String,
    pub ty: Ty,
    /// Block depth the declaration belongs to.
    pub depth: u32,
    /// Still inside the block that declared it.
    pub live: bool,
}

/// One function being typed.
pub(super) struct FnScope {
    pub locals: Vec<Local>,
    pub depth: u32,
    pub returns: Ty,
    /// Static method, member initializer, or function expression (MTASC types function
    /// expressions as static: no unqualified member access, `this` is `Any`).
    pub in_static: bool,
    pub in_lambda: bool,
    pub in_constructor: bool,
    /// Types of the enclosing `with` objects, innermost last.
    pub withs: Vec<Ty>,
    /// What the code generator is told about the function (see `finish`).
    pub facts: Facts,
    /// The frame itself in frame code (see `frame.rs`): its `var`s are the timeline's.
    pub in_frame: bool,
}

impl FnScope {
    pub fn new(in_static: bool, in_lambda: bool, in_constructor: bool) -> FnScope {
        FnScope {
            locals: Vec::new(),
            depth: 0,
            returns: Ty::Dyn,
            in_static,
            in_lambda,
            in_constructor,
            withs: Vec::new(),
            facts: Facts::default(),
            in_frame: false,
        }
    }
}

/// What typing a function found out for its code: gathered as names are resolved, made
/// into the [`FunctionScope`] the code generator reads when the function is done.
#[derive(Default)]
pub(super) struct Facts {
    /// Every local declared, once, in order.
    pub declared: Vec<String>,
    /// Names that must be looked up by name at run time: written inside a nested
    /// function, or found through a `with` object.
    pub by_name: FxHashSet<String>,
    pub this: bool,
    pub super_: bool,
    pub arguments: bool,
    pub hoisted: Vec<Function>,
    /// Class and static references with a package, and the package's first name.
    pub package_refs: Vec<(NodeId, String)>,
}

impl Facts {
    pub fn declare(&mut self, name: &str) {
        if !self.declared.iter().any(|d| d == name) {
            self.declared.push(name.to_string());
        }
    }

    /// The function's scope, as MTASC's `generate_function` and `generate_local_var`
    /// decide: a local in a variable where a nested function writes its name or a `with`
    /// may find it (and at SWF 6, which has no registers, always), else in a register;
    /// `this`, `super` and `arguments` preloaded only when used; a constructor with a
    /// superclass calls `super()` itself unless it names `super`; a setter uses `this`
    /// to return the getter's value. Also the package references a variable local
    /// catches (added to `hidden`).
    pub fn finish(self, registers: bool, constructor_of_subclass: bool, setter: bool, hidden: &mut FxHashSet<NodeId>) -> FunctionScope {
        let storage = |name: &str| if registers && !self.by_name.contains(name) { Storage::Register } else { Storage::Variable };
        let locals: Vec<ScopeLocal> = self.declared.iter().map(|name| ScopeLocal { name: name.clone(), storage: storage(name) }).collect();
        let in_variable = |root: &str| locals.iter().any(|l| l.name == root && l.storage == Storage::Variable);
        hidden.extend(self.package_refs.iter().filter(|(_, root)| in_variable(root)).map(|(id, _)| *id));
        let implicit_super_call = constructor_of_subclass && !self.super_;
        let arguments = self.arguments && !self.declared.iter().any(|d| d == "arguments");
        FunctionScope {
            this: self.this || setter,
            super_: self.super_ || implicit_super_call,
            arguments,
            implicit_super_call,
            hoisted: self.hoisted,
            locals,
        }
    }
}

/// The warning for a local used after the block declaring it.
pub(super) fn outside_block_message(name: &str) -> String {
    format!("Local variable {name} used outside of the block declaring it")
}

impl<'a> Typer<'a> {
    pub(super) fn scope(&self) -> &FnScope {
        self.scopes.last().expect("typing inside a function")
    }

    pub(super) fn scope_mut(&mut self) -> &mut FnScope {
        self.scopes.last_mut().expect("typing inside a function")
    }

    pub(super) fn begin_block(&mut self) {
        self.scope_mut().depth += 1;
    }

    pub(super) fn end_block(&mut self) {
        let scope = self.scope_mut();
        scope.depth -= 1;
        let depth = scope.depth;
        for l in scope.locals.iter_mut().filter(|l| l.depth > depth) {
            l.live = false;
        }
    }

    /// A `var` (or parameter, or catch variable) of the innermost function; whether it
    /// replaces an ended local of the same name (a new local, not the old one again).
    pub(super) fn define_local(&mut self, name: &str, ty: Ty, pos: Pos) -> R<bool> {
        self.scope_mut().facts.declare(name);
        if self.in_frame_code() {
            return self.define_function_wide(name, ty, pos).map(|()| false);
        }
        let depth = self.scope().depth;
        let message = format!("Local variable redefinition : {name}");
        let (outer, current) = self.scopes.split_at(self.scopes.len() - 1);
        // MTASC: a nested function shares its enclosing functions' locals.
        if outer.iter().any(|s| s.locals.iter().any(|l| l.live && l.name == name)) {
            return Err(self.error(pos, message));
        }
        let fresh = Local { name: name.to_string(), ty, depth, live: true };
        let Some(index) = current[0].locals.iter().position(|l| l.name == name) else {
            self.scope_mut().locals.push(fresh);
            return Ok(false);
        };
        let old = &self.scope().locals[index];
        if !old.live {
            self.scope_mut().locals[index] = fresh;
            return Ok(true);
        }
        if types_conflict(&old.ty, &fresh.ty) {
            return Err(self.error(pos, message));
        }
        self.warn(pos, message);
        if fresh.ty != Ty::Dyn {
            self.scope_mut().locals[index].ty = fresh.ty;
        }
        Ok(false)
    }

    /// Frame code, as the Flash 8 IDE scoped it: a `var` (of the frame, a timeline
    /// variable, or of a function) is one variable for the whole frame or function, however
    /// often declared, and a function's own hides one of the same name around it. Two
    /// declared types that differ are still MTASC's error.
    fn define_function_wide(&mut self, name: &str, ty: Ty, pos: Pos) -> R<()> {
        let Some(index) = self.scope().locals.iter().position(|l| l.name == name) else {
            self.scope_mut().locals.push(Local { name: name.to_string(), ty, depth: 0, live: true });
            return Ok(());
        };
        if types_conflict(&self.scope().locals[index].ty, &ty) {
            return Err(self.error(pos, format!("Local variable redefinition : {name}")));
        }
        if ty != Ty::Dyn {
            self.scope_mut().locals[index].ty = ty;
        }
        Ok(())
    }

    /// Typing frame code (`-timeline`), or a function in it.
    pub(super) fn in_frame_code(&self) -> bool {
        self.scopes.first().is_some_and(|s| s.in_frame)
    }

    /// The type of a live local of this or an enclosing function.
    pub(super) fn live_local(&self, name: &str) -> Option<Ty> {
        self.find_local(name, true)
    }

    /// Flash 8's leniency: a local of this or an enclosing function whose block has ended,
    /// with a warning at each use.
    pub(super) fn ended_local(&mut self, name: &str, pos: Pos) -> Option<Ty> {
        let ty = self.find_local(name, false)?;
        self.warn(pos, outside_block_message(name));
        Some(ty)
    }

    fn find_local(&self, name: &str, live: bool) -> Option<Ty> {
        self.scopes.iter().rev().find_map(|s| s.locals.iter().rfind(|l| l.live == live && l.name == name)).map(|l| l.ty.clone())
    }
}

/// Two declarations of one local conflict when both are typed and the types differ.
fn types_conflict(a: &Ty, b: &Ty) -> bool {
    *a != Ty::Dyn && *b != Ty::Dyn && a != b
}
