//! The typed tree: the syntax tree of each class together with everything the typer
//! decided about it. It is the whole contract between the typer and the code generator:
//! the generator reads only this, and only chooses how to reach what is bound here (a
//! register number, a variable, `this.x`, `Class.x`, an action). It looks up no name,
//! walks no tree of its own and orders nothing.
//!
//! - Names: for each identifier or dotted name it resolved, a [`Binding`] keyed by the
//!   node's [`NodeId`]. A `Field` node whose whole dotted path names a class
//!   (`flash.geom.Point`) is bound to [`Binding::Class`] itself; a call MTASC compiles to
//!   an action has its callee bound to [`Binding::Builtin`]; in frame code a name found
//!   nowhere, to [`Binding::Runtime`].
//! - Functions: for each function with a body, a [`FunctionScope`] keyed by the
//!   function's position: its locals and where each is stored, whether it needs `this`,
//!   `super` and `arguments`, and its local function statements.
//! - The program: the classes in the order they are written (and their static
//!   initialisers run), and the `-main` class; and the `-timeline` frames ([`TypedFrame`]),
//!   each frame's own scope a [`FunctionScope`] under the frame's position.
//!
//! Each decision has one home in the typer: names in `typer/expr.rs` (`type_ident`,
//! `bind_builtin`), function scopes in `typer/scope.rs` (`Facts::finish`), the class
//! order and the main class in `typer.rs` (`generation_order`, `find_main`). Code of
//! another kind (a timeline's frame code, say) extends this contract the same way: the
//! typer records what it decides here, and the code generator reads it. Function
//! statements, which MTASC's grammar has not but frame code has, are already provided
//! for ([`FunctionScope::hoisted`]).

use rustc_hash::{FxHashMap, FxHashSet};
use std::sync::Arc;

use crate::ast::{Function, Module, NodeId, TypePath};
use crate::error::{FileId, Pos};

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
    /// A top-level function or variable of the player, reached by its name (`_root`,
    /// `_global`, `_level0`, a built-in called with another number of arguments: `int()`).
    Global(String),
    /// The callee of a call MTASC compiles to its own action (`trace(x)`, `int(x)`, ...):
    /// the top-level function, or a local of that name (MTASC goes by the written name),
    /// never a member, static or `with` lookup of it.
    Builtin(Builtin),
    /// The function's `arguments` object (the player's, not a local of that name).
    Arguments,
    /// A public static of `TopLevel`, a property of `_global` (`setInterval`, `newline`,
    /// `NaN`, ...): compiled as `_global.name`.
    GlobalProperty(String),
    /// Frame code (`-timeline`): a name that is no local, class or global, looked up by
    /// name when the code runs, as the Flash 8 IDE compiled it (`_xmouse`, `seg0`, `stop`);
    /// a local of the function declared further on, where it is one.
    Runtime(String),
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
    /// Class and static references whose first package name is a local there: MTASC
    /// reaches them through `_global`. A local in reach where the reference is (as MTASC's
    /// typer sees it), or a local of the same function kept in a variable (which a lookup
    /// by name would find at run time).
    pub package_hidden: FxHashSet<NodeId>,
    /// The `var` declarations (by their position) that start a new local of a name whose
    /// earlier local in the function has ended with its block: MTASC gives each its own
    /// register, so it starts undefined rather than with the earlier one's value.
    pub renewed_locals: FxHashSet<Pos>,
    /// Every function of the class with a body, by its position (`Function::pos`); the
    /// default constructor of a class that declares none (or one without a body) is under
    /// the class's position.
    pub functions: FxHashMap<Pos, FunctionScope>,
}

/// What the typer decided about one function (method, local function statement or
/// function expression).
#[derive(Clone, Debug, Default)]
pub struct FunctionScope {
    /// Parameters first, then every `var`, for-in variable, catch variable and local
    /// function name of the body, each once, in order of appearance. A name declared
    /// again is the same local (Flash 8's function-wide `var`), except where
    /// [`TypedClass::renewed_locals`] says a declaration starts a new one.
    pub locals: Vec<Local>,
    /// `this` is used (directly, through a member, or by the setter's return): preloaded.
    pub this: bool,
    /// `super` is used, or called implicitly: preloaded.
    pub super_: bool,
    /// The player's `arguments` object is used and no local of that name hides it: preloaded.
    pub arguments: bool,
    /// A constructor of a class with a superclass that never names `super`: `super()` is
    /// called first (MTASC's rule).
    pub implicit_super_call: bool,
    /// The local function statements, in order: defined before the body runs, as the
    /// player's own compiler does. Copies of the statements' functions, which stay in the
    /// tree (class code has none: MTASC's parser refuses them).
    pub hoisted: Vec<Function>,
}

impl FunctionScope {
    pub fn local(&self, name: &str) -> Option<&Local> {
        self.locals.iter().find(|l| l.name == name)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Local {
    pub name: String,
    pub storage: Storage,
}

/// Where a local lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    /// In a register of the function (the generator numbers them; past the 250 registers
    /// a function may have, MTASC's limit, it keeps the rest in variables).
    Register,
    /// In a variable of the function's activation: the name is used inside a nested
    /// function (by its written name, as MTASC's `used_in_block`: the closure shares the
    /// variable), or looked up through a `with` object; at SWF 6 every local (no registers).
    Variable,
}

/// The top-level functions MTASC compiles to their own actions (`genSwf.ml`,
/// `generate_call`), each with the argument counts it takes so.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builtin {
    Trace,
    TypeOf,
    Chr,
    Ord,
    Int,
    String,
    Random,
    Eval,
    TargetPath,
    GetTimer,
    GetVersion,
    StopAllSounds,
    InstanceOf,
    FsCommand,
    Print,
    FsCommand2,
    GetUrl,
    LoadMovie,
    LoadVariables,
}

impl Builtin {
    /// The built-in a call of the top-level function `name` with `args` arguments compiles to.
    pub fn of(name: &str, args: usize) -> Option<Builtin> {
        use Builtin::*;
        Some(match (name, args) {
            ("trace", _) => Trace,
            ("typeof", 1) => TypeOf,
            ("chr", 1) => Chr,
            ("ord", 1) => Ord,
            ("int", 1) => Int,
            ("string", 1) => String,
            ("random", 1) => Random,
            ("eval", 1) => Eval,
            ("targetPath", 1) => TargetPath,
            ("getTimer", 0) => GetTimer,
            ("getVersion", 0) => GetVersion,
            ("stopAllSounds", 0) => StopAllSounds,
            ("instanceof", 2) => InstanceOf,
            ("fscommand", 1 | 2) => FsCommand,
            ("print", 2) => Print,
            ("FSCommand2", _) => FsCommand2,
            ("getURL", _) => GetUrl,
            ("loadMovie", _) => LoadMovie,
            ("loadVariables", _) => LoadVariables,
            _ => return None,
        })
    }
}

/// The actions of one frame of the main timeline (`-timeline`), ready for code generation.
#[derive(Clone, Debug)]
pub struct TypedFrame {
    /// Counted from 1.
    pub frame: u16,
    pub code: Arc<crate::ast::FrameCode>,
    /// What the frame's names refer to, kept as a class's are: `path` is the frame's own
    /// name, `module` an empty class standing for the timeline; the frame's own scope is
    /// in `functions` under the frame's position (`FrameCode::pos`).
    pub names: TypedClass,
}

/// Everything to be compiled. Intrinsic and `-exclude`d classes are not in `classes`:
/// they generate no code.
#[derive(Clone, Debug, Default)]
pub struct TypedProgram {
    /// In the order they are written, and so their static initialisers run: MTASC's
    /// (`class.ml`, `generate_class`), each class after its superclass, its interfaces and
    /// the classes its static initialisers name.
    pub classes: Vec<TypedClass>,
    /// With `-main`: the class whose `static function main` is called from the frame.
    pub main_class: Option<TypePath>,
}
