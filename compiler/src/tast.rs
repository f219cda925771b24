//! The typed tree: the syntax tree of each class together with what the typer learned
//! about it. The code generator reads only this.
//!
//! Rather than copy every node, the typer records, for each identifier or dotted name it
//! resolved, a [`Binding`] keyed by the node's [`NodeId`]. A `Field` node whose whole
//! dotted path names a class (`flash.geom.Point`) is bound to [`Binding::Class`] itself.

use rustc_hash::{FxHashMap, FxHashSet};
use std::sync::Arc;

use crate::ast::{AccessorKind, ClassDecl, Member, Module, NodeId, TypePath};
use crate::error::{Diagnostic, FileId, Pos};

/// What a name in an expression refers to.
#[derive(Clone, Debug, PartialEq)]
pub enum Binding {
    /// A parameter or `var` of the enclosing function, or of a function enclosing it
    /// (a closure's captured variable): live there, or (Flash 8's leniency, warned) one
    /// whose block has ended when the name means nothing else.
    Local(String),
    /// Inside `with`, a name the `with` object may hold: looked up by name through the
    /// scope chain at run time, the object first.
    With(String),
    /// An instance member of the current class or an ancestor, intrinsic ones included
    /// (`seg0`, `_xmouse`, `onEnterFrame`): compiled as `this.name`.
    Member(String),
    /// A static member reached without its class name: compiled as `Class.name`.
    Static { class: TypePath, name: String },
    /// A class or interface, by its full path: `Math`, `flash.geom.Point`.
    Class(TypePath),
    /// A top-level function or variable the compiler reaches by its name or compiles to
    /// its own action (`trace`, `getTimer`, `_root`, `_global`, `arguments`, ...).
    Global(String),
    /// A public static of `TopLevel`, a property of `_global` (`setInterval`, `newline`,
    /// `NaN`, ...): compiled as `_global.name`.
    GlobalProperty(String),
}

/// The static type the typer gave an expression. `Dynamic` is MTASC's unknown type,
/// which accepts everything.
#[derive(Clone, Debug, PartialEq)]
pub enum Type {
    Dynamic,
    Void,
    Class(TypePath),
    /// A function value (MTASC's `Function`, with its signature when known).
    Function { params: Vec<Type>, ret: Box<Type> },
}

/// One class, ready for code generation.
#[derive(Clone, Debug)]
pub struct TypedClass {
    pub file: FileId,
    /// The syntax tree, shared with the typer rather than copied.
    pub module: Arc<Module>,
    /// Full path of the class itself.
    pub path: TypePath,
    /// Full path of the superclass (`None` for a root class, `Object` itself, interfaces).
    pub superclass: Option<TypePath>,
    /// Full paths of the implemented interfaces (or, for an interface, the extended ones).
    pub interfaces: Vec<TypePath>,
    /// Names declared with `function get`/`function set` (static ones too) in the direct
    /// superclass: MTASC compiles `super.name` on these as calls to `__get__name` and
    /// `__set__name` (its `Class.is_getset`, which looks no further up).
    pub super_accessors: Vec<String>,
    pub bindings: FxHashMap<NodeId, Binding>,
    /// Class and static references whose first package name is a live local there: MTASC
    /// reaches them through `_global`.
    pub package_hidden: FxHashSet<NodeId>,
    /// The `var` declarations (by their position) that start a new local of a name whose
    /// earlier local in the function has ended with its block: MTASC gives each its own
    /// register, so it starts undefined rather than with the earlier one's value.
    pub renewed_locals: FxHashSet<Pos>,
    /// Types of the expressions the typer typed, where the code generator may care.
    pub types: FxHashMap<NodeId, Type>,
}

/// Everything to be compiled, in generation order (a class after its superclass and
/// interfaces). Intrinsic classes are not in `classes`: they generate no code.
#[derive(Clone, Debug, Default)]
pub struct TypedProgram {
    pub classes: Vec<TypedClass>,
    /// With `-main`: the class whose `static function main` is called from the frame.
    pub main_class: Option<TypePath>,
}

/// MTASC's entry point for `-main`: the first of `classes` (in generation order) declaring
/// `static function main` with a body; a second one is an error.
pub fn find_main<'a>(classes: impl IntoIterator<Item = (&'a TypePath, &'a ClassDecl)>) -> Result<TypePath, Diagnostic> {
    let declares_main = |class: &ClassDecl| {
        class.members.iter().any(|m| {
            matches!(m, Member::Function(f) if f.name == "main" && f.is_static && f.kind == AccessorKind::Normal && f.func.body.is_some())
        })
    };
    let mut found: Option<&TypePath> = None;
    for (path, class) in classes {
        if !declares_main(class) {
            continue;
        }
        if let Some(first) = found {
            return Err(Diagnostic::plain(format!("Duplicate main entry point : {} and {}", first.dotted(), path.dotted())));
        }
        found = Some(path);
    }
    found.cloned().ok_or_else(|| Diagnostic::plain("Main entry point not found"))
}
