//! Places: what a name, field or index designates, and reading and writing it. The one
//! home of name access.

use swf::avm1::types::Action;

use super::{FnGen, R, ASSIGNED_VALUE, SCRATCH};
use crate::ast::{Expr, ExprKind, NodeId, TypePath};
use crate::error::{Diagnostic, Pos};
use crate::tast::Binding;

/// An object whose property is read or written.
#[derive(Clone)]
pub(super) enum Obj<'e> {
    This,
    Super,
    /// A class, and whether a local hides its package (see `push_class`).
    Class(TypePath, bool),
    Expr(&'e Expr),
    /// `_global`, holder of the player's public globals.
    Global,
}

#[derive(Clone)]
pub(super) enum Key<'e> {
    Name(String),
    Expr(&'e Expr),
}

/// Something that can be assigned.
#[derive(Clone)]
pub(super) enum Target<'e> {
    Register(u8),
    Variable(String),
    Property(Obj<'e>, Key<'e>),
    /// `super.name` where the direct superclass declares a getter or setter `name`:
    /// read through `super.__get__name()`, written through `super.__set__name(value)`.
    SuperAccessor(String),
}

impl<'c, 'p> FnGen<'c, 'p> {
    /// Reaches a class object through its dotted path: `a` GetVariable, `b` GetMember, ...
    /// A package name hidden by a local (`hidden`: see `TypedClass::package_hidden`) goes
    /// through `_global` instead.
    pub fn push_class(&mut self, path: &TypePath, hidden: bool) {
        let mut segments = path.package.iter().chain(std::iter::once(&path.name));
        let first = segments.next().map(String::as_str).unwrap_or_default();
        if hidden && !path.package.is_empty() {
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

    /// Whether the typer found a local hiding the package of the class `id` refers to.
    pub(super) fn package_hidden(&self, id: NodeId) -> bool {
        self.ctx.class.package_hidden.contains(&id)
    }

    /// What an identifier, field or index expression designates.
    pub(super) fn target<'e>(&self, e: &'e Expr) -> Result<Target<'e>, Diagnostic> {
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
                Some(Binding::Class(path)) => Obj::Class(path.clone(), self.package_hidden(object.id)),
                _ => Obj::Expr(object),
            },
        }
    }

    /// How to reach the name the typer resolved (MTASC's `generate_access`).
    fn ident_target(&self, e: &Expr, name: &str) -> Target<'static> {
        match self.binding(e.id) {
            Some(Binding::Local(_)) => self.local_target(name),
            Some(Binding::Member(member)) => Target::Property(Obj::This, Key::Name(member.clone())),
            Some(Binding::Static { class, name }) => {
                Target::Property(Obj::Class(class.clone(), self.package_hidden(e.id)), Key::Name(name.clone()))
            }
            Some(Binding::Class(path)) => class_target(path, self.package_hidden(e.id)),
            Some(Binding::GlobalProperty(name)) => Target::Property(Obj::Global, Key::Name(name.clone())),
            Some(Binding::Arguments) => match self.arguments_register {
                Some(r) => Target::Register(r),
                None => Target::Variable(name.to_string()),
            },
            // `with` lookups and globals go through the scope chain by name (a built-in
            // is only ever called, see `special_call`).
            Some(Binding::With(_) | Binding::Global(_) | Binding::Builtin(_)) | None => Target::Variable(name.to_string()),
            // By name, or a local of the function declared further on (the player's `var`
            // is function-wide).
            Some(Binding::Runtime(_)) => self.local_target(name),
        }
    }

    pub(super) fn push_object(&mut self, object: &Obj, pos: Pos) -> R {
        match object {
            Obj::This => self.push_this(),
            Obj::Super => self.push_super(pos)?,
            Obj::Class(path, hidden) => self.push_class(path, *hidden),
            Obj::Expr(e) => self.expr(e, true)?,
            Obj::Global => self.get_variable("_global"),
        }
        Ok(())
    }

    pub(super) fn push_key(&mut self, key: &Key) -> R {
        match key {
            Key::Name(name) => self.push_str(name),
            Key::Expr(e) => self.expr(e, true)?,
        }
        Ok(())
    }

    pub(super) fn get(&mut self, target: &Target) -> R {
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
    pub(super) fn assign(&mut self, target: &Target, want: bool, value: impl FnOnce(&mut Self) -> R) -> R {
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
}

/// A class by name: `C` as a variable, `a.b.C` as member `C` of `a.b`.
pub(super) fn class_target(path: &TypePath, hidden: bool) -> Target<'static> {
    if path.package.is_empty() {
        return Target::Variable(path.name.clone());
    }
    let mut package = path.package.clone();
    let last = package.pop().unwrap_or_default();
    Target::Property(Obj::Class(TypePath { package, name: last }, hidden), Key::Name(path.name.clone()))
}
