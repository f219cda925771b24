//! Typer tests: small programs held in memory over the embedded std, and the book's
//! classes from `as2/`. Expected messages are MTASC's, written out in full.

use std::borrow::Cow;

use super::*;
use crate::ast::{Expr, ExprKind, Module, NodeId, Stmt, StmtKind};
use crate::error::PosStyle;
use crate::tast::Type;

/// The result of typing `files` (`(path, text)`) with `roots` named on the command line.
struct Run {
    result: Result<Typed, Failure>,
    sources: SourceMap,
}

fn run_with(files: &[(&str, &str)], roots: &[&str], opts: &TyperOptions) -> Run {
    let mut cp = ClassPath::empty();
    cp.add_files("", files.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(opts.version);
    let roots: Vec<TypePath> = roots.iter().map(|r| crate::classpath::class_name(r)).collect();
    let mut sources = SourceMap::default();
    let result = type_program(&cp, &roots, opts, &mut sources);
    Run { result, sources }
}

fn opts() -> TyperOptions {
    TyperOptions { version: 8, ..TyperOptions::default() }
}

fn run(files: &[(&str, &str)]) -> Run {
    let roots: Vec<&str> = files.iter().take(1).map(|(p, _)| *p).collect();
    run_with(files, &roots, &opts())
}

impl Run {
    fn error(&self) -> String {
        match &self.result {
            Ok(_) => panic!("expected an error, typing succeeded"),
            Err(f) => self.sources.render(&f.error, PosStyle::Java),
        }
    }

    fn ok(&self) -> &Typed {
        match &self.result {
            Ok(t) => t,
            Err(f) => panic!("unexpected error: {}", self.sources.render(&f.error, PosStyle::Java)),
        }
    }

    fn warnings(&self) -> Vec<String> {
        let list = match &self.result {
            Ok(t) => &t.warnings,
            Err(f) => &f.warnings,
        };
        list.iter().map(|w| self.sources.render(w, PosStyle::Java)).collect()
    }

    fn class(&self, name: &str) -> &TypedClass {
        self.ok().program.classes.iter().find(|c| c.path.dotted() == name).expect("class generated")
    }
}

/// Every identifier node of a module with its name, in source order.
fn idents(module: &Module) -> Vec<(NodeId, String)> {
    let mut out = Vec::new();
    for m in &module.class.members {
        match m {
            crate::ast::Member::Var(v) => {
                if let Some(e) = &v.init {
                    expr_idents(e, &mut out);
                }
            }
            crate::ast::Member::Function(f) => {
                if let Some(b) = &f.func.body {
                    b.stmts.iter().for_each(|s| stmt_idents(s, &mut out));
                }
            }
        }
    }
    out
}

fn stmt_idents(s: &Stmt, out: &mut Vec<(NodeId, String)>) {
    let mut e = |x: &Expr, out: &mut Vec<(NodeId, String)>| expr_idents(x, out);
    match &s.kind {
        StmtKind::Var(decls) => decls.iter().filter_map(|d| d.init.as_ref()).for_each(|x| e(x, out)),
        StmtKind::Expr(x) | StmtKind::Throw(x) | StmtKind::Return(Some(x)) => e(x, out),
        StmtKind::Block(b) => b.stmts.iter().for_each(|s| stmt_idents(s, out)),
        StmtKind::If { cond, then, otherwise } => {
            e(cond, out);
            stmt_idents(then, out);
            if let Some(o) = otherwise {
                stmt_idents(o, out);
            }
        }
        StmtKind::While { cond, body } | StmtKind::DoWhile { body, cond } => {
            e(cond, out);
            stmt_idents(body, out);
        }
        StmtKind::For { init, cond, update, body } => {
            match init {
                Some(crate::ast::ForInit::Var(decls)) => {
                    decls.iter().filter_map(|d| d.init.as_ref()).for_each(|x| e(x, out))
                }
                Some(crate::ast::ForInit::Exprs(xs)) => xs.iter().for_each(|x| e(x, out)),
                None => {}
            }
            if let Some(c) = cond {
                e(c, out);
            }
            update.iter().for_each(|x| e(x, out));
            stmt_idents(body, out);
        }
        _ => {}
    }
}

fn expr_idents(e: &Expr, out: &mut Vec<(NodeId, String)>) {
    match &e.kind {
        ExprKind::Ident(n) => out.push((e.id, n.clone())),
        ExprKind::Field(o, _) => expr_idents(o, out),
        ExprKind::Index(a, b) | ExprKind::Binary(_, a, b) => {
            expr_idents(a, out);
            expr_idents(b, out);
        }
        ExprKind::Assign { target, value, .. } => {
            expr_idents(target, out);
            expr_idents(value, out);
        }
        ExprKind::Call(c, args) | ExprKind::New(c, args) => {
            expr_idents(c, out);
            args.iter().for_each(|a| expr_idents(a, out));
        }
        ExprKind::Unary(_, x) | ExprKind::Paren(x) => expr_idents(x, out),
        ExprKind::Update { target, .. } => expr_idents(target, out),
        ExprKind::Conditional(a, b, c) => {
            expr_idents(a, out);
            expr_idents(b, out);
            expr_idents(c, out);
        }
        ExprKind::Array(xs) | ExprKind::Sequence(xs) => xs.iter().for_each(|x| expr_idents(x, out)),
        ExprKind::Object(fields) => fields.iter().for_each(|(_, x)| expr_idents(x, out)),
        _ => {}
    }
}

/// `name → binding` for every identifier of the class, checking each has one.
fn ident_bindings(class: &TypedClass) -> Vec<(String, Binding)> {
    idents(&class.module)
        .into_iter()
        .map(|(id, name)| {
            let b = class.bindings.get(&id).unwrap_or_else(|| panic!("identifier {name} has no binding")).clone();
            (name, b)
        })
        .collect()
}

fn binding_of(class: &TypedClass, name: &str) -> Binding {
    ident_bindings(class).into_iter().find(|(n, _)| n == name).map(|(_, b)| b).expect("identifier present")
}

fn tp(dotted: &str) -> TypePath {
    let mut parts: Vec<String> = dotted.split('.').map(str::to_string).collect();
    let name = parts.pop().unwrap();
    TypePath { package: parts, name }
}

// ---- the book's classes ----

const IK_PROBE: &str = "class IkProbe { static function watch(mc:MovieClip):Void { } }";

fn book_class(name: &str) -> String {
    let path = format!("{}/../as2/{name}.as", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("read {path}"))
}

fn run_book(name: &str) -> Run {
    let text = book_class(name);
    let file = format!("{name}.as");
    let files = [(file.as_str(), text.as_str()), ("IkProbe.as", IK_PROBE)];
    run_with(&files, &[file.as_str()], &TyperOptions { main: true, ..opts() })
}

const BOOK: [&str; 12] = [
    "Ch14_01",
    "Ch14_02",
    "Ch14_03",
    "Ch14_04",
    "Ch14_05",
    "Ch14_06",
    "Ch14_07",
    "Ch14_08",
    "Ch14_09",
    "DragTwoSegmentsInline",
    "LawOfCosinesBendOther",
    "ReachWithReachFunction",
];

#[test]
fn every_book_class_types_and_every_identifier_is_bound() {
    for name in BOOK {
        let r = run_book(name);
        let typed = r.ok();
        assert_eq!(typed.program.main_class, Some(tp(name)), "{name}");
        let class = r.class(name);
        assert_eq!(class.superclass, Some(tp("MovieClip")), "{name}");
        let bindings = ident_bindings(class);
        assert!(!bindings.is_empty(), "{name}");
    }
}

#[test]
fn book_bindings_of_ch14_07() {
    let r = run_book("Ch14_07");
    let c = r.class("Ch14_07");
    let member = |n: &str| Binding::Member(n.to_string());
    let local = |n: &str| Binding::Local(n.to_string());
    assert_eq!(binding_of(c, "seg0"), member("seg0"));
    assert_eq!(binding_of(c, "_xmouse"), member("_xmouse"));
    assert_eq!(binding_of(c, "reach"), member("reach"));
    assert_eq!(binding_of(c, "segLength"), member("segLength"));
    assert_eq!(binding_of(c, "target"), local("target"));
    assert_eq!(binding_of(c, "i"), local("i"));
    assert_eq!(binding_of(c, "x"), local("x"));
    assert_eq!(binding_of(c, "Math"), Binding::Class(tp("Math")));
    assert_eq!(binding_of(c, "mc"), local("mc"));
    assert_eq!(binding_of(c, "Ch14_07"), Binding::Class(tp("Ch14_07")));
    assert_eq!(binding_of(c, "IkProbe"), Binding::Class(tp("IkProbe")));
    // The program is the book class and the probe, not the std's intrinsic classes.
    let names: Vec<String> = r.ok().program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["Ch14_07".to_string(), "IkProbe".to_string()]);
}

#[test]
fn ch14_07_reuses_the_loop_variable_with_a_warning() {
    let r = run_book("Ch14_07");
    r.ok();
    let w = r.warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].starts_with("Ch14_07.as:"), "{w:?}");
    assert!(w[0].ends_with(": Warning Local variable i used outside of the block declaring it"), "{w:?}");
}

#[test]
fn ch14_02_redeclares_locals_with_warnings() {
    let r = run_book("DragTwoSegmentsInline");
    r.ok();
    let w = r.warnings();
    let redefinitions: Vec<&String> = w.iter().filter(|m| m.contains("Local variable redefinition")).collect();
    assert_eq!(redefinitions.len(), 3, "{w:?}");
    assert!(redefinitions[0].ends_with(": Warning Local variable redefinition : dx"), "{w:?}");
}
