//! Code generation tests on typed programs built by hand: the generated actions are
//! decoded back with the `swf` crate, listed, and (for control flow) run on a tiny AVM1
//! subset interpreter.

use swf::avm1::read::Reader;
use swf::avm1::types::Action;

use super::*;
use crate::ast::*;

mod block_exits;
mod fixture;
mod frames;
mod names;
mod super_accessors;
mod vm;

use fixture::*;

// ----- class layout -----

#[test]
fn class_layout_follows_mtasc() {
    let mut b = Build::default();
    let one = b.int(1);
    let members = vec![
        field_var("x", false, Some(one)),
        method("C", false, function(&[], vec![])),
        method("m", false, function(&[], vec![])),
        method("s", true, function(&[], vec![])),
    ];
    let generated = compile(vec![class(b, "a.b.C", Some("Base"), members)], &options());
    assert_eq!(generated.classes.len(), 1);
    assert_eq!(generated.classes[0].export_name, "__Packages.a.b.C");
    let lines = listing(&generated.classes[0].actions);
    let expected_start = [
        "pool a,b,C,_global,Object,Base,prototype,m,s,ASSetPropFlags,x",
        // if (!a.b.C) { ...
        "push 'a'", "GetVariable", "push 'b'", "GetMember", "push 'C'", "GetMember", "Not", "Not",
    ];
    assert_eq!(&lines[..expected_start.len()], expected_start);
    let text = lines.join("\n");
    // Packages a and a.b created under _global when missing.
    assert!(text.contains("push 'a'\nGetVariable\nNot\nNot\nif 20\npush '_global'\nGetVariable\npush 'a', 0, 'Object'\nNewObject\nSetMember"), "{text}");
    assert!(text.contains("push '_global'\nGetVariable\npush 'a'\nGetMember\npush 'b', 0, 'Object'\nNewObject\nSetMember"), "{text}");
    // _global.a.b.C = constructor, kept in register 1, calling super() itself.
    assert!(text.contains("push '_global'\nGetVariable\npush 'a'\nGetMember\npush 'b'\nGetMember\npush 'C'\nfunction() regs=2"), "{text}");
    assert!(text.contains("  push 0, r1, undefined\n  CallMethod\n  Pop\nstore r1\nSetMember"), "{text}");
    // C extends Base, prototype in register 2.
    assert!(text.contains("push r1, 'Base'\nGetVariable\nExtends\npush r1, 'prototype'\nGetMember\nstore r2\nPop"), "{text}");
    // methods: instance on the prototype, static on the class.
    assert!(text.contains("push r2, 'm'\nfunction()"), "{text}");
    assert!(text.contains("push r1, 's'\nfunction()"), "{text}");
    // ASSetPropFlags(prototype, null, 1), then the initialiser on the prototype.
    assert!(text.contains("push 1, null, r2, 3, 'ASSetPropFlags'\nCallFunction\nPop\npush r2, 'x', 1\nSetMember\nend"), "{text}");
}

#[test]
fn the_definition_is_skipped_when_the_class_exists() {
    let generated = compile(vec![class(Build::default(), "C", None, vec![])], &options());
    let bytes = &generated.classes[0].actions;
    let lines = listing(bytes);
    // push 'C' GetVariable Not Not If: the If jumps to the final End.
    let if_line = lines.iter().position(|l| l.starts_with("if ")).unwrap();
    let offset: usize = lines[if_line][3..].parse().unwrap();
    let mut reader = Reader::new(bytes, 8);
    for _ in 0..=if_line {
        reader.read_action().unwrap();
    }
    assert_eq!(reader.get_ref().len(), offset + 1, "jump lands on End");
}

#[test]
fn swf6_wires_the_prototype_chain_by_hand() {
    let mut opts = options();
    opts.version = 6;
    let generated = compile(vec![class(Build::default(), "C", Some("B"), vec![])], &opts);
    let text = listing(&generated.classes[0].actions).join("\n");
    assert!(!text.contains("Extends"));
    assert!(text.contains("push r1, 'prototype'\nGetMember\npush '__proto__', 'B'\nGetVariable\npush 'prototype'\nGetMember\nSetMember"), "{text}");
    assert!(text.contains("push '__constructor__', 'B'\nGetVariable\nSetMember"), "{text}");
}

#[test]
fn accessors_become_add_property() {
    let mut b = Build::default();
    let v = b.member("v");
    let ret = stmt(StmtKind::Return(Some(v)));
    let members = vec![
        accessor("size", AccessorKind::Getter, function(&[], vec![ret])),
        accessor("size", AccessorKind::Setter, function(&["n"], vec![])),
        accessor("only", AccessorKind::Getter, function(&[], vec![])),
    ];
    let generated = compile(vec![class(b, "C", None, members)], &options());
    let text = listing(&generated.classes[0].actions).join("\n");
    assert!(text.contains("push r2, '__get__size'\nfunction()"), "{text}");
    assert!(text.contains("push r2, '__set__size'\nfunction(n:r2)"), "{text}");
    // The setter returns the getter's value.
    assert!(text.contains("  push 0, r1, '__get__size'\n  CallMethod\n  Return"), "{text}");
    assert!(text.contains("push r2, '__set__size'\nGetMember\npush r2, '__get__size'\nGetMember\npush 'size', 3, r2, 'addProperty'\nCallMethod\nPop"), "{text}");
    // A getter alone gets an empty function as setter.
    assert!(text.contains("DefineFunction(DefineFunction { name: \"\", params: [], actions: [] })\npush r2, '__get__only'\nGetMember\npush 'only', 3"), "{text}");
}

#[test]
fn interfaces_use_implements_op() {
    let mut c = class(Build::default(), "C", None, vec![]);
    c.interfaces = vec![path("I"), path("p.J")];
    let text = listing(&compile(vec![c], &options()).classes[0].actions).join("\n");
    assert!(text.contains("push 'I'\nGetVariable\npush 'p'\nGetVariable\npush 'J'\nGetMember\npush 2, r1\nImplementsOp"), "{text}");
}

#[test]
fn group_puts_every_class_in_one_block() {
    let mut opts = options();
    opts.group = true;
    let generated = compile(vec![class(Build::default(), "p.A", None, vec![]), class(Build::default(), "p.B", None, vec![])], &opts);
    assert_eq!(generated.classes.len(), 1);
    assert_eq!(generated.classes[0].export_name, "__Packages.MTASC");
    let text = listing(&generated.classes[0].actions).join("\n");
    assert_eq!(text.matches("pool ").count(), 1);
    assert_eq!(text.matches("'Object'").count(), 1, "package p registered once: {text}");
}

#[test]
fn main_call_passes_the_timeline() {
    let members = vec![method("main", true, function(&["mc"], vec![]))];
    let program = TypedProgram { classes: vec![class(Build::default(), "app.Main", None, members)], main_class: Some(path("app.Main")) };
    let generated = generate(&program, &sources(), &options()).expect("generates");
    let lines = listing(generated.main.as_ref().unwrap());
    assert_eq!(
        lines,
        [
            "pool MTASC_MAIN,this,app,Main,main",
            "push 'MTASC_MAIN'", "store r0", "Pop",
            "push 'this'", "GetVariable",
            "push 1, 'app'", "GetVariable", "push 'Main'", "GetMember", "push 'main'", "CallMethod", "Pop", "end",
        ]
    );
}

// ----- method bodies -----

/// The book's first example: dx/dy from the mouse, atan2, rotation in degrees.
#[test]
fn book_example_compiles_to_registers_and_member_accesses() {
    let mut b = Build::default();
    let xm = b.member("_xmouse");
    let seg0 = b.member("seg0");
    let seg0x = b.field(seg0, "_x");
    let dx_init = b.bin(BinaryOp::Sub, xm, seg0x);
    let math = b.class_ref("Math");
    let atan2 = b.field(math, "atan2");
    let (dy, dx) = (b.local("dy"), b.local("dx"));
    let angle_init = b.call(atan2, vec![dy, dx]);
    let seg0 = b.member("seg0");
    let rot = b.field(seg0, "_rotation");
    let angle = b.local("angle");
    let math = b.class_ref("Math");
    let pi = b.field(math, "PI");
    let c180 = b.int(180);
    let times = b.bin(BinaryOp::Mul, angle, c180);
    let degrees = b.bin(BinaryOp::Div, times, pi);
    let set_rot = b.assign(rot, degrees);
    let body = vec![var("dx", Some(dx_init)), var("angle", Some(angle_init)), expr_stmt(set_rot)];
    let members = vec![method("onEnterFrame", false, function(&[], body))];
    let generated = compile(vec![class(b, "Ch", Some("MovieClip"), members)], &options());
    assert_eq!(
        method_listing(&generated, "onEnterFrame"),
        [
            "function() regs=4 flags=FunctionFlags(PRELOAD_THIS | SUPPRESS_ARGUMENTS | SUPPRESS_SUPER)",
            "push r1, '_xmouse'", "GetMember", "push r1, 'seg0'", "GetMember", "push '_x'", "GetMember", "Subtract", "store r2", "Pop",
            "push r2, 'dy'", "GetVariable", "push 2, 'Math'", "GetVariable", "push 'atan2'", "CallMethod", "store r3", "Pop",
            "push r1, 'seg0'", "GetMember", "push '_rotation', r3, 180", "Multiply", "push 'Math'", "GetVariable", "push 'PI'", "GetMember", "Divide", "SetMember",
        ]
    );
}

/// The one method `name` of class `C` compiled from source through the typer.
fn method_of_source(class_c: &str, name: &str) -> Vec<String> {
    let main = "class Main { static function main(mc:MovieClip):Void { var c:C; } }";
    let generated = super_accessors::compile_sources(&[("C.as", class_c), ("B.as", "class B { function m() {} }"), ("Main.as", main)], 8);
    super_accessors::body_of(&generated, super_accessors::block_index(&generated, "C"), name)
}

#[test]
fn a_local_captured_by_a_closure_lives_in_a_variable() {
    let c = "class C {\n    function f(p) {\n        var n = 0;\n        var k;\n        var g = function() { n++; };\n    }\n}\n";
    let lines = method_of_source(c, "f");
    assert_eq!(lines[0], "function(p:r1) regs=4 flags=FunctionFlags(SUPPRESS_THIS | SUPPRESS_ARGUMENTS | SUPPRESS_SUPER)");
    assert_eq!(&lines[1..3], ["push 'n', 0", "DefineLocal"]);
    // k: register 2, no code. g: register 3 holding the closure.
    assert!(lines.iter().any(|l| l == "store r3"));
    assert!(!lines.iter().any(|l| l == "store r2"));
    // Inside the closure n is reached by name.
    assert!(lines.iter().any(|l| l == "  push 'n', 'n'"), "{lines:#?}");
}

#[test]
fn this_arguments_super_are_preloaded_only_when_used() {
    let c = "class C extends B {\n    function f() { return arguments.length; }\n    function g() { super.m(); }\n}\n";
    let f = method_of_source(c, "f");
    assert_eq!(f[0], "function() regs=2 flags=FunctionFlags(SUPPRESS_THIS | PRELOAD_ARGUMENTS | SUPPRESS_SUPER)");
    assert_eq!(&f[1..], ["push r1, 'length'", "GetMember", "Return"]);
    let g = method_of_source(c, "g");
    assert_eq!(g[0], "function() regs=2 flags=FunctionFlags(SUPPRESS_THIS | SUPPRESS_ARGUMENTS | PRELOAD_SUPER)");
    assert_eq!(&g[1..], ["push 0, r1, 'm'", "CallMethod", "Pop"]);
}

#[test]
fn this_index_with_a_computed_name() {
    let mut b = Build::default();
    let this = b.e(ExprKind::This);
    let seg = b.str("seg");
    let i = b.local("i");
    let name = b.bin(BinaryOp::Add, seg, i);
    let index = b.e(ExprKind::Index(Box::new(this), Box::new(name)));
    let ret = stmt(StmtKind::Return(Some(index)));
    let members = vec![method("f", false, function(&["i"], vec![ret]))];
    let generated = compile(vec![class(b, "C", None, members)], &options());
    assert_eq!(&method_listing(&generated, "f")[1..], ["push r1, 'seg', r2", "Add2", "GetMember", "Return"]);
}

#[test]
fn object_literal_and_casts() {
    let mut b = Build::default();
    let (tx, ty) = (b.local("tx"), b.local("ty"));
    let obj = b.e(ExprKind::Object(vec![("tx".into(), tx), ("ty".into(), ty)]));
    let ret = stmt(StmtKind::Return(Some(obj)));
    let string = b.class_ref("String");
    let x = b.local("tx");
    let to_string = b.call(string, vec![x]);
    let clip = b.class_ref("MovieClip");
    let y = b.local("ty");
    let to_clip = b.call(clip, vec![y]);
    let members = vec![
        method("f", false, function(&["tx", "ty"], vec![ret])),
        method("g", false, function(&["tx", "ty"], vec![expr_stmt(to_string), expr_stmt(to_clip)])),
    ];
    let generated = compile(vec![class(b, "C", None, members)], &options());
    assert_eq!(&method_listing(&generated, "f")[1..], ["push 'tx', r1, 'ty', r2, 2", "InitObject", "Return"]);
    assert_eq!(&method_listing(&generated, "g")[1..], ["push r1", "ToString", "Pop", "push 'MovieClip'", "GetVariable", "push r2", "CastOp", "Pop"]);
}

// ----- running generated code -----

/// Compiles `static function run()` of a class made of `body` and runs it; returns the traces.
fn run(b: Build, params: &[&str], body: Vec<Stmt>, args: Vec<vm::V>) -> Vec<String> {
    run_with(b, params, body, args, &options())
}

fn run_with(b: Build, params: &[&str], body: Vec<Stmt>, args: Vec<vm::V>, opts: &CodegenOptions) -> Vec<String> {
    let generated = compile(vec![class(b, "T", None, vec![method("run", true, function(params, body))])], opts);
    let mut machine = vm::Vm::default();
    machine.run_block(&generated.classes[0].actions).expect("class defined");
    machine.call_static("T", "run", args).expect("run");
    machine.traces
}

fn num(n: f64) -> vm::V {
    vm::V::Num(n)
}

#[test]
fn for_loop_counts() {
    let mut b = Build::default();
    let zero = b.int(0);
    let (i1, n) = (b.local("i"), b.local("n"));
    let cond = b.bin(BinaryOp::Lt, i1, n);
    let i2 = b.local("i");
    let inc = b.e(ExprKind::Update { op: UpdateOp::Increment, prefix: false, target: Box::new(i2) });
    let i3 = b.local("i");
    let body = b.trace(i3);
    let for_stmt = stmt(StmtKind::For {
        init: Some(ForInit::Var(vec![VarDecl { name: "i".into(), ty: None, init: Some(zero), pos: p() }])),
        cond: Some(cond),
        update: vec![inc],
        body: Box::new(body),
    });
    assert_eq!(run(b, &["n"], vec![for_stmt], vec![num(3.0)]), ["0", "1", "2"]);
}

#[test]
fn while_with_break_and_continue() {
    // var i = 0; while (true) { i++; if (i == 2) continue; if (i > 4) break; trace(i); }
    let mut b = Build::default();
    let zero = b.int(0);
    let t = b.e(ExprKind::Bool(true));
    let i1 = b.local("i");
    let inc = b.e(ExprKind::Update { op: UpdateOp::Increment, prefix: false, target: Box::new(i1) });
    let (i2, two) = (b.local("i"), b.int(2));
    let is_two = b.bin(BinaryOp::Eq, i2, two);
    let (i3, four) = (b.local("i"), b.int(4));
    let past = b.bin(BinaryOp::Gt, i3, four);
    let i4 = b.local("i");
    let tr = b.trace(i4);
    let body = stmt(StmtKind::Block(block(vec![
        expr_stmt(inc),
        stmt(StmtKind::If { cond: is_two, then: Box::new(stmt(StmtKind::Continue)), otherwise: None }),
        stmt(StmtKind::If { cond: past, then: Box::new(stmt(StmtKind::Break)), otherwise: None }),
        tr,
    ])));
    let w = stmt(StmtKind::While { cond: t, body: Box::new(body) });
    assert_eq!(run(b, &[], vec![var("i", Some(zero)), w], vec![]), ["1", "3", "4"]);
}

#[test]
fn switch_falls_through_and_uses_strict_equality() {
    // switch (x) { case 1: trace("one"); case "2": trace("two"); break; default: trace("other"); }
    let make = |x: vm::V| {
        let mut b = Build::default();
        let subject = b.local("x");
        let (one, two) = (b.int(1), b.str("2"));
        let (s1, s2, s3) = (b.str("one"), b.str("two"), b.str("other"));
        let (t1, t2, t3) = (b.trace(s1), b.trace(s2), b.trace(s3));
        let cases = vec![
            SwitchCase { test: Some(one), body: vec![t1], pos: p() },
            SwitchCase { test: Some(two), body: vec![t2, stmt(StmtKind::Break)], pos: p() },
            SwitchCase { test: None, body: vec![t3], pos: p() },
        ];
        run(b, &["x"], vec![stmt(StmtKind::Switch { subject, cases })], vec![x])
    };
    assert_eq!(make(num(1.0)), ["one", "two"]);
    assert_eq!(make(vm::V::Str("2".into())), ["two"]);
    assert_eq!(make(num(2.0)), ["other"], "2 !== \"2\"");
}

#[test]
fn logical_operators_short_circuit_with_values() {
    // trace(a || "fallback"); trace(a && f());  where f would trace "called"
    let mut b = Build::default();
    let (a1, fb) = (b.local("a"), b.str("fallback"));
    let or = b.bin(BinaryOp::Or, a1, fb);
    let t1 = b.trace(or);
    let a2 = b.local("a");
    let callee = b.global("sideEffect");
    let call = b.call(callee, vec![]);
    let and = b.bin(BinaryOp::And, a2, call);
    let t2 = b.trace(and);
    assert_eq!(run(b, &["a"], vec![t1, t2], vec![num(0.0)]), ["fallback", "0"]);
}

#[test]
fn compound_assignment_evaluates_its_object_again_to_read_as_mtasc() {
    // o = {n: 1}; get().n += 5 where get() traces and returns o; trace(o.n): MTASC's
    // OpAssignOp evaluates the target for the store, then again for the old value.
    let mut b = Build::default();
    let one = b.int(1);
    let obj = b.e(ExprKind::Object(vec![("n".into(), one)]));
    let get = b.global("getObject");
    let call = b.call(get, vec![]);
    let target = b.field(call, "n");
    let five = b.int(5);
    let add = b.e(ExprKind::Assign { op: Some(BinaryOp::Add), target: Box::new(target), value: Box::new(five) });
    let o = b.global("o");
    let on = b.field(o, "n");
    let tr = b.trace(on);
    let glob_o = b.global("o");
    let set_o = b.assign(glob_o, obj);
    let generated = compile(vec![class(b, "T", None, vec![method("run", true, function(&[], vec![expr_stmt(set_o), expr_stmt(add), tr]))])], &options());
    let mut machine = vm::Vm::default();
    machine.native("getObject", |vm, _, _| {
        vm.traces.push("get".into());
        vm.globals.get("o").cloned().unwrap_or(vm::V::Undefined)
    });
    machine.run_block(&generated.classes[0].actions).unwrap();
    machine.call_static("T", "run", vec![]).unwrap();
    assert_eq!(machine.traces, ["get", "get", "6"]);
}

#[test]
fn prefix_and_postfix_values() {
    // var i = 5; trace(i++); trace(++i); trace(i);
    let mut b = Build::default();
    let five = b.int(5);
    let i1 = b.local("i");
    let post = b.e(ExprKind::Update { op: UpdateOp::Increment, prefix: false, target: Box::new(i1) });
    let i2 = b.local("i");
    let pre = b.e(ExprKind::Update { op: UpdateOp::Increment, prefix: true, target: Box::new(i2) });
    let i3 = b.local("i");
    let (t1, t2, t3) = (b.trace(post), b.trace(pre), b.trace(i3));
    assert_eq!(run(b, &[], vec![var("i", Some(five)), t1, t2, t3], vec![]), ["5", "7", "7"]);
}

#[test]
fn for_in_visits_keys_and_break_pops_the_rest() {
    // for (var k in o) { trace(k); break; } trace("after"); return "done"  (stack must be clean)
    let mut b = Build::default();
    let one = b.int(1);
    let two = b.int(2);
    let obj = b.e(ExprKind::Object(vec![("a".into(), one), ("b".into(), two)]));
    let k = b.local("k");
    let tr = b.trace(k);
    let after = b.str("after");
    let t_after = b.trace(after);
    let body = stmt(StmtKind::Block(block(vec![tr, stmt(StmtKind::Break)])));
    let loop_stmt = stmt(StmtKind::ForIn {
        target: ForInTarget::Var(VarDecl { name: "k".into(), ty: None, init: None, pos: p() }),
        object: obj,
        body: Box::new(body),
    });
    let generated = compile(vec![class(b, "T", None, vec![method("run", true, function(&[], vec![loop_stmt, t_after]))])], &options());
    let mut machine = vm::Vm::default();
    machine.run_block(&generated.classes[0].actions).unwrap();
    let depth = machine.stack.len();
    machine.call_static("T", "run", vec![]).unwrap();
    assert_eq!(machine.traces.len(), 2);
    assert_eq!(machine.traces[1], "after");
    assert_eq!(machine.stack.len(), depth + 1, "only the call's result is left");
}

#[test]
fn trace_modes() {
    let make = |trace: TraceMode| {
        let mut b = Build::default();
        let s = b.str("hi");
        let t = b.trace(s);
        let mut opts = options();
        opts.trace = trace;
        compile(vec![class(b, "T", None, vec![method("run", true, function(&[], vec![t]))])], &opts)
    };
    assert_eq!(&method_listing(&make(TraceMode::Action), "run")[1..], ["push 'hi'", "Trace"]);
    assert_eq!(&method_listing(&make(TraceMode::Removed), "run")[1..], Vec::<String>::new());
    assert_eq!(
        &method_listing(&make(TraceMode::Function("log.Log.write".into())), "run")[1..],
        ["push 1, 'T.as', 'T::run', 'hi', 4, 'log'", "GetVariable", "push 'Log'", "GetMember", "push 'write'", "CallMethod", "Pop"]
    );
}

// ----- end to end: source text through the parser and typer, run on the VM -----

/// Compiles `Main.as` (and helpers) with `-main`, runs every class block then the main call.
fn run_program(files: &[(&str, &str)]) -> Vec<String> {
    run_program_at(8, files)
}

/// `run_program` for SWF `version`.
fn run_program_at(version: u8, files: &[(&str, &str)]) -> Vec<String> {
    use std::borrow::Cow;
    let mut cp = crate::classpath::ClassPath::empty();
    cp.add_files("", files.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(8);
    let mut sources = SourceMap::default();
    let typer_options = crate::typer::TyperOptions { version: 8, main: true, ..Default::default() };
    let typed = crate::typer::type_program(&cp, &[path("Main")], &typer_options, &mut sources)
        .unwrap_or_else(|f| panic!("{}", sources.render(&f.error, crate::error::PosStyle::Java)));
    let opts = CodegenOptions { version, ..options() };
    let generated = generate(&typed.program, &sources, &opts).expect("generates");
    let mut machine = vm::Vm::default();
    for block in &generated.classes {
        machine.run_block(&block.actions).expect("class block runs");
    }
    machine.run_block(generated.main.as_ref().unwrap()).expect("main runs");
    machine.traces
}

#[test]
fn end_to_end_closures_share_captured_locals() {
    let main = r#"
class Main {
    static function counter():Object {
        var count:Number = 0;
        var inc:Function = function():Number { count++; return count; };
        var peek:Function = function():Number { return count; };
        return {inc: inc, peek: peek};
    }
    static function main(mc:MovieClip):Void {
        var c:Object = counter();
        c.inc();
        c.inc();
        trace(c.peek());
        var fs:Array = [];
        for (var i:Number = 0; i < 3; i++) { fs.push(function():Number { return i; }); }
        trace(fs[0]());
    }
}
"#;
    assert_eq!(run_program(&[("Main.as", main)]), ["2", "3"]);
}

#[test]
fn end_to_end_classes_fields_statics_and_inheritance() {
    let shape = r#"
class geo.Shape {
    static var made:Number = 0;
    var name:String = "shape";
    function Shape() { made++; }
    function describe():String { return name + ":" + area(); }
    function area():Number { return 0; }
}
"#;
    let square = r#"
class geo.Square extends geo.Shape {
    var side:Number;
    function Square(s:Number) { super(); side = s; name = "square"; }
    function area():Number { return side * side; }
}
"#;
    let main = r#"
import geo.*;
class Main {
    static function main(mc:MovieClip):Void {
        var a:Shape = new Shape();
        var b:Shape = new Square(3);
        var c:Shape = new Shape();
        trace(a.describe());
        trace(b.describe());
        trace(Shape.made);
    }
}
"#;
    let traces = run_program(&[("geo/Shape.as", shape), ("geo/Square.as", square), ("Main.as", main)]);
    // Two Shapes made directly, one through Square's super().
    assert_eq!(traces, ["shape:0", "square:9", "3"]);
}

#[test]
fn end_to_end_control_flow() {
    let main = r#"
class Main {
    static function kind(s:String):String {
        switch (s) {
            case "a": return "letter a";
            case "1":
            case "2": return "digit";
            default: return "other";
        }
    }
    static function main(mc:MovieClip):Void {
        trace(kind("a") + "," + kind("2") + "," + kind("z"));
        var total:Number = 0;
        var i:Number = 10;
        do { total += i; i -= 3; } while (i > 0);
        trace(total);
        var keys:String = "";
        var o:Object = {x: 1, y: 2};
        for (var k:String in o) { keys += k; }
        trace(keys.length);
        var n:Number = 0;
        while (true) { if (++n >= 5) break; }
        trace(n);
        trace(n > 3 ? "big" : "small");
    }
}
"#;
    assert_eq!(run_program(&[("Main.as", main)]), ["letter a,digit,other", "22", "2", "5", "big"]);
}

#[test]
fn a_class_over_32k_is_refused() {
    let mut b = Build::default();
    let mut body = Vec::new();
    for i in 0..3000 {
        let s = b.str(&format!("line {i} of a long method"));
        body.push(b.trace(s));
    }
    let members = vec![method("big", false, function(&[], body))];
    let program = TypedProgram { classes: vec![class(b, "pkg.Big", None, members)], main_class: None };
    let error = generate(&program, &sources(), &options()).unwrap_err();
    assert_eq!(error.message, "Class pkg.Big excess 32K bytecode limit, please split it");
}

// ----- SWF 6 -----

fn swf6_options() -> CodegenOptions {
    CodegenOptions { version: 6, ..options() }
}

/// SWF 7 actions: DefineFunction2, Try, Throw, CastOp, ImplementsOp, Extends.
const SWF7_OPCODES: [u8; 6] = [0x8E, 0x8F, 0x2A, 0x2B, 0x2C, 0x69];

/// Every opcode of a block, nested function bodies included.
fn all_opcodes(bytes: &[u8], out: &mut Vec<u8>) {
    let mut reader = Reader::new(bytes, 6);
    while !reader.get_ref().is_empty() {
        out.push(reader.get_ref()[0]);
        match reader.read_action().expect("decodable action") {
            Action::DefineFunction(f) => all_opcodes(f.actions, out),
            Action::DefineFunction2(f) => all_opcodes(f.actions, out),
            _ => {}
        }
    }
}

fn assert_swf6_only(generated: &Generated) {
    let classes = generated.classes.iter().map(|c| (c.actions.as_slice(), true));
    for (block, is_class) in classes.chain(generated.main.as_deref().map(|m| (m, false))) {
        let mut opcodes = Vec::new();
        all_opcodes(block, &mut opcodes);
        if is_class {
            assert!(opcodes.contains(&0x9B), "functions are DefineFunction");
        }
        let found: Vec<&u8> = opcodes.iter().filter(|op| SWF7_OPCODES.contains(op)).collect();
        assert!(found.is_empty(), "SWF 7 actions in a SWF 6 block: {found:x?}\n{}", listing(block).join("\n"));
    }
}

/// class Base { var n; function Base(n0) { this.n = n0; } function describe() { return "B" + n; } }
fn base_class() -> TypedClass {
    let mut b = Build::default();
    let this = b.e(ExprKind::This);
    let this_n = b.field(this, "n");
    let n0 = b.local("n0");
    let set_n = b.assign(this_n, n0);
    let b_str = b.str("B");
    let n = b.member("n");
    let describe = b.bin(BinaryOp::Add, b_str, n);
    let members = vec![
        field_var("n", false, None),
        method("Base", false, function(&["n0"], vec![expr_stmt(set_n)])),
        method("describe", false, function(&[], vec![stmt(StmtKind::Return(Some(describe)))])),
    ];
    class(b, "Base", None, members)
}

/// class Child extends Base {
///     function Child(k) { super(k * 2); }
///     function describe() { return "C" + super.describe(); }
///     static function run() {
///         var c = new Child(3); trace(c.describe());
///         var total = 0; var add = function (x) { total = total + x; };
///         for (var i = 0; i < 4; i++) add(i);
///         trace(total);
///         switch (total) { case 5: trace("five"); break; case 6: trace("six"); break; default: trace("other"); }
///     }
/// }
fn child_class() -> TypedClass {
    let mut b = Build::default();
    let sup = b.e(ExprKind::Super);
    let k = b.local("k");
    let two = b.int(2);
    let double = b.bin(BinaryOp::Mul, k, two);
    let super_call = b.call(sup, vec![double]);
    let c_str = b.str("C");
    let sup2 = b.e(ExprKind::Super);
    let sup_describe = b.field(sup2, "describe");
    let inherited = b.call(sup_describe, vec![]);
    let describe = b.bin(BinaryOp::Add, c_str, inherited);

    let child = b.class_ref("Child");
    let three = b.int(3);
    let made = b.e(ExprKind::New(Box::new(child), vec![three]));
    let c = b.local("c");
    let c_describe = b.field(c, "describe");
    let described = b.call(c_describe, vec![]);
    let trace_described = b.trace(described);
    let zero = b.int(0);
    let (total_l, total_r, x) = (b.local("total"), b.local("total"), b.local("x"));
    let sum = b.bin(BinaryOp::Add, total_r, x);
    let accumulate = b.assign(total_l, sum);
    let closure = b.e(ExprKind::Function(Box::new(function(&["x"], vec![expr_stmt(accumulate)]))));
    let start = b.int(0);
    let (i1, i2, i3) = (b.local("i"), b.local("i"), b.local("i"));
    let four = b.int(4);
    let cond = b.bin(BinaryOp::Lt, i1, four);
    let inc = b.e(ExprKind::Update { op: UpdateOp::Increment, prefix: false, target: Box::new(i2) });
    let add = b.local("add");
    let add_i = b.call(add, vec![i3]);
    let for_stmt = stmt(StmtKind::For {
        init: Some(ForInit::Var(vec![VarDecl { name: "i".into(), ty: None, init: Some(start), pos: p() }])),
        cond: Some(cond),
        update: vec![inc],
        body: Box::new(expr_stmt(add_i)),
    });
    let total = b.local("total");
    let trace_total = b.trace(total);
    let subject = b.local("total");
    let (five, six) = (b.int(5), b.int(6));
    let (s5, s6, so) = (b.str("five"), b.str("six"), b.str("other"));
    let (t5, t6, to) = (b.trace(s5), b.trace(s6), b.trace(so));
    let case = |test, body| SwitchCase { test, body, pos: p() };
    let switch = stmt(StmtKind::Switch {
        subject,
        cases: vec![
            case(Some(five), vec![t5, stmt(StmtKind::Break)]),
            case(Some(six), vec![t6, stmt(StmtKind::Break)]),
            case(None, vec![to]),
        ],
    });
    let run_body = vec![var("c", Some(made)), trace_described, var("total", Some(zero)), var("add", Some(closure)), for_stmt, trace_total, switch];
    let members = vec![
        method("Child", false, function(&["k"], vec![expr_stmt(super_call)])),
        method("describe", false, function(&[], vec![stmt(StmtKind::Return(Some(describe)))])),
        method("run", true, function(&[], run_body)),
    ];
    class(b, "Child", Some("Base"), members)
}

#[test]
fn swf6_movie_has_no_swf7_action() {
    let mut child = child_class();
    child.interfaces = vec![path("I")];
    let program = TypedProgram { classes: vec![base_class(), child], main_class: Some(path("Child")) };
    let generated = generate(&program, &sources(), &swf6_options()).expect("generates");
    assert_swf6_only(&generated);
    let text = listing(&generated.classes[1].actions).join("\n");
    assert!(!text.contains("ImplementsOp"), "{text}");
}

#[test]
fn swf6_functions_keep_locals_in_variables() {
    let generated = compile(vec![base_class(), child_class()], &swf6_options());
    let run = method_listing_in(&generated.classes[1].actions, "run");
    assert_eq!(run[0], "function() v1");
    assert_eq!(&run[1..4], ["push 'c', 3, 1, 'Child'", "NewObject", "DefineLocal"]);
    assert!(!run.iter().any(|l| l.starts_with("store r")), "no register in the function: {run:#?}");
    assert!(run.iter().any(|l| l == "DefineLocal"), "{run:#?}");
    let constructor = listing(&generated.classes[0].actions);
    assert!(constructor.iter().any(|l| l == "function(n0) v1"), "{constructor:#?}");
    // this and n (a member) through GetVariable "this".
    assert!(constructor.join("\n").contains("  push 'this'\n  GetVariable\n  push 'n', 'n0'\n  GetVariable\n  SetMember"), "{constructor:#?}");
}

#[test]
fn swf6_super_goes_through_the_class_prototype() {
    let generated = compile(vec![base_class(), child_class()], &swf6_options());
    let text = listing(&generated.classes[1].actions).join("\n");
    // super(k * 2): Child.prototype.__constructor__.call(this, k * 2)
    assert!(text.contains("  push 'this'\n  GetVariable\n  push 2, 'Child'\n  GetVariable\n  push 'prototype'\n  GetMember\n  push '__constructor__'\n  GetMember\n  push 'call'\n  CallMethod\n  Pop"), "{text}");
    // super.describe(): Child.prototype.__proto__.describe.call(this)
    assert!(text.contains("  push '__proto__'\n  GetMember\n  push 'describe'\n  GetMember\n  push 'call'\n  CallMethod"), "{text}");
}

#[test]
fn swf6_program_runs() {
    let generated = compile(vec![base_class(), child_class()], &swf6_options());
    let mut machine = vm::Vm::default();
    for class in &generated.classes {
        machine.run_block(&class.actions).expect("class defined");
    }
    let depth = machine.stack.len();
    machine.call_static("Child", "run", vec![]).expect("run");
    assert_eq!(machine.traces, ["CB6", "6", "six"]);
    assert_eq!(machine.stack.len(), depth + 1, "the switch left nothing on the stack");
}

#[test]
fn swf6_writes_try_and_throw_as_mtasc() {
    for with_try in [true, false] {
        let mut b = Build::default();
        let value = b.str("boom");
        let throw = stmt(StmtKind::Throw(value));
        let body = if with_try {
            stmt(StmtKind::Try { body: block(vec![throw]), catches: vec![], finally: Some(block(vec![])) })
        } else {
            throw
        };
        let program = TypedProgram { classes: vec![class(b, "T", None, vec![method("f", true, function(&[], vec![body]))])], main_class: None };
        let generated = generate(&program, &sources(), &swf6_options()).expect("SWF 6 takes try and throw, as MTASC");
        let text = listing(&generated.classes[0].actions).join("\n");
        // The listing shows a Try's bodies as bytes: the throw inside is ActionThrow, 0x2A.
        let expected = if with_try { "try_body: [150, 2, 0, 8, 4, 42" } else { "  push 'boom'\n  Throw" };
        assert!(text.contains(expected), "{text}");
    }
}

#[test]
fn swf6_class_casts_pass_the_value() {
    let mut b = Build::default();
    let clip = b.class_ref("MovieClip");
    let y = b.local("y");
    let to_clip = b.call(clip, vec![y]);
    let generated = compile(vec![class(b, "C", None, vec![method("g", false, function(&["y"], vec![stmt(StmtKind::Return(Some(to_clip)))]))])], &swf6_options());
    assert_eq!(&method_listing(&generated, "g")[1..], ["push 'y'", "GetVariable", "Return"]);
}

/// `a[i++] += 10` and `a[i++]++`: the index is evaluated twice at every version, as in
/// MTASC's SWF.
#[test]
fn element_updates_evaluate_the_index_again_to_read_as_mtasc() {
    // MTASC's OpAssignOp and EUnop: the key for the store, then again for the old value.
    let main = r#"
class Main {
    static function main(mc:MovieClip):Void {
        var a:Array = [1, 2, 3, 4];
        var i:Number = 0;
        a[i++] += 10;
        trace(a[0]); trace(i);
        a[i++]++;
        trace(a[2]); trace(i);
    }
}"#;
    for version in [6, 7, 8] {
        assert_eq!(run_program_at(version, &[("Main.as", main)]), ["12", "2", "5", "4"], "SWF {version}");
    }
}

/// `trace(o.p = 3)` in a SWF 6 function: the value is kept in the function's own hidden local
/// across SetMember (a setter it runs shares register 0); SWF 8 keeps it in register 0.
#[test]
fn swf6_assignment_value_survives_the_store() {
    // class C { static function f(o) { trace(o.p = 3); } }
    let class_c = || {
        let mut b = Build::default();
        let o = b.local("o");
        let o_p = b.field(o, "p");
        let three = b.int(3);
        let assigned = b.assign(o_p, three);
        let traced = b.trace(assigned);
        class(b, "C", None, vec![method("f", true, function(&["o"], vec![traced]))])
    };
    let swf6 = method_listing(&compile(vec![class_c()], &swf6_options()), "f");
    let expected = ["push 'o'", "GetVariable", "push 'p', 3", "PushDuplicate", "push '#v'", "StackSwap", "DefineLocal", "SetMember", "push '#v'", "GetVariable", "Trace"];
    assert_eq!(&swf6[1..12], expected.map(String::from), "{swf6:#?}");
    let swf8 = method_listing(&compile(vec![class_c()], &options()), "f");
    assert!(swf8.iter().any(|l| l == "store r0") && !swf8.iter().any(|l| l.contains("#v")), "{swf8:#?}");
}
