//! Local variables of the functions being typed.
//!
//! Flash 8 scopes every `var` to its whole function. MTASC scopes it to its block and
//! rejects a second `var` of a visible name; the book relies on Flash 8. So a local here
//! stays known after its block ends (using it there is accepted with a warning), and a
//! second `var` of a visible local is accepted with a warning unless the declared types
//! conflict. A `var` of a name whose block has ended is a fresh declaration, as in MTASC.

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
    /// The use-after-block warning was given already.
    pub warned: bool,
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

    /// A `var` (or parameter, or catch variable) of the innermost function.
    pub(super) fn define_local(&mut self, name: &str, ty: Ty, pos: Pos) -> R<()> {
        let depth = self.scope().depth;
        let existing = self.scope().locals.iter().position(|l| l.name == name);
        let Some(index) = existing else {
            self.scope_mut().locals.push(Local { name: name.to_string(), ty, depth, live: true, warned: false });
            return Ok(());
        };
        let old = &self.scope().locals[index];
        if !old.live {
            let l = &mut self.scope_mut().locals[index];
            *l = Local { name: name.to_string(), ty, depth, live: true, warned: false };
            return Ok(());
        }
        let message = format!("Local variable redefinition : {name}");
        if types_conflict(&old.ty, &ty) {
            return Err(self.error(pos, message));
        }
        self.warn(pos, message);
        if ty != Ty::Dyn {
            self.scope_mut().locals[index].ty = ty;
        }
        Ok(())
    }

    /// The type of a local of this or an enclosing function, warning once about a use
    /// after the declaring block.
    pub(super) fn lookup_local(&mut self, name: &str, pos: Pos) -> Option<Ty> {
        let (scope_index, local_index) = self.scopes.iter().enumerate().rev().find_map(|(si, s)| {
            s.locals.iter().rposition(|l| l.name == name).map(|li| (si, li))
        })?;
        let local = &mut self.scopes[scope_index].locals[local_index];
        let ty = local.ty.clone();
        if !local.live && !local.warned {
            local.warned = true;
            self.warn(pos, outside_block_message(name));
        }
        Some(ty)
    }
}

/// Two declarations of one local conflict when both are typed and the types differ.
fn types_conflict(a: &Ty, b: &Ty) -> bool {
    *a != Ty::Dyn && *b != Ty::Dyn && a != b
}
