//! Code generation: typed classes to AVM1 action blocks, laid out as MTASC does.
//!
//! Each class becomes one DoInitAction block (all classes one block with `-group`):
//!
//! ```text
//! if (!a.b.C) {                                   // defined once, whatever loads it
//!     if (!_global.a) _global.a = new Object();   // each missing package
//!     _global.a.b.C = function (...) {...};       // the constructor, kept in register 1
//!     C extends Super;                           // Extends (SWF 6: __proto__/__constructor__)
//!     proto = C.prototype;                       // register 2
//!     proto.m = function ...; C.s = function ...; // methods, statics
//!     proto.addProperty("p", __get__p, __set__p); // getters and setters
//!     C implements I, J;                         // ImplementsOp (left out for SWF 6)
//!     ASSetPropFlags(proto, null, 1);            // methods hidden from for-in
//!     proto.v = init; C.sv = init;               // variable initialisers
//! }
//! ```
//!
//! With `-main`, a DoAction after the classes calls `Main.main(this)`.
//!
//! SWF 6 output uses only Flash Player 6 actions: functions are `DefineFunction` with
//! every local a variable, `super` goes through `prototype.__proto__`/`__constructor__`,
//! casts to classes pass the value unchanged. `try`/`throw` are written as at SWF 7, as
//! MTASC writes them (a Flash Player 6 cannot run them; later players run the SWF).

pub mod asm;
pub mod frame;
pub mod func;
pub mod pool;

use crate::ast::{AccessorKind, FunctionMember, Member, TypePath};
use crate::error::{Diagnostic, Pos, SourceMap};
use crate::options::{Options, TraceMode};
use crate::swfgen::{ClassBlock, GROUP_EXPORT_NAME, MAIN_MARKER};
use crate::tast::{TypedClass, TypedProgram};

use asm::{Assembler, PushValue};
use func::{FnGen, FunctionKind, CLASS_REGISTER, PROTOTYPE_REGISTER};
use pool::ConstantPool;
use swf::avm1::types::Action;

/// MTASC refuses a class whose code reaches 32K: AVM1 jumps cannot span more.
const CLASS_SIZE_LIMIT: usize = 1 << 15;

/// The options code generation depends on.
#[derive(Clone, Debug)]
pub struct CodegenOptions {
    pub version: u8,
    pub trace: TraceMode,
    pub group: bool,
    /// Threads generating classes side by side (the output is the same for any number).
    pub threads: crate::parallel::Threads,
}

impl CodegenOptions {
    pub fn from_options(opts: &Options, version: u8) -> CodegenOptions {
        CodegenOptions {
            version,
            trace: opts.trace.clone(),
            group: opts.group,
            threads: crate::parallel::Threads::from_env(),
        }
    }
}

/// The action blocks of a program: one per class (or one with `-group`), and the main call.
#[derive(Debug, Default)]
pub struct Generated {
    pub classes: Vec<ClassBlock>,
    pub main: Option<Vec<u8>>,
}

/// What one action block's code shares: its constant pool, the class being compiled.
pub struct BlockCtx<'p> {
    pub pool: ConstantPool,
    pub opts: &'p CodegenOptions,
    pub sources: &'p SourceMap,
    pub class: &'p TypedClass,
}

impl BlockCtx<'_> {
    /// The file as given and the 1-based line of a position, for `-trace`.
    pub fn file_and_line(&self, pos: Pos) -> (String, usize) {
        let file = self.sources.get(pos.file);
        (file.path.clone(), file.line_col(pos.min as usize).0)
    }

    pub fn too_large(&self) -> Diagnostic {
        Diagnostic::plain(format!("Class {} excess 32K bytecode limit, please split it", self.class.path.dotted()))
    }
}

/// The program's classes, in the typer's order, and with `-main` the call of its main class.
pub fn generate(program: &TypedProgram, sources: &SourceMap, opts: &CodegenOptions) -> Result<Generated, Diagnostic> {
    let classes: Vec<&TypedClass> = program.classes.iter().collect();
    refuse_bad_escapes(&classes)?;
    let blocks = if opts.group { vec![group_block(&classes, sources, opts)?] } else { separate_blocks(&classes, sources, opts)? };
    let main = match &program.main_class {
        Some(main) => Some(main_block(program, main, sources, opts)?),
        None => None,
    };
    Ok(Generated { classes: blocks, main })
}

/// MTASC resolves a string's escapes as it writes the string's code, and stops at the
/// first it cannot read (`"C:\temp\q"`: `syntax error Invalid character 'q'`, over the
/// string): so the first such string of the first class generated is the error.
fn refuse_bad_escapes(classes: &[&TypedClass]) -> Result<(), Diagnostic> {
    match classes.iter().find_map(|c| c.module.bad_escapes.first()) {
        Some(&(pos, byte)) => Err(Diagnostic::error(crate::error::Phase::Syntax, pos, crate::lexer::invalid_character(byte))),
        None => Ok(()),
    }
}

/// One block per class, each with its own constant pool: independent, so generated in
/// parallel; the first error in class order is the one reported, as when generated in turn.
fn separate_blocks(classes: &[&TypedClass], sources: &SourceMap, opts: &CodegenOptions) -> Result<Vec<ClassBlock>, Diagnostic> {
    let class_block = |class: &&TypedClass| {
        let mut ctx = BlockCtx { pool: ConstantPool::new(), opts, sources, class };
        let mut gen = FnGen::top_level(&mut ctx);
        class_code(&mut gen, class, &mut Vec::new())?;
        let asm = std::mem::take(&mut gen.asm);
        let actions = finish_block(&ctx, &asm)?;
        Ok(ClassBlock { export_name: format!("__Packages.{}", class.path.dotted()), actions })
    };
    crate::parallel::map_in_order(classes, opts.threads, class_block).into_iter().collect()
}

fn group_block(classes: &[&TypedClass], sources: &SourceMap, opts: &CodegenOptions) -> Result<ClassBlock, Diagnostic> {
    let mut pool = ConstantPool::new();
    let mut asm = Assembler::new();
    let mut packages_done = Vec::new();
    let mut last_class = None;
    for class in classes {
        let mut ctx = BlockCtx { pool, opts, sources, class };
        let class_start = asm.mark();
        let mut gen = FnGen::top_level(&mut ctx);
        gen.asm = asm;
        class_code(&mut gen, class, &mut packages_done)?;
        asm = std::mem::take(&mut gen.asm);
        if asm.byte_len_since(class_start).map_err(|_| ctx.too_large())? >= CLASS_SIZE_LIMIT {
            return Err(ctx.too_large());
        }
        pool = ctx.pool;
        last_class = Some(*class);
    }
    let actions = match last_class {
        Some(class) => finish_block(&BlockCtx { pool, opts, sources, class }, &asm)?,
        None => {
            let mut bytes = ConstantPool::new().action_bytes();
            bytes.push(0);
            bytes
        }
    };
    Ok(ClassBlock { export_name: GROUP_EXPORT_NAME.to_string(), actions })
}

/// The constant pool, then the code, then End.
fn finish_block(ctx: &BlockCtx, asm: &Assembler) -> Result<Vec<u8>, Diagnostic> {
    let body = asm.finish(true).map_err(|_| ctx.too_large())?;
    // The body ends with End, which the limit does not count.
    let counted = body.len() - 1;
    if !ctx.opts.group && counted >= CLASS_SIZE_LIMIT {
        return Err(ctx.too_large());
    }
    let mut bytes = ctx.pool.action_bytes();
    bytes.extend_from_slice(&body);
    Ok(bytes)
}

/// One class's definition (see the module documentation for the layout).
fn class_code(gen: &mut FnGen, class: &TypedClass, packages_done: &mut Vec<Vec<String>>) -> Result<(), Diagnostic> {
    let decl = &class.module.class;
    let already_defined = gen.asm.new_label();
    gen.push_class(&class.path, false);
    gen.asm.action(Action::Not);
    gen.asm.action(Action::Not);
    gen.asm.jump_if(already_defined);
    register_packages(gen, &class.path.package, packages_done);

    push_package(gen, &class.path.package);
    push_name(gen, &class.path.name);
    let constructor = decl.members.iter().find_map(|m| match m {
        Member::Function(f) if !f.is_static && f.name == decl.path.name && f.kind == AccessorKind::Normal => Some(f),
        _ => None,
    });
    let constructor_code = match constructor.filter(|c| c.func.body.is_some()) {
        Some(c) => gen.function_code(&c.func, FunctionKind::Method, &decl.path.name)?,
        None => default_constructor(gen, class)?,
    };
    gen.asm.function(constructor_code);
    gen.asm.store_register(CLASS_REGISTER);
    gen.asm.action(Action::SetMember);

    if let Some(superclass) = &class.superclass {
        inherit(gen, superclass);
    }
    gen.asm.push(vec![PushValue::Register(CLASS_REGISTER)]);
    push_name(gen, "prototype");
    gen.asm.action(Action::GetMember);
    gen.asm.store_register(PROTOTYPE_REGISTER);
    gen.asm.action(Action::Pop);

    methods(gen, class, constructor)?;
    accessors(gen, class);
    // Flash Player 6 has no ImplementsOp: the interfaces are not recorded at run time.
    if !class.interfaces.is_empty() && gen.ctx.opts.version >= 7 {
        for interface in &class.interfaces {
            gen.push_class(interface, false);
        }
        gen.asm.push(vec![PushValue::Int(class.interfaces.len() as i32), PushValue::Register(CLASS_REGISTER)]);
        gen.asm.action(Action::ImplementsOp);
    }
    // ASSetPropFlags(prototype, null, 1): the methods stay out of for-in.
    gen.asm.push(vec![PushValue::Int(1), PushValue::Null, PushValue::Register(PROTOTYPE_REGISTER), PushValue::Int(3)]);
    push_name(gen, "ASSetPropFlags");
    gen.asm.action(Action::CallFunction);
    gen.asm.action(Action::Pop);
    initialisers(gen, class)?;
    gen.asm.place(already_defined);
    Ok(())
}

fn push_name(gen: &mut FnGen, name: &str) {
    let value = gen.ctx.pool.value(name);
    gen.asm.push_one(value);
}

/// `if (!a) _global.a = new Object(); if (!a.b) _global.a.b = new Object(); ...`
fn register_packages(gen: &mut FnGen, package: &[String], done: &mut Vec<Vec<String>>) {
    for depth in 1..=package.len() {
        let prefix = &package[..depth];
        if done.iter().any(|p| p == prefix) {
            continue;
        }
        done.push(prefix.to_vec());
        let exists = gen.asm.new_label();
        push_path(gen, prefix);
        gen.asm.action(Action::Not);
        gen.asm.action(Action::Not);
        gen.asm.jump_if(exists);
        push_package(gen, &prefix[..depth - 1]);
        push_name(gen, &prefix[depth - 1]);
        gen.asm.push_one(PushValue::Int(0));
        push_name(gen, "Object");
        gen.asm.action(Action::NewObject);
        gen.asm.action(Action::SetMember);
        gen.asm.place(exists);
    }
}

/// `a.b.c` as `a` GetVariable, then GetMember for each following name.
fn push_path(gen: &mut FnGen, path: &[String]) {
    for (i, segment) in path.iter().enumerate() {
        push_name(gen, segment);
        gen.asm.action(if i == 0 { Action::GetVariable } else { Action::GetMember });
    }
}

/// The package object, reached from `_global` (where classes are defined).
fn push_package(gen: &mut FnGen, package: &[String]) {
    push_name(gen, "_global");
    gen.asm.action(Action::GetVariable);
    for segment in package {
        push_name(gen, segment);
        gen.asm.action(Action::GetMember);
    }
}

/// A class without a constructor gets an empty one, calling the superclass constructor.
fn default_constructor(gen: &mut FnGen, class: &TypedClass) -> Result<asm::FunctionCode, Diagnostic> {
    let empty = crate::ast::Function {
        name: None,
        params: Vec::new(),
        ret: None,
        body: Some(crate::ast::Block { stmts: Vec::new(), pos: class.module.class.pos }),
        pos: class.module.class.pos,
    };
    gen.function_code(&empty, FunctionKind::Method, &class.path.name)
}

/// `Extends`, or for SWF 6 `prototype.__proto__` and `prototype.__constructor__` by hand.
fn inherit(gen: &mut FnGen, superclass: &TypePath) {
    if gen.ctx.opts.version <= 6 {
        for (field, of_prototype) in [("__proto__", true), ("__constructor__", false)] {
            gen.asm.push_one(PushValue::Register(CLASS_REGISTER));
            push_name(gen, "prototype");
            gen.asm.action(Action::GetMember);
            push_name(gen, field);
            gen.push_class(superclass, false);
            if of_prototype {
                push_name(gen, "prototype");
                gen.asm.action(Action::GetMember);
            }
            gen.asm.action(Action::SetMember);
        }
    } else {
        gen.asm.push_one(PushValue::Register(CLASS_REGISTER));
        gen.push_class(superclass, false);
        gen.asm.action(Action::Extends);
    }
}

fn holder(is_static: bool) -> PushValue {
    PushValue::Register(if is_static { CLASS_REGISTER } else { PROTOTYPE_REGISTER })
}

/// Methods on the prototype, static methods on the class; accessors as `__get__x`/`__set__x`.
fn methods(gen: &mut FnGen, class: &TypedClass, constructor: Option<&FunctionMember>) -> Result<(), Diagnostic> {
    for member in &class.module.class.members {
        let Member::Function(f) = member else { continue };
        if f.func.body.is_none() || constructor.is_some_and(|c| std::ptr::eq(c, f)) {
            continue;
        }
        let (slot, kind) = match f.kind {
            AccessorKind::Normal => (f.name.clone(), FunctionKind::Method),
            AccessorKind::Getter => (format!("__get__{}", f.name), FunctionKind::Method),
            AccessorKind::Setter => (format!("__set__{}", f.name), FunctionKind::Setter { property: &f.name }),
        };
        gen.asm.push_one(holder(f.is_static));
        push_name(gen, &slot);
        let code = gen.function_code(&f.func, kind, &f.name)?;
        gen.asm.function(code);
        gen.asm.action(Action::SetMember);
    }
    Ok(())
}

/// `holder.addProperty(name, getter, setter)` for each property with accessors, in order.
fn accessors(gen: &mut FnGen, class: &TypedClass) {
    let members = &class.module.class.members;
    let mut done: Vec<(&str, bool)> = Vec::new();
    for member in members {
        let Member::Function(f) = member else { continue };
        if f.kind == AccessorKind::Normal || f.func.body.is_none() || done.contains(&(f.name.as_str(), f.is_static)) {
            continue;
        }
        done.push((f.name.as_str(), f.is_static));
        let has = |kind| {
            members.iter().any(|m| matches!(m, Member::Function(g) if g.name == f.name && g.is_static == f.is_static && g.kind == kind && g.func.body.is_some()))
        };
        for (kind, prefix) in [(AccessorKind::Setter, "__set__"), (AccessorKind::Getter, "__get__")] {
            if has(kind) {
                gen.asm.push_one(holder(f.is_static));
                push_name(gen, &format!("{prefix}{}", f.name));
                gen.asm.action(Action::GetMember);
            } else {
                gen.asm.empty_function();
            }
        }
        push_name(gen, &f.name);
        gen.asm.push(vec![PushValue::Int(3), holder(f.is_static)]);
        push_name(gen, "addProperty");
        gen.asm.action(Action::CallMethod);
        gen.asm.action(Action::Pop);
    }
}

/// Variable initialisers: instance ones on the prototype (as Flash and MTASC do), static
/// ones on the class.
fn initialisers(gen: &mut FnGen, class: &TypedClass) -> Result<(), Diagnostic> {
    for member in &class.module.class.members {
        let Member::Var(v) = member else { continue };
        let Some(init) = &v.init else { continue };
        gen.asm.push_one(holder(v.is_static));
        push_name(gen, &v.name);
        gen.expr(init, true)?;
        gen.asm.action(Action::SetMember);
    }
    Ok(())
}

/// The frame's `Main.main(this)`, its pool starting with MTASC's marker.
fn main_block(program: &TypedProgram, main: &TypePath, sources: &SourceMap, opts: &CodegenOptions) -> Result<Vec<u8>, Diagnostic> {
    let Some(class) = program.classes.iter().find(|c| c.path == *main) else {
        return Err(Diagnostic::plain("Main entry point not found"));
    };
    let mut ctx = BlockCtx { pool: ConstantPool::new(), opts, sources, class };
    let mut gen = FnGen::top_level(&mut ctx);
    push_name(&mut gen, MAIN_MARKER);
    gen.asm.store_register(0);
    gen.asm.action(Action::Pop);
    push_name(&mut gen, "this");
    gen.asm.action(Action::GetVariable);
    gen.asm.push_one(PushValue::Int(1));
    gen.push_class(main, false);
    push_name(&mut gen, "main");
    gen.asm.action(Action::CallMethod);
    gen.asm.action(Action::Pop);
    let asm = std::mem::take(&mut gen.asm);
    finish_block(&ctx, &asm)
}

#[cfg(test)]
mod tests;
