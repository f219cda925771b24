//! Typed programs built by hand, and the listing of what is generated for them.
//!
//! A test states the bindings by hand; the function scopes, which the typer records as it
//! types, are filled in by `class` the same way (see `scope_of`): parameters and `var`s
//! in registers, names written in a nested function in variables, `this`, `super` and
//! `arguments` preloaded where used.

use std::cell::Cell;
use std::convert::Infallible;

use rustc_hash::{FxHashMap, FxHashSet};
use swf::avm1::read::Reader;
use swf::avm1::types::{Action, Value};

use super::super::*;
use crate::ast::*;
use crate::error::{FileId, SourceFile};
use crate::tast::{Binding, Builtin, FunctionScope, Local, Storage};

// ----- building typed programs -----

#[derive(Default)]
pub(super) struct Build {
    next: u32,
    pub bindings: FxHashMap<NodeId, Binding>,
}

pub(super) fn p() -> Pos {
    Pos::new(FileId(0), 0, 0)
}

impl Build {
    pub(super) fn e(&mut self, kind: ExprKind) -> Expr {
        self.next += 1;
        Expr { id: NodeId(self.next), kind, pos: p() }
    }
    pub(super) fn bound(&mut self, name: &str, binding: Binding) -> Expr {
        let e = self.e(ExprKind::Ident(name.into()));
        self.bindings.insert(e.id, binding);
        e
    }
    pub(super) fn local(&mut self, name: &str) -> Expr {
        self.bound(name, Binding::Local(name.into()))
    }
    pub(super) fn member(&mut self, name: &str) -> Expr {
        self.bound(name, Binding::Member(name.into()))
    }
    pub(super) fn global(&mut self, name: &str) -> Expr {
        self.bound(name, Binding::Global(name.into()))
    }
    pub(super) fn class_ref(&mut self, name: &str) -> Expr {
        self.bound(name, Binding::Class(TypePath::simple(name)))
    }
    pub(super) fn int(&mut self, n: i32) -> Expr {
        self.e(ExprKind::Int(n))
    }
    pub(super) fn str(&mut self, s: &str) -> Expr {
        self.e(ExprKind::String(s.into()))
    }
    pub(super) fn field(&mut self, object: Expr, name: &str) -> Expr {
        self.e(ExprKind::Field(Box::new(object), name.into()))
    }
    pub(super) fn bin(&mut self, op: BinaryOp, a: Expr, b: Expr) -> Expr {
        self.e(ExprKind::Binary(op, Box::new(a), Box::new(b)))
    }
    pub(super) fn call(&mut self, callee: Expr, args: Vec<Expr>) -> Expr {
        self.e(ExprKind::Call(Box::new(callee), args))
    }
    pub(super) fn assign(&mut self, target: Expr, value: Expr) -> Expr {
        self.e(ExprKind::Assign { op: None, target: Box::new(target), value: Box::new(value) })
    }
    pub(super) fn trace(&mut self, value: Expr) -> Stmt {
        let t = self.bound("trace", Binding::Builtin(Builtin::Trace));
        let c = self.call(t, vec![value]);
        expr_stmt(c)
    }
}

pub(super) fn stmt(kind: StmtKind) -> Stmt {
    Stmt { kind, pos: p() }
}
pub(super) fn expr_stmt(e: Expr) -> Stmt {
    stmt(StmtKind::Expr(e))
}
pub(super) fn var(name: &str, init: Option<Expr>) -> Stmt {
    stmt(StmtKind::Var(vec![VarDecl { name: name.into(), ty: None, init, pos: p() }]))
}
pub(super) fn block(stmts: Vec<Stmt>) -> Block {
    Block { stmts, pos: p() }
}
thread_local! {
    static FUNCTIONS_MADE: Cell<u32> = const { Cell::new(0) };
}

/// A function, at a position of its own (function scopes are found by position).
pub(super) fn function(params: &[&str], body: Vec<Stmt>) -> Function {
    let n = FUNCTIONS_MADE.with(|made| {
        made.set(made.get() + 1);
        made.get()
    });
    Function {
        name: None,
        params: params.iter().map(|n| Param { name: n.to_string(), ty: None, pos: p() }).collect(),
        ret: None,
        body: Some(block(body)),
        pos: Pos::new(FileId(0), n as usize, n as usize),
    }
}
pub(super) fn method(name: &str, is_static: bool, func: Function) -> Member {
    Member::Function(FunctionMember { name: name.into(), kind: AccessorKind::Normal, is_static, visibility: Visibility::Public, func, pos: p() })
}
pub(super) fn accessor(name: &str, kind: AccessorKind, func: Function) -> Member {
    Member::Function(FunctionMember { name: name.into(), kind, is_static: false, visibility: Visibility::Public, func, pos: p() })
}
pub(super) fn field_var(name: &str, is_static: bool, init: Option<Expr>) -> Member {
    Member::Var(VarMember { name: name.into(), ty: None, init, is_static, visibility: Visibility::Public, pos: p() })
}

pub(super) fn path(dotted: &str) -> TypePath {
    let mut parts: Vec<String> = dotted.split('.').map(str::to_string).collect();
    let name = parts.pop().unwrap();
    TypePath { package: parts, name }
}

pub(super) fn class(b: Build, dotted: &str, superclass: Option<&str>, members: Vec<Member>) -> TypedClass {
    let path = path(dotted);
    let mut functions = FxHashMap::default();
    for member in &members {
        match member {
            Member::Function(f) => {
                let constructor_of_subclass = f.name == path.name && superclass.is_some();
                scope_of(&f.func, &b.bindings, constructor_of_subclass, f.kind == AccessorKind::Setter, &mut functions);
            }
            Member::Var(v) => v.init.iter().for_each(|e| nested_in_expr(e, &b.bindings, &mut functions)),
        }
    }
    if !members.iter().any(|m| matches!(m, Member::Function(f) if f.name == path.name)) {
        let implicit = superclass.is_some();
        functions.insert(p(), FunctionScope { super_: implicit, implicit_super_call: implicit, ..FunctionScope::default() });
    }
    TypedClass {
        file: FileId(0),
        module: std::sync::Arc::new(Module {
            imports: Vec::new(),
            class: ClassDecl {
                path: path.clone(),
                is_interface: false,
                is_intrinsic: false,
                is_dynamic: false,
                extends: Vec::new(),
                implements: Vec::new(),
                members,
                pos: p(),
                name_pos: p(),
                body_pos: p(),
            },
            more_classes: Vec::new(),
            bad_escapes: Vec::new(),
            warnings: Vec::new(),
        }),
        path,
        superclass: superclass.map(self::path),
        interfaces: Vec::new(),
        super_accessors: Vec::new(),
        bindings: b.bindings,
        package_hidden: Default::default(),
        renewed_locals: Default::default(),
        functions,
    }
}

/// What the typer records for `f` (and, under their own positions, the functions in it).
fn scope_of(f: &Function, bindings: &FxHashMap<NodeId, Binding>, constructor_of_subclass: bool, setter: bool, out: &mut FxHashMap<Pos, FunctionScope>) {
    let mut facts = Facts { bindings, out, locals: Vec::new(), written_inside: FxHashSet::default(), scope: FunctionScope::default() };
    for param in &f.params {
        facts.declare(&param.name);
    }
    let Ok(()) = walk_stmts(&mut facts, f.body.as_ref().map_or(&[], |b| &b.stmts));
    let Facts { locals, written_inside, mut scope, .. } = facts;
    scope.locals = locals
        .into_iter()
        .map(|name| {
            let storage = if written_inside.contains(&name) { Storage::Variable } else { Storage::Register };
            Local { name, storage }
        })
        .collect();
    scope.implicit_super_call = constructor_of_subclass && !scope.super_;
    scope.super_ |= scope.implicit_super_call;
    scope.this |= setter;
    out.insert(f.pos, scope);
}

/// The function expressions of a variable initialiser, each with its scope.
fn nested_in_expr(e: &Expr, bindings: &FxHashMap<NodeId, Binding>, out: &mut FxHashMap<Pos, FunctionScope>) {
    let mut facts = Facts { bindings, out, locals: Vec::new(), written_inside: FxHashSet::default(), scope: FunctionScope::default() };
    let Ok(()) = walk_expr(&mut facts, e);
}

struct Facts<'b, 'o> {
    bindings: &'b FxHashMap<NodeId, Binding>,
    out: &'o mut FxHashMap<Pos, FunctionScope>,
    locals: Vec<String>,
    written_inside: FxHashSet<String>,
    scope: FunctionScope,
}

impl Facts<'_, '_> {
    fn declare(&mut self, name: &str) {
        if !self.locals.iter().any(|l| l == name) {
            self.locals.push(name.to_string());
        }
    }
}

impl<'a> Visitor<'a> for Facts<'_, '_> {
    fn stmt(&mut self, s: &'a Stmt) -> Result<Step, Infallible> {
        match &s.kind {
            StmtKind::Var(decls) | StmtKind::For { init: Some(ForInit::Var(decls)), .. } => decls.iter().for_each(|d| self.declare(&d.name)),
            StmtKind::ForIn { target: ForInTarget::Var(d), .. } => self.declare(&d.name),
            StmtKind::Try { catches, .. } => catches.iter().for_each(|c| self.declare(&c.name)),
            StmtKind::Function(f) => {
                f.name.iter().for_each(|n| self.declare(n));
                self.scope.hoisted.push(f.clone());
            }
            _ => {}
        }
        Ok(Step::Into)
    }

    fn expr(&mut self, e: &'a Expr) -> Result<Step, Infallible> {
        match (&e.kind, self.bindings.get(&e.id)) {
            (ExprKind::This, _) | (_, Some(Binding::Member(_))) => self.scope.this = true,
            (ExprKind::Super, _) => self.scope.super_ = true,
            (_, Some(Binding::Arguments)) => self.scope.arguments = true,
            (ExprKind::Ident(name), Some(Binding::With(_))) => {
                self.written_inside.insert(name.clone());
            }
            _ => {}
        }
        Ok(Step::Into)
    }

    /// A nested function: its own scope, and every name written in it kept in a variable here.
    fn function(&mut self, f: &'a Function) -> Result<Step, Infallible> {
        scope_of(f, self.bindings, false, false, self.out);
        let mut names = Names(&mut self.written_inside);
        let Ok(()) = walk_stmts(&mut names, f.body.as_ref().map_or(&[], |b| &b.stmts));
        Ok(Step::Over)
    }
}

/// Every identifier written, nested functions included.
struct Names<'n>(&'n mut FxHashSet<String>);

impl<'a> Visitor<'a> for Names<'_> {
    fn expr(&mut self, e: &'a Expr) -> Result<Step, Infallible> {
        if let ExprKind::Ident(name) = &e.kind {
            self.0.insert(name.clone());
        }
        Ok(Step::Into)
    }
}

pub(super) fn options() -> CodegenOptions {
    CodegenOptions { version: 8, trace: TraceMode::Action, group: false, threads: crate::parallel::Threads::Exactly(1) }
}

pub(super) fn sources() -> SourceMap {
    let mut map = SourceMap::default();
    map.add(SourceFile::new("T.as", "class T {\n}\n"));
    map
}

pub(super) fn compile(classes: Vec<TypedClass>, opts: &CodegenOptions) -> Generated {
    let program = TypedProgram { classes, main_class: None };
    generate(&program, &sources(), opts).expect("generates")
}

// ----- listing the generated actions -----

/// One line per action, constants resolved, function bodies indented under their header.
pub(super) fn listing(bytes: &[u8]) -> Vec<String> {
    let mut lines = Vec::new();
    list_into(bytes, &[], "", &mut lines);
    lines
}

pub(super) fn list_into(bytes: &[u8], outer_pool: &[String], indent: &str, lines: &mut Vec<String>) {
    let mut pool: Vec<String> = outer_pool.to_vec();
    let mut reader = Reader::new(bytes, 8);
    while !reader.get_ref().is_empty() {
        let action = reader.read_action().expect("decodable action");
        let text = match &action {
            Action::ConstantPool(p) => {
                pool = p.strings.iter().map(|s| s.to_string_lossy(swf::UTF_8)).collect();
                format!("pool {}", pool.join(","))
            }
            Action::Push(push) => {
                let values: Vec<String> = push.values.iter().map(|v| value_text(v, &pool)).collect();
                format!("push {}", values.join(", "))
            }
            Action::DefineFunction2(f) => {
                let params: Vec<String> = f
                    .params
                    .iter()
                    .map(|p| match p.register_index {
                        Some(r) => format!("{}:r{}", p.name.to_string_lossy(swf::UTF_8), r),
                        None => p.name.to_string_lossy(swf::UTF_8),
                    })
                    .collect();
                lines.push(format!("{indent}function({}) regs={} flags={:?}", params.join(","), f.register_count, f.flags));
                list_into(f.actions, &pool, &format!("{indent}  "), lines);
                continue;
            }
            Action::DefineFunction(f) if !(f.params.is_empty() && f.actions.is_empty()) => {
                let params: Vec<String> = f.params.iter().map(|p| p.to_string_lossy(swf::UTF_8)).collect();
                lines.push(format!("{indent}function({}) v1", params.join(",")));
                list_into(f.actions, &pool, &format!("{indent}  "), lines);
                continue;
            }
            Action::StoreRegister(s) => format!("store r{}", s.register),
            Action::Jump(j) => format!("jump {}", j.offset),
            Action::If(i) => format!("if {}", i.offset),
            Action::End => "end".into(),
            other => format!("{other:?}"),
        };
        lines.push(format!("{indent}{text}"));
    }
}

pub(super) fn value_text(value: &Value, pool: &[String]) -> String {
    match value {
        Value::ConstantPool(i) => format!("'{}'", pool[*i as usize]),
        Value::Str(s) => format!("\"{}\"", s.to_string_lossy(swf::UTF_8)),
        Value::Register(r) => format!("r{r}"),
        Value::Int(i) => i.to_string(),
        Value::Double(d) => format!("{d}d"),
        Value::Bool(b) => b.to_string(),
        Value::Null => "null".into(),
        Value::Undefined => "undefined".into(),
        Value::Float(f) => format!("{f}f"),
    }
}

/// The listing of the one method `name` of the first class (its body lines, unindented).
pub(super) fn method_listing(generated: &Generated, name: &str) -> Vec<String> {
    method_listing_in(&generated.classes[0].actions, name)
}

pub(super) fn method_listing_in(actions: &[u8], name: &str) -> Vec<String> {
    let lines = listing(actions);
    let start = lines.iter().position(|l| l.starts_with(&format!("push r2, '{name}'")) || l.ends_with(&format!("'{name}'"))).expect("method stored");
    let header = lines[start + 1..].iter().position(|l| l.starts_with("function(")).expect("function") + start + 1;
    let mut body = vec![lines[header].clone()];
    body.extend(lines[header + 1..].iter().take_while(|l| l.starts_with("  ")).map(|l| l[2..].to_string()));
    body
}

