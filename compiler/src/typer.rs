//! The typer: loads the classes a program needs from the class path, checks them the way
//! MTASC 1.14 does (same rules, same messages), and records what every name refers to.
//!
//! Names are scoped as MTASC scopes them (see `scope.rs`). Where Flash 8's own compiler is
//! more lenient and the book relies on it, the typer follows Flash 8 with a warning, only
//! where MTASC reports an error: a `var` declared again while the first is live (an error
//! still when the two declared types conflict), and a local used after its block when the
//! name means nothing else there.
//!
//! Work is done in MTASC's order: loading a class parses it, resolves its superclass,
//! interfaces and member signatures (loading the classes they name), and queues its
//! method bodies and member initializers; queued work runs once every root is loaded,
//! loading further classes as bodies name them; interfaces are checked last.

mod expr;
mod frame;
mod loader;
mod scope;
mod stmt;
mod types;
mod walk;

use crate::ast::{AccessorKind, Member, TypePath};
use crate::classpath::{ClassPath, Excludes};
use crate::error::{Diagnostic, Phase, Pos, SourceMap};
use crate::tast::{Binding, TypedClass, TypedFrame, TypedProgram};
use crate::timeline::FrameSource;

use scope::FnScope;
use types::{ClassId, Classes, Ty};

#[derive(Clone, Debug, Default)]
pub struct TyperOptions {
    /// `-strict`: every variable, parameter and returning function needs a type.
    pub strict: bool,
    /// `-infer`: an untyped local with an initializer takes the initializer's type.
    pub infer: bool,
    /// `-main`: find the class whose `static function main` starts the program.
    pub main: bool,
    /// `-wimp`: warn about imports that are never used.
    pub wimp: bool,
    /// `-mx`: the `mx` package is precompiled (MTASC's "use precompiled mx package"):
    /// its classes are loaded for their signatures only, as intrinsic ones, and are not
    /// generated; a getter and setter whose types disagree keep the first one's type.
    pub components: bool,
    /// Target SWF version.
    pub version: u8,
    /// `-v`: record MTASC's verbose lines.
    pub verbose: bool,
    /// `-exclude`: classes to check but not generate.
    pub excluded: Excludes,
}

/// A program that passed the typer, with the warnings met on the way.
#[derive(Debug)]
pub struct Typed {
    pub program: TypedProgram,
    /// The `-timeline` frames, in command-line order.
    pub frames: Vec<TypedFrame>,
    pub warnings: Vec<Diagnostic>,
    /// `-v`: MTASC's `Parsed <file>` and `Typing <class>.<method>` lines, in order.
    pub verbose: Vec<String>,
    /// The class table the typer built (the std's syntax trees among it), handed on so
    /// that its owner decides when to free it (see [`crate::Built`]).
    pub(crate) class_table: Box<dyn std::any::Any + Send>,
}

/// The first error, and the warnings met before it.
#[derive(Debug)]
pub struct Failure {
    pub error: Diagnostic,
    pub warnings: Vec<Diagnostic>,
    /// `-v` lines printed before the error.
    pub verbose: Vec<String>,
}

type R<T> = Result<T, Diagnostic>;

/// Loads and checks `roots` (the classes named on the command line, see
/// [`ClassPath::class_of_file`]) and every class they need.
pub fn type_program(
    cp: &ClassPath,
    roots: &[TypePath],
    opts: &TyperOptions,
    sources: &mut SourceMap,
) -> Result<Typed, Failure> {
    type_program_and_frames(cp, roots, &[], opts, sources)
}

/// [`type_program`] with the frame scripts of `-timeline`, typed after the roots are loaded.
pub fn type_program_and_frames(
    cp: &ClassPath,
    roots: &[TypePath],
    frames: &[FrameSource],
    opts: &TyperOptions,
    sources: &mut SourceMap,
) -> Result<Typed, Failure> {
    let mut typer = Typer::new(cp, opts, sources);
    match typer.run(roots, frames) {
        Ok((program, frames)) => Ok(Typed {
            program,
            frames,
            warnings: typer.warnings,
            verbose: typer.verbose,
            class_table: Box::new(typer.classes),
        }),
        Err(error) => Err(Failure { error, warnings: typer.warnings, verbose: typer.verbose }),
    }
}

/// What MTASC's command line says about the classes to compile.
#[derive(Clone, Copy, Debug, Default)]
pub struct CommandLine<'a> {
    /// `-cp` arguments, in command-line order.
    pub class_paths: &'a [String],
    /// The `.as` files named on the command line.
    pub files: &'a [String],
    /// `-pack` arguments (package directories such as `flash/geom`).
    pub packs: &'a [String],
    /// `-exclude` arguments (files listing classes not to generate).
    pub exclude_files: &'a [String],
    /// `-timeline` scripts, read.
    pub frames: &'a [FrameSource],
}

/// The front half of the compiler for a command line: the class path for
/// `opts.version`, the files and packages as root classes, the exclude lists added to
/// `opts.excluded`, then [`type_program`]. A `-pack` naming no package is a warning.
pub fn type_command_line(line: &CommandLine, opts: &TyperOptions, sources: &mut SourceMap) -> Result<Typed, Failure> {
    let cp = ClassPath::new(line.class_paths, opts.version);
    let mut opts = opts.clone();
    let mut warnings = Vec::new();
    opts.excluded.extend(Excludes::read(line.exclude_files));
    let mut roots: Vec<TypePath> = line.files.iter().map(|f| cp.class_of_file(f)).collect();
    for pack in line.packs {
        let (classes, warning) = cp.package_classes(pack);
        roots.extend(classes);
        warnings.extend(warning);
    }
    if roots.is_empty() && line.frames.is_empty() {
        return Ok(Typed {
            program: TypedProgram::default(),
            frames: Vec::new(),
            warnings,
            verbose: Vec::new(),
            class_table: Box::new(()),
        });
    }
    match type_program_and_frames(&cp, &roots, line.frames, &opts, sources) {
        Ok(mut typed) => {
            warnings.append(&mut typed.warnings);
            Ok(Typed { warnings, ..typed })
        }
        Err(mut failure) => {
            warnings.append(&mut failure.warnings);
            Err(Failure { warnings, ..failure })
        }
    }
}

/// Queued work, run after the roots are loaded.
enum Pending {
    /// Type the body of member `member` of the class.
    Method { class: ClassId, member: usize },
    /// Type the initializer of member variable `member` of the class.
    VarInit { class: ClassId, member: usize },
    /// `-wimp`: report the class's unused imports.
    ImportCheck { class: ClassId },
}

/// Classes every typing needs.
#[derive(Clone, Copy)]
struct WellKnown {
    object: ClassId,
    number: ClassId,
    boolean: ClassId,
    string: ClassId,
}

struct Typer<'a> {
    cp: &'a ClassPath,
    opts: &'a TyperOptions,
    sources: &'a mut SourceMap,
    classes: Classes,
    warnings: Vec<Diagnostic>,
    pending: Vec<Pending>,
    known: Option<WellKnown>,
    /// The class whose code is being typed; bindings are recorded into it.
    current: ClassId,
    /// The functions being typed, innermost last.
    scopes: Vec<FnScope>,
    /// See `Typed::verbose`.
    verbose: Vec<String>,
}

impl<'a> Typer<'a> {
    fn new(cp: &'a ClassPath, opts: &'a TyperOptions, sources: &'a mut SourceMap) -> Typer<'a> {
        Typer {
            cp,
            opts,
            sources,
            classes: Classes::default(),
            warnings: Vec::new(),
            pending: Vec::new(),
            known: None,
            current: 0,
            scopes: Vec::new(),
            verbose: Vec::new(),
        }
    }

    fn run(&mut self, roots: &[TypePath], frames: &[FrameSource]) -> R<(TypedProgram, Vec<TypedFrame>)> {
        self.load_well_known()?;
        for root in roots {
            self.load_root(root)?;
        }
        let frame_ids = frames.iter().map(|f| self.type_frame(f)).collect::<R<Vec<_>>>()?;
        self.run_pending()?;
        self.check_interfaces()?;
        let program = self.build_program()?;
        Ok((program, self.typed_frames(frame_ids)))
    }

    /// MTASC needs these before anything else; without them there is no std at all.
    fn load_well_known(&mut self) -> R<()> {
        let missing = || {
            Diagnostic::plain(
                "Directory 'std' containing MTASC class headers cannot be found :\n\
                 Please install it or set classpath using '-cp' so it can be found.",
            )
        };
        let load = |t: &mut Self, name: &str| -> R<ClassId> {
            t.try_load(&TypePath::simple(name))?.ok_or_else(missing)
        };
        let number = load(self, "Number")?;
        let boolean = load(self, "Boolean")?;
        let string = load(self, "String")?;
        let object = load(self, "Object")?;
        self.known = Some(WellKnown { object, number, boolean, string });
        Ok(())
    }

    fn known(&self) -> WellKnown {
        self.known.expect("well-known classes are loaded first")
    }

    fn run_pending(&mut self) -> R<()> {
        while !self.pending.is_empty() {
            let batch = std::mem::take(&mut self.pending);
            for work in batch {
                match work {
                    Pending::Method { class, member } => self.type_method(class, member)?,
                    Pending::VarInit { class, member } => self.type_var_init(class, member)?,
                    Pending::ImportCheck { class } => self.warn_unused_imports(class),
                }
            }
        }
        Ok(())
    }

    /// The classes to generate, in the order they are written and their static
    /// initialisers run: MTASC's `generate_class` (`class.ml`), over every class loaded
    /// (intrinsic ones too, which are then left out), in the order they were loaded:
    /// a class after its superclass, its interfaces and the classes its static
    /// initialisers name, found in evaluation order (not inside function expressions).
    /// A class met again while its own dependencies are being placed (a loop) is
    /// placed where it is reached first.
    fn generation_order(&self) -> Vec<ClassId> {
        let mut order = Vec::new();
        let mut visited = vec![false; self.classes.list.len()];
        for id in 0..self.classes.list.len() {
            self.visit_for_order(id, &mut visited, &mut order);
        }
        order.retain(|&id| {
            let c = self.classes.get(id);
            !c.intrinsic && !self.opts.excluded.contains(&c.path)
        });
        order
    }

    fn visit_for_order(&self, id: ClassId, visited: &mut Vec<bool>, order: &mut Vec<ClassId>) {
        if visited[id] {
            return;
        }
        visited[id] = true;
        let c = self.classes.get(id);
        if let Some(s) = c.superclass {
            self.visit_for_order(s, visited, order);
        }
        for &i in &c.interfaces {
            self.visit_for_order(i, visited, order);
        }
        for r in self.static_init_refs(id) {
            self.visit_for_order(r, visited, order);
        }
        order.push(id);
    }

    /// Classes named in the class's static initializers, which run when the class is
    /// defined: MTASC defines those classes first.
    fn static_init_refs(&self, id: ClassId) -> Vec<ClassId> {
        let c = self.classes.get(id);
        let mut refs = Vec::new();
        for m in &c.module.class.members {
            let Member::Var(v) = m else { continue };
            let (true, Some(init)) = (v.is_static, &v.init) else { continue };
            for e in walk::in_evaluation_order(init) {
                let path = match c.bindings.get(&e.id) {
                    Some(Binding::Class(p)) => p,
                    Some(Binding::Static { class, .. }) => class,
                    _ => continue,
                };
                if let Some(r) = self.classes.lookup(path) {
                    if r != id && !refs.contains(&r) {
                        refs.push(r);
                    }
                }
            }
        }
        refs
    }

    fn build_program(&mut self) -> R<TypedProgram> {
        let order = self.generation_order();
        let main_class = if self.opts.main { Some(self.find_main(&order)?) } else { None };
        let mut classes = Vec::with_capacity(order.len());
        for &id in &order {
            self.scope_default_constructor(id);
        }
        for id in order {
            classes.push(self.typed_class(id));
        }
        Ok(TypedProgram { classes, main_class })
    }

    /// A class without a constructor (or with one without a body) gets an empty one: its
    /// scope is under the class's position.
    fn scope_default_constructor(&mut self, id: ClassId) {
        let c = self.classes.get(id);
        let class = &c.module.class;
        let has_constructor = class.members.iter().any(|m| {
            matches!(m, Member::Function(f) if !f.is_static && f.name == class.path.name && f.kind == AccessorKind::Normal && f.func.body.is_some())
        });
        if has_constructor {
            return;
        }
        let (pos, subclass, registers) = (class.pos, c.superclass.is_some(), self.registers());
        let c = self.classes.get_mut(id);
        let scope = scope::Facts::default().finish(registers, subclass, false, &mut c.package_hidden);
        c.functions.insert(pos, scope);
    }

    /// Whether locals may live in registers: SWF 6's DefineFunction has none.
    fn registers(&self) -> bool {
        self.opts.version > 6
    }

    /// What the code generator needs of class `id`, its bindings moved out.
    fn typed_class(&mut self, id: ClassId) -> TypedClass {
        let superclass = self.classes.get(id).superclass.map(|s| self.classes.path(s).clone());
        let interfaces = self.classes.get(id).interfaces.iter().map(|&i| self.classes.path(i).clone()).collect();
        let super_accessors = self.classes.get(id).superclass.map_or_else(Vec::new, |s| self.accessor_names(s));
        let c = self.classes.get_mut(id);
        TypedClass {
            file: c.file,
            module: std::sync::Arc::clone(&c.module),
            path: c.path.clone(),
            superclass,
            interfaces,
            super_accessors,
            bindings: std::mem::take(&mut c.bindings),
            package_hidden: std::mem::take(&mut c.package_hidden),
            renewed_locals: std::mem::take(&mut c.renewed_locals),
            functions: std::mem::take(&mut c.functions),
        }
    }

    /// The names a class declares getters or setters for, each once, in declaration order.
    fn accessor_names(&self, id: ClassId) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for m in &self.classes.get(id).module.class.members {
            let Member::Function(f) = m else { continue };
            if f.kind != crate::ast::AccessorKind::Normal && !names.contains(&f.name) {
                names.push(f.name.clone());
            }
        }
        names
    }

    /// MTASC's entry point for `-main`: the first class in generation order declaring
    /// `static function main` with a body; a second one is an error.
    fn find_main(&self, order: &[ClassId]) -> R<TypePath> {
        let declares_main = |id: ClassId| {
            self.classes.get(id).module.class.members.iter().any(|m| {
                matches!(m, Member::Function(f) if f.name == "main" && f.is_static && f.kind == AccessorKind::Normal && f.func.body.is_some())
            })
        };
        let mut found: Option<&TypePath> = None;
        for &id in order.iter().filter(|&&id| declares_main(id)) {
            let path = self.classes.path(id);
            if let Some(first) = found {
                return Err(Diagnostic::plain(format!("Duplicate main entry point : {} and {}", first.dotted(), path.dotted())));
            }
            found = Some(path);
        }
        found.cloned().ok_or_else(|| Diagnostic::plain("Main entry point not found"))
    }

    // ---- small helpers shared by the submodules ----

    fn error(&self, pos: Pos, message: impl Into<String>) -> Diagnostic {
        Diagnostic::error(Phase::Type, pos, message)
    }

    /// A `-v` line, when asked for.
    fn note_verbose(&mut self, line: impl FnOnce() -> String) {
        if self.opts.verbose {
            self.verbose.push(line());
        }
    }

    fn warn(&mut self, pos: Pos, message: impl Into<String>) {
        self.warnings.push(Diagnostic::warning(Phase::Type, pos, message));
    }

    /// Records what node `id` refers to, and what that tells about the function it is in:
    /// a member needs `this`, a `with` lookup keeps the name in a variable, a class path
    /// may have its package hidden by a local.
    fn bind(&mut self, id: crate::ast::NodeId, binding: Binding) {
        let package_root = match &binding {
            Binding::Class(path) | Binding::Static { class: path, .. } => path.package.first().cloned(),
            _ => None,
        };
        if let Some(scope) = self.scopes.last_mut() {
            let facts = &mut scope.facts;
            match &binding {
                Binding::Member(_) => facts.this = true,
                Binding::With(name) => {
                    facts.by_name.insert(name.clone());
                }
                Binding::Arguments => facts.arguments = true,
                _ => {}
            }
            if let Some(root) = &package_root {
                facts.package_refs.push((id, root.clone()));
            }
        }
        let hidden = package_root.is_some_and(|root| !self.scopes.is_empty() && self.live_local(&root).is_some());
        let class = self.classes.get_mut(self.current);
        if hidden {
            class.package_hidden.insert(id);
        }
        class.bindings.insert(id, binding);
    }

    /// `ta` may be used where `tb` is expected, else MTASC's `ta should be tb` at `pos`.
    fn unify(&self, ta: &Ty, tb: &Ty, pos: Pos) -> R<()> {
        self.classes.unify(ta, tb).map_err(|m| self.error(pos, m))
    }

    fn number(&self) -> Ty {
        Ty::Class(self.known().number)
    }

    fn boolean(&self) -> Ty {
        Ty::Class(self.known().boolean)
    }

    fn string(&self) -> Ty {
        Ty::Class(self.known().string)
    }

    fn object(&self) -> Ty {
        Ty::Class(self.known().object)
    }

    /// A std class by simple name, if the class path has it (`MovieClip`, `Array`, ...).
    fn std_class(&mut self, name: &str) -> R<Option<ClassId>> {
        self.try_load(&TypePath::simple(name))
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod corpus_tests;
