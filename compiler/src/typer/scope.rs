//! Local variables of the functions being typed, scoped as MTASC scopes them: a `var` is
//! known from its declaration to the end of its block, and a nested function sees the
//! live locals of the functions around it.
//!
//! Flash 8 scoped every `var` to its whole function, and the book relies on it. That
//! leniency is kept only where MTASC reports an error, each time with a warning: a second
//! `var` of a live local of the same function (an error still when the two declared types
//! conflict), and a local used after its block when no other meaning of the name is in
//! reach (see `type_ident`). A `var` of a name whose block has ended declares a new local.

use super::types::Ty;
use super::{Typer, R};
use crate::error::Pos;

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
}

impl FnScope {
    pub fn new(in_static: bool, in_lambda: bool, in_constructor: bool) -> FnScope {
        FnScope { locals: Vec::new(), depth: 0, returns: Ty::Dyn, in_static, in_lambda, in_constructor, withs: Vec::new() }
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
