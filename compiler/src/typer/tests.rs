//! Typer tests: small programs held in memory over the embedded std, and the book's
//! classes from `as2/`. Expected messages are MTASC's, written out in full.

use std::borrow::Cow;

use super::*;
use crate::ast::{walk_expr, walk_stmts, Expr, ExprKind, Module, NodeId, Step, StmtKind, Visitor};
use crate::error::PosStyle;
use crate::tast::Builtin;

/// The result of typing `files` (`(path, text)`) with `roots` named on the command line.
pub(super) struct Run {
    result: Result<Typed, Failure>,
    sources: SourceMap,
}

pub(super) fn run_with(files: &[(&str, &str)], roots: &[&str], opts: &TyperOptions) -> Run {
    let mut cp = ClassPath::empty();
    cp.add_files("", files.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(opts.version);
    let roots: Vec<TypePath> = roots.iter().map(|r| crate::classpath::class_name(r)).collect();
    let mut sources = SourceMap::default();
    let result = type_program(&cp, &roots, opts, &mut sources);
    Run { result, sources }
}

pub(super) fn opts() -> TyperOptions {
    TyperOptions { version: 8, ..TyperOptions::default() }
}

pub(super) fn run(files: &[(&str, &str)]) -> Run {
    let roots: Vec<&str> = files.iter().take(1).map(|(p, _)| *p).collect();
    run_with(files, &roots, &opts())
}

impl Run {
    pub(super) fn error(&self) -> String {
        match &self.result {
            Ok(_) => panic!("expected an error, typing succeeded"),
            Err(f) => self.sources.render(&f.error, PosStyle::Java),
        }
    }

    pub(super) fn ok(&self) -> &Typed {
        match &self.result {
            Ok(t) => t,
            Err(f) => panic!("unexpected error: {}", self.sources.render(&f.error, PosStyle::Java)),
        }
    }

    pub(super) fn warnings(&self) -> Vec<String> {
        let list = match &self.result {
            Ok(t) => &t.warnings,
            Err(f) => &f.warnings,
        };
        list.iter().map(|w| self.sources.render(w, PosStyle::Java)).collect()
    }

    pub(super) fn class(&self, name: &str) -> &TypedClass {
        self.ok().program.classes.iter().find(|c| c.path.dotted() == name).expect("class generated")
    }
}

/// Every identifier node of a module with its name, in source order (function
/// expressions included).
fn idents(module: &Module) -> Vec<(NodeId, String)> {
    struct Idents(Vec<(NodeId, String)>);
    impl<'a> Visitor<'a> for Idents {
        fn expr(&mut self, e: &'a Expr) -> Result<Step, std::convert::Infallible> {
            if let ExprKind::Ident(name) = &e.kind {
                self.0.push((e.id, name.clone()));
            }
            Ok(Step::Into)
        }
    }
    let mut found = Idents(Vec::new());
    for m in &module.class.members {
        let Ok(()) = match m {
            crate::ast::Member::Var(v) => v.init.as_ref().map_or(Ok(()), |e| walk_expr(&mut found, e)),
            crate::ast::Member::Function(f) => f.func.body.as_ref().map_or(Ok(()), |b| walk_stmts(&mut found, &b.stmts)),
        };
    }
    found.0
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

pub(super) fn binding_of(class: &TypedClass, name: &str) -> Binding {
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

// Beyond the chapter: this project's answers to the chapter's exercises, written
// so that the real MTASC takes them too (no var declared twice in a function, no
// loop variable used after its loop): they type without a single warning.
const EXERCISES: [&str; 3] = ["BendEitherWay", "Basketball", "TwoArmsPlayCatch"];

#[test]
fn the_exercise_classes_type_without_a_leniency_warning() {
    for name in EXERCISES {
        let r = run_book(name);
        let typed = r.ok();
        assert_eq!(typed.program.main_class, Some(tp(name)), "{name}");
        assert_eq!(r.class(name).superclass, Some(tp("MovieClip")), "{name}");
        assert_eq!(r.warnings(), Vec::<String>::new(), "{name}");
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
fn ch14_07_reuses_the_loop_variable_with_a_warning_at_each_use() {
    let r = run_book("Ch14_07");
    r.ok();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../as2/Ch14_07.as")).expect("book class");
    let line = |n: usize| text.lines().nth(n - 1).expect("line exists");
    // `for(i = 1; i < numSegments; i++)` and `target = reach(segments[i], ...segments[i - 1]...)`
    let uses: Vec<(usize, usize)> = [28, 30]
        .iter()
        .flat_map(|&n| line(n).match_indices('i').filter(|(k, _)| is_lone_i(line(n), *k)).map(move |(k, _)| (n, k)).collect::<Vec<_>>())
        .collect();
    let expected: Vec<String> = uses
        .iter()
        .map(|(n, k)| format!("Ch14_07.as:{n}: characters {k}-{} : Warning Local variable i used outside of the block declaring it", k + 1))
        .collect();
    assert_eq!(expected.len(), 5, "the book's lines 28 and 30 use i five times: {:?} {:?}", line(28), line(30));
    assert_eq!(r.warnings(), expected);
}

/// `i` at byte `k` of `line` standing alone, not inside a longer identifier.
fn is_lone_i(line: &str, k: usize) -> bool {
    let ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
    !ident(line[..k].chars().last()) && !ident(line[k + 1..].chars().next())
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

// ---- messages, each as the full line MTASC prints ----

/// `characters a-b` of the `nth` (0-based) occurrence of `needle` on 1-based `line` of
/// `text`: an oracle independent of the typer for where an error should point.
fn chars(text: &str, line: usize, needle: &str) -> String {
    let l = text.lines().nth(line - 1).expect("line exists");
    let start = l.find(needle).unwrap_or_else(|| panic!("{needle:?} on line {line}"));
    format!("{line}: characters {}-{}", start, start + needle.len())
}

fn error_of(files: &[(&str, &str)]) -> String {
    run(files).error()
}

#[test]
fn unknown_variable_outside_movieclip() {
    let a = "class A {\n    function f():Void {\n        var dx:Number = _xmouse;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Unknown variable _xmouse", chars(a, 3, "_xmouse"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn unknown_class_in_expression() {
    let a = "class A {\n    function f():Void {\n        var s = new Segment();\n    }\n}\n";
    let expected = format!("A.as:{} : type error Unknown class Segment", chars(a, 3, "Segment"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn local_redefinition_with_conflicting_types_is_an_error() {
    let a = "class A {\n    function f():Void {\n        var dx:Number = 1;\n        var dx:String = \"a\";\n    }\n}\n";
    let expected = format!("A.as:{} : type error Local variable redefinition : dx", chars(a, 4, "var dx"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn local_redefinition_with_the_same_type_is_a_warning() {
    let a = "class A {\n    function f():Void {\n        var dx:Number = 1;\n        var dx:Number = 2;\n        var dx = 3;\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    r.ok();
    assert_eq!(
        r.warnings(),
        vec![
            format!("A.as:{} : Warning Local variable redefinition : dx", chars(a, 4, "var dx")),
            format!("A.as:{} : Warning Local variable redefinition : dx", chars(a, 5, "var dx")),
        ]
    );
}

#[test]
fn sequential_loops_may_declare_the_same_variable_silently() {
    let a = "class A {\n    function f():Void {\n        for (var i:Number = 0; i < 2; i++) {}\n        for (var i:Number = 0; i < 2; i++) {}\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    r.ok();
    assert_eq!(r.warnings(), Vec::<String>::new());
}

// ---- names: MTASC's block scoping, Flash 8's function-wide `var` only where MTASC fails ----

/// Bindings of the identifiers named `name`, in source order.
pub(super) fn bindings_named(class: &TypedClass, name: &str) -> Vec<Binding> {
    ident_bindings(class).into_iter().filter(|(n, _)| n == name).map(|(_, b)| b).collect()
}

#[test]
fn a_name_before_a_later_var_is_the_static() {
    let a = "class A {\n    static var level:String = \"static\";\n    static function f():Void {\n        trace(level);\n        var level:String = \"x\";\n        trace(level);\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let static_level = Binding::Static { class: tp("A"), name: "level".into() };
    assert_eq!(bindings_named(r.class("A"), "level"), vec![static_level, Binding::Local("level".into())]);
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn a_name_before_a_later_var_is_the_member() {
    let a = "class A {\n    var x:Number;\n    function f():Void {\n        x = 1;\n        var x:Number = 2;\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    assert_eq!(bindings_named(r.class("A"), "x"), vec![Binding::Member("x".into())]);
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn an_ended_block_local_does_not_hide_a_method() {
    // as2lib's DefaultBeanFactory: a Boolean local in one loop, the method called in the next.
    let a = "class A {\n    function isFactoryBean(n:String):Boolean { return n == \"f\"; }\n    function f(names:Array):Void {\n        for (var i:Number = 0; i < names.length; i++) {\n            var isFactoryBean:Boolean = false;\n        }\n        for (var j:Number = 0; j < names.length; j++) {\n            trace(isFactoryBean(names[j]));\n        }\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    assert_eq!(bindings_named(r.class("A"), "isFactoryBean"), vec![Binding::Member("isFactoryBean".into())]);
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn an_ended_block_local_does_not_hide_a_static() {
    let a = "class A {\n    static var n:Number = 5;\n    static function f():Number {\n        if (true) {\n            var n:String = \"local\";\n        }\n        return n;\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let static_n = Binding::Static { class: tp("A"), name: "n".into() };
    assert_eq!(bindings_named(r.class("A"), "n"), vec![static_n]);
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn an_ended_block_local_does_not_hide_a_global() {
    let a = "class A {\n    function f():Void {\n        if (true) {\n            var getTimer = 1;\n        }\n        trace(getTimer());\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    assert_eq!(bindings_named(r.class("A"), "getTimer"), vec![Binding::Builtin(Builtin::GetTimer)]);
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn a_var_in_a_later_block_is_a_new_local_without_warning() {
    let a = "class A {\n    function f():Void {\n        if (true) { var a:Number = 1; }\n        if (true) { var a:String = \"s\"; trace(a); }\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    r.ok();
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn inside_with_an_untyped_object_names_are_looked_up_by_name() {
    let a = "class A {\n    var m:Number;\n    function f(o):Void {\n        var l:Number = 1;\n        with (o) {\n            trace(m + l);\n        }\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let c = r.class("A");
    assert_eq!(bindings_named(c, "m"), vec![Binding::With("m".into())]);
    assert_eq!(bindings_named(c, "l"), vec![Binding::With("l".into())]);
}

#[test]
fn inside_with_a_typed_object_its_fields_are_looked_up_by_name_and_others_keep_their_meaning() {
    let a = "class A {\n    var m:Number;\n    function f(p:flash.geom.Point):Void {\n        var l:Number = 1;\n        with (p) {\n            trace(x + m + l);\n        }\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let c = r.class("A");
    assert_eq!(bindings_named(c, "x"), vec![Binding::With("x".into())]);
    assert_eq!(bindings_named(c, "m"), vec![Binding::Member("m".into())]);
    assert_eq!(bindings_named(c, "l"), vec![Binding::Local("l".into())]);
}

#[test]
fn a_nested_function_redeclaring_a_live_local_is_an_error() {
    let a = "class A {\n    function f():Void {\n        var x:Number = 1;\n        var g:Function = function () { var x:Number = 2; };\n    }\n}\n";
    assert_eq!(error_of(&[("A.as", a)]), format!("A.as:{} : type error Local variable redefinition : x", chars(a, 4, "var x")));
}

#[test]
fn a_nested_function_sees_the_live_locals_around_it() {
    let a = "class A {\n    function f():Void {\n        var x:Number = 1;\n        var g:Function = function () { trace(x); };\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    assert_eq!(bindings_named(r.class("A"), "x"), vec![Binding::Local("x".into())]);
    assert_eq!(r.warnings(), Vec::<String>::new());
}

#[test]
fn loop_variable_used_after_the_loop_is_a_warning_and_a_local() {
    let a = "class A {\n    function f():Number {\n        for (var i:Number = 0; i < 2; i++) {}\n        return i;\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let c = r.class("A");
    assert_eq!(binding_of(c, "i"), Binding::Local("i".to_string()));
    assert_eq!(
        r.warnings(),
        vec![format!("A.as:{} : Warning Local variable i used outside of the block declaring it", chars(a, 4, "i"))]
    );
}

#[test]
fn every_use_of_an_ended_local_is_warned() {
    let a = "class A {\n    function f():Number {\n        for (var i:Number = 0; i < 2; i++) {}\n        i = i + 1;\n        return i;\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let warning = |line: usize, nth: usize| {
        let l = a.lines().nth(line - 1).unwrap();
        let k = l.match_indices(" i").nth(nth).map(|(k, _)| k + 1).unwrap();
        format!("A.as:{line}: characters {k}-{} : Warning Local variable i used outside of the block declaring it", k + 1)
    };
    assert_eq!(r.warnings(), vec![warning(4, 0), warning(4, 1), warning(5, 0)]);
}

#[test]
fn strict_mode_requires_types() {
    let a = "class A {\n    function f():Void {\n        var x = 1;\n    }\n}\n";
    let r = run_with(&[("A.as", a)], &["A.as"], &TyperOptions { strict: true, ..opts() });
    assert_eq!(r.error(), format!("A.as:{} : type error Type required in strict mode", chars(a, 3, "var x")));
    let typed = "class A {\n    function f(n:Number):Void {\n        var x:Number = n;\n    }\n}\n";
    run_with(&[("A.as", typed)], &["A.as"], &TyperOptions { strict: true, ..opts() }).ok();
}

#[test]
fn member_variable_in_static_function() {
    let a = "class A extends MovieClip {\n    static function f():Void {\n        var dx:Number = _xmouse;\n    }\n}\n";
    let expected =
        format!("A.as:{} : type error Cannot access member variable _xmouse in static function", chars(a, 3, "_xmouse"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn no_field_on_a_class_that_is_not_dynamic() {
    let a = "class Ch14_01 extends MovieClip {\n    var seg0:MovieClip;\n    function onEnterFrame():Void {\n        this.seg1._rotation = 0;\n    }\n}\n";
    let expected = format!("Ch14_01.as:{} : type error Ch14_01 has no field seg1", chars(a, 4, "this.seg1"));
    assert_eq!(error_of(&[("Ch14_01.as", a)]), expected);
}

#[test]
fn fields_of_dynamic_classes_and_index_access_are_free() {
    let a = "class A {\n    function f(mc:MovieClip, o:Object):Void {\n        mc.anything._x = 1;\n        o.tx = 2;\n        var s:String = this[\"seg\" + 1];\n    }\n}\n";
    run(&[("A.as", a)]).ok();
}

#[test]
fn no_static_field() {
    let a = "class A {\n    function f():Void {\n        var x:Number = Math.foo;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Math has no static field foo", chars(a, 3, "Math.foo"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn number_should_be_string() {
    let a = "class A {\n    function f():Void {\n        var s:String = 1;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Number should be String", chars(a, 3, "1"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn argument_types_are_checked_but_not_their_count() {
    let a = "class A {\n    function g(n:Number, m:Number):Void {}\n    function f():Void {\n        g(1);\n        g(\"x\", 2);\n    }\n}\n";
    let expected = format!("A.as:{} : type error String should be Number", chars(a, 5, "\"x\""));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn number_should_be_void() {
    let a = "class A {\n    function f():Void {\n        return 1;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Number should be Void", chars(a, 3, "1"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn missing_return() {
    let a = "class A {\n    function f():Number {\n        var x:Number = 1;\n    }\n}\n";
    // MTASC places a method from `function` to the closing parenthesis.
    let expected = format!("A.as:{} : type error Missing return of type Number", chars(a, 2, "function f()"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn return_without_value_in_a_function_returning_something() {
    let a = "class A {\n    function f(c:Boolean):Number {\n        if (c) return;\n        return 1;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Return type cannot be Void", chars(a, 3, "return"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn class_not_found_in_an_annotation() {
    let a = "class A {\n    function f():Void {\n        var s:Segment;\n    }\n}\n";
    let expected = format!("A.as:{} : type error class not found : Segment", chars(a, 3, "var s"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn class_name_must_match_the_file() {
    let a = "class A {\n    var b:B;\n}\n";
    let b = "class C {\n}\n";
    // MTASC reports it over the class body.
    assert_eq!(error_of(&[("A.as", a), ("B.as", b)]), "B.as:1: lines 1-2 : type error class name mistake : should be B");
}

#[test]
fn a_file_holds_one_class() {
    let a = "class A {\n    var b:B;\n}\n";
    let two = "class B {\n}\nclass C {\n}\n";
    assert_eq!(error_of(&[("A.as", a), ("B.as", two)]), "B.as:3: lines 3-4 : type error class name mistake : should be B");
    let twice = "class B {\n}\nclass B {\n}\n";
    assert_eq!(error_of(&[("A.as", a), ("B.as", twice)]), "B.as:3: lines 3-4 : type error Cannot declare several classes in same file");
    let root = "class A {\n}\nclass C {\n}\n";
    assert_eq!(error_of(&[("A.as", root)]), "A.as:3: lines 3-4 : type error Cannot declare several classes in same file");
}

#[test]
fn a_root_may_declare_another_name_than_its_file() {
    let a = "class Other {\n}\n";
    let r = run_with(&[("dir/A.as", a)], &["dir/A.as"], &opts());
    assert_eq!(r.ok().program.classes[0].path, tp("Other"));
}

#[test]
fn main_entry_point_not_found() {
    let a = "class A {\n    function f():Void {}\n}\n";
    let r = run_with(&[("A.as", a)], &["A.as"], &TyperOptions { main: true, ..opts() });
    assert_eq!(r.error(), "Main entry point not found");
}

#[test]
fn duplicate_main_entry_point() {
    let a = "class A {\n    static function main():Void { B.main(); }\n}\n";
    let b = "class B {\n    static function main():Void {}\n}\n";
    let r = run_with(&[("A.as", a), ("B.as", b)], &["A.as"], &TyperOptions { main: true, ..opts() });
    assert_eq!(r.error(), "Duplicate main entry point : A and B");
}

#[test]
fn private_fields_only_from_the_class_and_subclasses() {
    let b = "class B {\n    private var x:Number;\n    private static function make():B { return null; }\n}\n";
    let sub = "class Sub extends B {\n    function f():Void { x = 1; var b:B = make(); }\n}\n";
    run(&[("Sub.as", sub), ("B.as", b)]).ok();
    let a = "class A {\n    function f(b:B):Void {\n        b.x = 1;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Cannot access private field x", chars(a, 3, "b.x"));
    assert_eq!(error_of(&[("A.as", a), ("B.as", b)]), expected);
}

#[test]
fn interface_members_must_be_implemented() {
    let i = "interface I {\n    function run():Void;\n}\n";
    let a = "class A implements I {\n}\n";
    assert_eq!(error_of(&[("A.as", a), ("I.as", i)]), "A.as:1: character 0 : type error Missing field run required by I");
    let ok = "class A implements I {\n    function run():Void {}\n}\n";
    run(&[("A.as", ok), ("I.as", i)]).ok();
}

#[test]
fn field_redefinition() {
    let a = "class A {\n    var x:Number;\n    function x():Void {}\n}\n";
    let expected = format!("A.as:{} : type error Field redefiniton : x", chars(a, 3, "function x()"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn calling_a_number() {
    let a = "class A {\n    function f(n:Number):Void {\n        n();\n    }\n}\n";
    let expected = format!("A.as:{} : type error Cannot call non-function object Number", chars(a, 3, "n"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn void_where_object_expected() {
    let a = "class A {\n    function g():Void {}\n    function f():Void {\n        var x = g() + 1;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Void where Object expected", chars(a, 4, "g()"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn this_in_static_function() {
    let a = "class A {\n    static function f():Void {\n        var x = this;\n    }\n}\n";
    let expected = format!("A.as:{} : type error Cannot access this in static function", chars(a, 3, "this"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn unused_imports_warn_with_wimp() {
    let a = "import flash.geom.Point;\nimport flash.geom.Rectangle;\nclass A {\n    var r:Rectangle;\n}\n";
    let r = run_with(&[("A.as", a)], &["A.as"], &TyperOptions { wimp: true, ..opts() });
    r.ok();
    assert_eq!(
        r.warnings(),
        // MTASC places an import at its keyword.
        vec![format!("A.as:{} : Warning import not used", chars(a, 1, "import"))]
    );
    let quiet = run_with(&[("A.as", a)], &["A.as"], &opts());
    assert_eq!(quiet.warnings(), Vec::<String>::new());
}

#[test]
fn infer_types_locals_from_initializers() {
    let a = "class A {\n    function f():Void {\n        var x = 1;\n        var s:String = x;\n    }\n}\n";
    run(&[("A.as", a)]).ok();
    let r = run_with(&[("A.as", a)], &["A.as"], &TyperOptions { infer: true, ..opts() });
    assert_eq!(r.error(), format!("A.as:{} : type error Number should be String", chars(a, 4, "x")));
}

#[test]
fn casts_are_typed_and_recorded() {
    let a = "class A {\n    function f(o:Object):Void {\n        var mc:MovieClip = MovieClip(o);\n        var n:Number = MovieClip(o);\n    }\n}\n";
    let expected = format!("A.as:{} : type error MovieClip should be Number", chars(a, 4, "MovieClip(o)"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
    let ok = "class A {\n    function f(o:Object):Void {\n        var mc:MovieClip = MovieClip(o);\n    }\n}\n";
    let r = run(&[("A.as", ok)]);
    let c = r.class("A");
    assert_eq!(binding_of(c, "MovieClip"), Binding::Class(tp("MovieClip")));
}

// ---- bindings ----

#[test]
fn statics_globals_and_class_paths_are_bound() {
    let base = "class Base {\n    static var count:Number = 0;\n}\n";
    let a = "import flash.geom.Point;\nclass A extends Base {\n    static var LIMIT:Number = 3;\n    function f():Void {\n        trace(LIMIT + count);\n        var p:Point = new Point(1, 2);\n        var q = new flash.geom.Rectangle(0, 0, 1, 1);\n        var t:Number = getTimer();\n        _root._x = A.count;\n        var g = _global;\n    }\n}\n";
    let r = run(&[("A.as", a), ("Base.as", base)]);
    let c = r.class("A");
    assert_eq!(binding_of(c, "trace"), Binding::Builtin(Builtin::Trace));
    assert_eq!(binding_of(c, "getTimer"), Binding::Builtin(Builtin::GetTimer));
    assert_eq!(binding_of(c, "_root"), Binding::Global("_root".to_string()));
    assert_eq!(binding_of(c, "_global"), Binding::Global("_global".to_string()));
    assert_eq!(binding_of(c, "LIMIT"), Binding::Static { class: tp("A"), name: "LIMIT".to_string() });
    assert_eq!(binding_of(c, "count"), Binding::Static { class: tp("Base"), name: "count".to_string() });
    assert_eq!(binding_of(c, "Point"), Binding::Class(tp("flash.geom.Point")));
    assert_eq!(binding_of(c, "flash"), Binding::Class(tp("flash.geom.Rectangle")));
    assert_eq!(binding_of(c, "A"), Binding::Class(tp("A")));
    // The outermost node of the dotted class name, and the inherited static read
    // through the subclass, are bound too.
    let field_bindings: Vec<&Binding> = c.bindings.values().collect();
    assert!(field_bindings.contains(&&Binding::Static { class: tp("Base"), name: "count".to_string() }));
    let rect_nodes = c.bindings.values().filter(|b| **b == Binding::Class(tp("flash.geom.Rectangle"))).count();
    assert_eq!(rect_nodes, 3, "flash, flash.geom and flash.geom.Rectangle");
    // Superclass first.
    let names: Vec<String> = r.ok().program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["Base".to_string(), "A".to_string()]);
}

#[test]
fn closures_see_enclosing_locals_but_not_members_or_statics() {
    let a = "class A extends MovieClip {\n    function f():Void {\n        var speed:Number = 5;\n        onEnterFrame = function() { this._x += speed; };\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let c = r.class("A");
    assert_eq!(binding_of(c, "speed"), Binding::Local("speed".to_string()));
    assert_eq!(binding_of(c, "onEnterFrame"), Binding::Member("onEnterFrame".to_string()));
    let bad = "class A extends MovieClip {\n    function f():Void {\n        onEnterFrame = function() { _x += 1; };\n    }\n}\n";
    // MTASC types a function expression as a static function of Object: the class's
    // members and statics are out of reach, Object's members are "in a static function".
    let expected = format!("A.as:{} : type error Unknown variable _x", chars(bad, 3, "_x"));
    assert_eq!(error_of(&[("A.as", bad)]), expected);
    let stat = "class A {\n    static var hits:Number = 0;\n    static function f():Void {\n        var g = function() { hits++; };\n    }\n}\n";
    let expected = format!("A.as:{} : type error Unknown variable hits", chars(stat, 4, "hits"));
    assert_eq!(error_of(&[("A.as", stat)]), expected);
    let object_member = "class A {\n    function f():Void {\n        var g = function() { return toString(); };\n    }\n}\n";
    let expected = format!("A.as:{} : type error Cannot access member variable toString in static function", chars(object_member, 3, "toString"));
    assert_eq!(error_of(&[("A.as", object_member)]), expected);
    // Reached through the class's name, and Object's statics without it, as in MTASC.
    let qualified = "class A {\n    static var hits:Number = 0;\n    function f():Void {\n        var g = function() { A.hits++; var p = prototype; };\n    }\n}\n";
    let r = run(&[("A.as", qualified)]);
    assert_eq!(binding_of(r.class("A"), "prototype"), Binding::Static { class: tp("Object"), name: "prototype".to_string() });
}

#[test]
fn excluded_classes_are_checked_but_not_generated() {
    let a = "class A {\n    var b:B;\n}\n";
    let b = "class B {\n}\n";
    let mut o = opts();
    o.excluded = crate::classpath::Excludes::of(["B"]);
    let r = run_with(&[("A.as", a), ("B.as", b)], &["A.as"], &o);
    let names: Vec<String> = r.ok().program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["A".to_string()]);
}

#[test]
fn cyclic_inheritance_is_an_error_not_a_hang() {
    let a = "class A extends B {\n}\n";
    let b = "class B extends A {\n}\n";
    let expected = format!("A.as:{} : type error Cyclic inheritance : A", chars(a, 1, "B"));
    assert_eq!(error_of(&[("A.as", a), ("B.as", b)]), expected);
}

#[test]
fn member_initializers_accept_static_expressions() {
    let a = "class A {\n    var bottom:Number = Stage.height;\n    var half:Number = bottom / 2;\n}\n";
    let expected =
        format!("A.as:{} : type error Cannot access member variable bottom in static function", chars(a, 3, "bottom"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}


#[test]
fn classes_used_by_static_initializers_are_generated_first() {
    let a = "class A {\n    static var conf:Object = Conf.make();\n}\n";
    let conf = "class Conf {\n    static function make():Object { return null; }\n}\n";
    let r = run(&[("A.as", a), ("Conf.as", conf)]);
    let names: Vec<String> = r.ok().program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["Conf".to_string(), "A".to_string()]);
}

#[test]
fn getters_setters_and_super() {
    let base = "class Base {\n    function Base(n:Number) {}\n    function size():Number { return 1; }\n}\n";
    let a = "class A extends Base {\n    private var w:Number;\n    function A() { super(2); }\n    function get width():Number { return w; }\n    function set width(v:Number):Void { w = v; }\n    function size():Number { return super.size() + width; }\n    function f(o:A):String { return o.width; }\n}\n";
    let r = run(&[("A.as", a), ("Base.as", base)]);
    let expected = format!("A.as:{} : type error Number should be String", chars(a, 7, "o.width"));
    assert_eq!(r.error(), expected);
    let bad_super = "class A extends Base {\n    function A() { super(\"x\"); }\n}\n";
    let expected = format!("A.as:{} : type error String should be Number", chars(bad_super, 2, "super(\"x\")"));
    assert_eq!(error_of(&[("A.as", bad_super), ("Base.as", base)]), expected);
    let outside = "class A extends Base {\n    function A() { super(1); }\n    function f():Void { super(1); }\n}\n";
    let expected = format!(
        "A.as:{} : type error Super constructor can only be called in class constructor",
        chars(outside, 3, "super(1)")
    );
    assert_eq!(error_of(&[("A.as", outside), ("Base.as", base)]), expected);
}

#[test]
fn setter_with_two_parameters() {
    let a = "class A {\n    function set width(v:Number, w:Number):Void {}\n}\n";
    let expected = format!("A.as:{} : type error Setter can only have one parameter", chars(a, 2, "function set width(v:Number, w:Number)"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn implementing_a_class_or_extending_an_interface() {
    let i = "interface I {\n}\n";
    let b = "class B {\n}\n";
    let a = "class A implements B {\n}\n";
    // MTASC reports these over the class body.
    assert_eq!(error_of(&[("A.as", a), ("B.as", b)]), "A.as:1: lines 1-2 : type error Cannot implements a class");
    let a = "class A extends I {\n}\n";
    assert_eq!(error_of(&[("A.as", a), ("I.as", i)]), "A.as:1: lines 1-2 : type error Cannot extends an interface");
    let a = "class A extends Missing {\n}\n";
    assert_eq!(error_of(&[("A.as", a)]), "A.as:1: lines 1-2 : type error class not found : Missing");
}

#[test]
fn with_statement_names_resolve_to_the_object() {
    let a = "class A {\n    function f(mc:MovieClip):Void {\n        with (mc) {\n            _x = 1;\n            var s:String = _y;\n        }\n    }\n}\n";
    let expected = format!("A.as:{} : type error Number should be String", chars(a, 5, "_y"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn new_of_a_number_and_calls_of_dynamic_values() {
    let a = "class A {\n    function f(n:Number, o):Void {\n        o.anything(1, 2);\n        var x = new n();\n    }\n}\n";
    let expected = format!("A.as:{} : type error Invalid type : Number for new call", chars(a, 4, "new n()"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
}

#[test]
fn untyped_functions_accept_anything_and_return_void_or_any() {
    let a = "class A {\n    function drag(seg, x, y) { seg._x = x; }\n    function get(v) { return v; }\n    function f():Void {\n        drag(\"a\", 1, true);\n        var s:String = get(1);\n        var n:Number = get(\"s\");\n    }\n}\n";
    run(&[("A.as", a)]).ok();
}


// ---- the globals MTASC 1.14 knows ----

/// MTASC 1.14's `std/TopLevel.as`, name by name: (name, public, i.e. a `_global` property).
const MTASC_TOPLEVEL: &[(&str, bool)] = &[
    ("_quality", true), ("_focusrect", true), ("_soundbuftime", true), ("newline", true),
    ("Infinity", true), ("NaN", true), ("escape", true), ("unescape", true), ("parseInt", true),
    ("parseFloat", true), ("updateAfterEvent", true), ("isNaN", true), ("isFinite", true),
    ("setInterval", true), ("clearInterval", true), ("setTimeout", true), ("clearTimeout", true),
    ("MMExecute", true), ("FSCommand2", false), ("getVersion", false), ("trace", false),
    ("eval", false), ("getURL", false), ("getTimer", false), ("random", false), ("int", false),
    ("string", false), ("chr", false), ("ord", false), ("delete", false), ("loadMovie", false),
    ("loadVariables", false), ("typeof", false), ("instanceof", false), ("targetPath", false),
    ("arguments", false), ("throw", false), ("fscommand", false), ("print", false),
    ("stopAllSounds", false),
];

#[test]
fn toplevel_declares_exactly_the_globals_of_mtasc() {
    let text = include_str!("../../std/TopLevel.as");
    let module = crate::parser::parse_module(crate::error::FileId(0), text).expect("TopLevel.as parses");
    let mut ours: Vec<(String, bool)> = module
        .class
        .members
        .iter()
        .map(|m| match m {
            crate::ast::Member::Var(v) => (v.name.clone(), v.is_static, v.visibility),
            crate::ast::Member::Function(f) => (f.name.clone(), f.is_static, f.visibility),
        })
        .inspect(|(name, is_static, _)| assert!(is_static, "{name} is static"))
        .map(|(name, _, visibility)| (name, visibility != crate::ast::Visibility::Private))
        .collect();
    let mut mtasc: Vec<(String, bool)> = MTASC_TOPLEVEL.iter().map(|(n, p)| (n.to_string(), *p)).collect();
    ours.sort();
    mtasc.sort();
    assert_eq!(ours, mtasc);
}

#[test]
fn globals_of_mtasc_are_known_and_public_ones_are_global_properties() {
    let a = "class A {\n    static function f():Void {\n        var s:String = \"a\" + newline + _quality;\n        var b:Boolean = _focusrect;\n        var n:Number = _soundbuftime + setTimeout() + NaN;\n        clearTimeout(n);\n        MMExecute(\"x\");\n        FSCommand2(\"a\", 1);\n        print(_root, \"bmovie\");\n        var t:String = string(3);\n    }\n}\n";
    let r = run(&[("A.as", a)]);
    let c = r.class("A");
    for name in ["newline", "_quality", "_focusrect", "_soundbuftime", "setTimeout", "NaN", "clearTimeout", "MMExecute"] {
        assert_eq!(binding_of(c, name), Binding::GlobalProperty(name.to_string()), "{name}");
    }
    assert_eq!(binding_of(c, "_root"), Binding::Global("_root".to_string()));
    for (name, builtin) in [("FSCommand2", Builtin::FsCommand2), ("print", Builtin::Print), ("string", Builtin::String)] {
        assert_eq!(binding_of(c, name), Binding::Builtin(builtin), "{name}");
    }
}

#[test]
fn timeline_functions_are_unknown_outside_a_movieclip_as_in_mtasc() {
    for name in ["gotoAndPlay", "gotoAndStop", "play", "stop", "unloadMovieNum", "loadMovieNum", "startDrag", "stopDrag", "duplicateMovieClip", "removeMovieClip", "nextFrame"] {
        let a = format!("class A {{\n    function f():Void {{\n        {name}();\n    }}\n}}\n");
        let expected = format!("A.as:{} : type error Unknown variable {name}", chars(&a, 3, name));
        assert_eq!(error_of(&[("A.as", &a)]), expected);
    }
    let a = "class A {\n    function f():Void {\n        ASSetPropFlags(null, null, 1);\n    }\n}\n";
    let expected = format!("A.as:{} : type error Unknown class ASSetPropFlags", chars(a, 3, "ASSetPropFlags"));
    assert_eq!(error_of(&[("A.as", a)]), expected);
    // In a MovieClip subclass they are the clip's own methods.
    let clip = "class A extends MovieClip {\n    function f():Void {\n        gotoAndPlay(2);\n        stop();\n    }\n}\n";
    let r = run(&[("A.as", clip)]);
    assert_eq!(binding_of(r.class("A"), "stop"), Binding::Member("stop".to_string()));
}

mod function_scopes;
