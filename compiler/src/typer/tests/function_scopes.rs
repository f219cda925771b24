//! What the typer hands the code generator besides bindings: each function's scope (its
//! locals and where they live, `this`/`super`/`arguments`),
//! the built-in calls, and the order classes are written in.

use super::*;
use crate::tast::{FunctionScope, Storage};

/// Method `name` of `class`.
fn method<'c>(class: &'c TypedClass, name: &str) -> &'c crate::ast::FunctionMember {
    let method = class.module.class.members.iter().find_map(|m| match m {
        crate::ast::Member::Function(f) if f.name == name => Some(f),
        _ => None,
    });
    method.unwrap_or_else(|| panic!("no method {name}"))
}

/// The scope of method `name` of `class`.
fn scope<'c>(class: &'c TypedClass, name: &str) -> &'c FunctionScope {
    class.functions.get(&method(class, name).func.pos).unwrap_or_else(|| panic!("no scope for {name}"))
}

fn locals(scope: &FunctionScope) -> Vec<(&str, Storage)> {
    scope.locals.iter().map(|l| (l.name.as_str(), l.storage)).collect()
}

fn typed_at(version: u8, a: &str) -> Run {
    run_with(&[("A.as", a)], &["A.as"], &TyperOptions { version, ..opts() })
}

#[test]
fn locals_are_listed_once_in_order_and_kept_in_registers_unless_found_by_name() {
    let a = "class A {\n    function f(p, q) {\n        var x = 1;\n        for (var k in p) { var x = 2; }\n        try { q(); } catch (e) { var w; }\n        var inner = function(y) { return y + x; };\n        var g = function(shadow) { return shadow; };\n        var shadow = 0;\n        with (p) { var seen = hidden; }\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let f = scope(r.class("A"), "f");
    // `x` is read by a function expression, `shadow` written in a function expression (its
    // own parameter there: MTASC's rule goes by the name as written), `hidden` looked up
    // through `with` (not a local, so nothing to keep).
    assert_eq!(
        locals(f),
        [
            ("p", Storage::Register),
            ("q", Storage::Register),
            ("x", Storage::Variable),
            ("k", Storage::Register),
            ("e", Storage::Register),
            ("w", Storage::Register),
            ("inner", Storage::Register),
            ("g", Storage::Register),
            ("shadow", Storage::Variable),
            ("seen", Storage::Register),
        ]
    );
    // MTASC's grammar has no function statements: nothing to hoist.
    assert!(f.hoisted.is_empty());
    let with_name = "class A {\n    function f(p) {\n        var hidden = 1;\n        with (p) { trace(hidden); }\n    }\n}\n";
    let r = run(&[("A.as", with_name)]);
    assert_eq!(locals(scope(r.class("A"), "f")), [("p", Storage::Register), ("hidden", Storage::Variable)]);
}

#[test]
fn at_swf6_every_local_is_a_variable() {
    let a = "class A {\n    function f(p) {\n        var x = p;\n    }\n}\n";
    let r = typed_at(6, a);
    assert_eq!(locals(scope(r.class("A"), "f")), [("p", Storage::Variable), ("x", Storage::Variable)]);
}

#[test]
fn this_super_and_arguments_are_needed_only_where_used() {
    let base = "class Base {\n    function Base() {}\n    function m() {}\n}\n";
    let a = "class A extends Base {\n    var n:Number;\n    function A() {}\n    function plain() { var x = 1; }\n    function member() { return n; }\n    function own() { return this; }\n    function up() { super.m(); }\n    function args() { return arguments.length; }\n    function hidden() { var arguments = 1; return arguments; }\n    function set size(v:Number):Void {}\n}\n";
    let r = run(&[("A.as", a), ("Base.as", base)]);
    let c = r.class("A");
    let flags = |name| {
        let s = scope(c, name);
        (s.this, s.super_, s.arguments, s.implicit_super_call)
    };
    assert_eq!(flags("plain"), (false, false, false, false));
    assert_eq!(flags("member"), (true, false, false, false));
    assert_eq!(flags("own"), (true, false, false, false));
    assert_eq!(flags("up"), (false, true, false, false));
    assert_eq!(flags("args"), (false, false, true, false));
    assert_eq!(flags("hidden"), (false, false, false, false), "a local named arguments");
    // MTASC: a constructor of a subclass that never names super calls super() first.
    assert_eq!(flags("A"), (false, true, false, true));
    // A setter returns its getter's value, read on this.
    assert_eq!(flags("size"), (true, false, false, false));
    assert_eq!(bindings_named(c, "arguments")[0], Binding::Arguments);
}

#[test]
fn a_class_without_constructor_has_the_default_one_under_its_position() {
    let base = "class Base {\n    function Base() {}\n}\n";
    let a = "class A extends Base {\n    function m() {}\n}\n";
    let r = run(&[("A.as", a), ("Base.as", base)]);
    let (c, b) = (r.class("A"), r.class("Base"));
    let default_a = &c.functions[&c.module.class.pos];
    assert!(default_a.implicit_super_call && default_a.super_ && default_a.locals.is_empty());
    assert!(!b.functions.contains_key(&b.module.class.pos), "Base declares its constructor");
}

#[test]
fn built_ins_go_by_the_written_name_but_a_static_or_with_holds_its_own() {
    // Checked on MTASC 1.14's SWFs: a local `int` called is ToInteger, a static `int` a call.
    let a = "class A {\n    static function int(v):Number { return 0; }\n    function f(o) {\n        var n = int(1.5);\n        var chr = function(c) { return c; };\n        var s = chr(65);\n        var t = ord();\n        with (o) { trace(1); }\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let c = r.class("A");
    assert_eq!(bindings_named(c, "int"), [Binding::Static { class: tp("A"), name: "int".into() }]);
    assert_eq!(bindings_named(c, "chr"), [Binding::Builtin(Builtin::Chr)]);
    // ord takes one argument to be CharToAscii; without, a call of the global by name.
    assert_eq!(bindings_named(c, "ord"), [Binding::Global("ord".into())]);
    assert_eq!(bindings_named(c, "trace"), [Binding::With("trace".into())]);
    let plain = "class A {\n    function f() {\n        trace(int(chr(65)));\n    }\n}\n";
    let r = run(&[("A.as", plain)]);
    let c = r.class("A");
    assert_eq!(bindings_named(c, "trace"), [Binding::Builtin(Builtin::Trace)]);
    assert_eq!(bindings_named(c, "int"), [Binding::Builtin(Builtin::Int)]);
    assert_eq!(bindings_named(c, "chr"), [Binding::Builtin(Builtin::Chr)]);
}

#[test]
fn a_package_is_hidden_by_a_local_in_reach_or_by_a_variable_local_of_the_function() {
    let thing = "class pkg.Thing {\n    static var n:Number = 1;\n}\n";
    // The first reference comes before `var pkg`: MTASC's typer does not see the local
    // there, but the name is found at run time in the function's variable `pkg`, which
    // the closure makes a variable.
    let a = "class A {\n    function f() {\n        var x = pkg.Thing.n;\n        var pkg = 2;\n        var g = function() { return pkg; };\n    }\n    function h() {\n        var y = pkg.Thing.n;\n        var pkg = 2;\n    }\n}\n";
    let r = run(&[("A.as", a), ("pkg/Thing.as", thing)]);
    let c = r.class("A");
    let hidden = |name: &str| {
        let body = &method(c, name).func.body.as_ref().expect("a body").stmts;
        let StmtKind::Var(decls) = &body[0].kind else { panic!("var first") };
        let init = decls[0].init.as_ref().unwrap();
        c.package_hidden.contains(&init.id)
    };
    assert!(hidden("f"), "pkg is a variable of f");
    assert!(!hidden("h"), "pkg is a register of h, out of a lookup's reach");
}

#[test]
fn classes_are_written_after_superclass_interfaces_and_static_references_in_evaluation_order() {
    // MTASC's generate_class: superclass first whatever the order they were loaded in,
    // and the classes a static initialiser names in the order it evaluates them.
    let main = "class Main extends Base {\n    static var v = Later.f(First.x) + Second.y;\n}\n";
    let files = [
        ("Main.as", main),
        ("Base.as", "class Base {\n}\n"),
        ("Later.as", "class Later {\n    static function f(x) { return x; }\n}\n"),
        ("First.as", "class First {\n    static var x = 1;\n}\n"),
        ("Second.as", "class Second {\n    static var y = 2;\n}\n"),
    ];
    let r = run(&files);
    let names: Vec<String> = r.ok().program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, ["Base", "Later", "First", "Second", "Main"]);
}
