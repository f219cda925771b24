//! Frame code (`-timeline`) from source text through the typer and the code generator,
//! run on the test VM with the timeline on the scope chain, at SWF 8 and 6: hoisted
//! function statements, timeline `var`s against a function's, names found nowhere looked
//! up when the frame runs, types checked, classes from the class path.

use std::borrow::Cow;

use super::*;
use crate::tast::TypedFrame;
use crate::timeline::FrameSource;

/// Typer and code generator for a frame script beside the class files `classes`.
fn compile_frame(frame: &str, classes: &[(&str, &str)], version: u8) -> Result<(Generated, Vec<crate::swfgen::FrameScript>), String> {
    let mut cp = crate::classpath::ClassPath::empty();
    cp.add_files("", classes.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(8);
    let mut sources = SourceMap::default();
    let typer_options = crate::typer::TyperOptions { version, ..Default::default() };
    let frames = [FrameSource { frame: 1, path: "frame1.as".into(), text: frame.into() }];
    let typed = crate::typer::type_program_and_frames(&cp, &[], &frames, &typer_options, &mut sources)
        .map_err(|f| sources.render(&f.error, crate::error::PosStyle::Java))?;
    let opts = CodegenOptions { version, ..options() };
    let generated = generate(&typed.program, &sources, &opts).map_err(|e| sources.render(&e, crate::error::PosStyle::Java))?;
    let frames: &[TypedFrame] = &typed.frames;
    let scripts = super::super::frame::generate_frames(frames, &sources, &opts).map_err(|e| sources.render(&e, crate::error::PosStyle::Java))?;
    Ok((generated, scripts))
}

/// The traces of the frame (its classes defined first), and the timeline's variables named.
fn run_frame(frame: &str, classes: &[(&str, &str)], version: u8, names: &[&str]) -> (Vec<String>, Vec<Option<vm::V>>) {
    let (generated, scripts) = compile_frame(frame, classes, version).unwrap_or_else(|e| panic!("{e}"));
    let mut machine = vm::Vm::default();
    for block in &generated.classes {
        machine.run_block(&block.actions).expect("class block runs");
    }
    let timeline = machine.run_frame(&scripts[0].actions).expect("frame runs");
    let vars = names.iter().map(|n| machine.own_property(timeline, n)).collect();
    (machine.traces, vars)
}

fn assert_frame_traces(frame: &str, classes: &[(&str, &str)], expected: &[&str]) {
    for version in [8, 6] {
        assert_eq!(run_frame(frame, classes, version, &[]).0, expected, "SWF {version}, frame:\n{frame}");
    }
}

#[test]
fn function_statements_are_defined_before_the_first_statement() {
    assert_frame_traces(
        r#"trace(twice(21));
        function twice(x:Number):Number { return x * 2; }
        trace(later());
        function later():String { return "first"; }
        function later():String { return "second"; }
        if (true) { function inBlock():String { return "in block"; } }
        trace(inBlock());
        function outer():String {
            return inner();
            function inner():String { return "inner"; }
        }
        trace(outer());"#,
        &[],
        &["42", "second", "in block", "inner"],
    );
}

#[test]
fn a_timeline_var_is_the_timelines_and_a_functions_var_its_own() {
    let frame = r#"var n:Number = 1;
        function own():Number { var n:Number = 2; return n; }
        function shared():Void { n = 5; }
        trace(own());
        trace(n);
        shared();
        trace(n);
        for (var i:Number = 0; i < 2; i++) {}
        for (var i:Number = 7; i < 8; i++) {}
        trace(i);"#;
    for version in [8, 6] {
        let (traces, vars) = run_frame(frame, &[], version, &["n", "i", "own", "shared"]);
        assert_eq!(traces, ["2", "1", "5", "8"], "SWF {version}");
        assert_eq!(vars[0], Some(vm::V::Num(5.0)), "SWF {version}: n is the timeline's");
        assert_eq!(vars[1], Some(vm::V::Num(8.0)), "SWF {version}: i is the timeline's");
        assert!(matches!(vars[2], Some(vm::V::Obj(_))), "SWF {version}: the function statement is the timeline's");
        assert!(matches!(vars[3], Some(vm::V::Obj(_))), "SWF {version}: the function statement is the timeline's");
    }
}

#[test]
fn names_declared_nowhere_are_looked_up_when_the_frame_runs() {
    assert_frame_traces(
        r#"trace(notYet);
        notYet = 3;
        trace(notYet + 1);
        function readLater():Number { return setLater * 2; }
        setLater = 10;
        trace(readLater());
        var o = {};
        o.deep = {v: "dyn"};
        trace(o.deep.v);
        trace(UndefinedClassLike);"#,
        &[],
        &["undefined", "4", "20", "dyn", "undefined"],
    );
}

/// From SWF 7 the local is a register for the whole function, as the IDE put it; at SWF 6
/// the IDE's DefineLocal2 makes it a variable only where `var` stands, so the assignment
/// before it reaches the timeline's.
#[test]
fn a_functions_var_used_before_its_declaration() {
    let frame = r#"var x = "timeline";
        function f():String { x = "local"; var x; return x; }
        trace(f());
        trace(x);"#;
    assert_eq!(run_frame(frame, &[], 8, &[]).0, ["local", "timeline"]);
    assert_eq!(run_frame(frame, &[], 6, &[]).0, ["undefined", "local"]);
}

#[test]
fn declared_types_are_checked_as_mtasc_checks_them() {
    let error = |frame: &str| compile_frame(frame, &[], 8).err().unwrap_or_default();
    assert_eq!(error("var a = 1;\nvar n:Number = \"a\";\n"), "frame1.as:2: characters 15-18 : type error String should be Number");
    assert_eq!(
        error("function f(x:Number):String { return x; }\n"),
        "frame1.as:1: characters 37-38 : type error Number should be String"
    );
    assert_eq!(error("var s:String = \"a\";\nvar s:Number;\n"), "frame1.as:2: characters 0-5 : type error Local variable redefinition : s");
    assert_eq!(error("var p:NoSuchClass;\n"), "frame1.as:1: characters 0-5 : type error class not found : NoSuchClass");
    assert_eq!(error("Math.nothing();\n"), "frame1.as:1: characters 0-12 : type error Math has no static field nothing");
}

#[test]
fn a_class_in_a_frame_script_is_refused_as_the_ide_refused_it() {
    assert_eq!(
        compile_frame("import flash.geom.Point;\nclass A {}\n", &[], 8).err().unwrap_or_default(),
        "frame1.as:2: characters 0-5 : parse error Classes may only be defined in external ActionScript 2.0 class scripts"
    );
}

const SEGMENT: &str = r#"
class Segment {
    var len:Number;
    function Segment(len:Number) { this.len = len; }
    function twice():Number { return len * 2; }
    static function make(n:Number):Segment { return new Segment(n); }
}
"#;

#[test]
fn a_class_used_from_frame_code_comes_from_the_class_path() {
    let frame = r#"var s:Segment = new Segment(4);
        trace(s.twice());
        trace(Segment.make(5).len);"#;
    assert_frame_traces(frame, &[("Segment.as", SEGMENT)], &["8", "5"]);
    let (generated, _) = compile_frame(frame, &[("Segment.as", SEGMENT)], 8).expect("compiles");
    let exports: Vec<&str> = generated.classes.iter().map(|c| c.export_name.as_str()).collect();
    assert_eq!(exports, ["__Packages.Segment"], "the class is compiled as MTASC places it; the timeline's own class is not");
    assert_eq!(
        compile_frame("var s:Segment = new Segment(4);\nvar t:String = s.twice();\n", &[("Segment.as", SEGMENT)], 8).err().unwrap_or_default(),
        "frame1.as:2: characters 15-24 : type error Number should be String"
    );
}

#[test]
fn frame_level_code_keeps_nothing_in_registers_and_functions_do_from_swf_7() {
    let frame = "var a = 1;\nfunction f(x) { var y = x + 1; return y; }\ntrace(f(a));\n";
    let (_, scripts) = compile_frame(frame, &[], 8).expect("compiles");
    assert_eq!(
        listing(&scripts[0].actions),
        [
            "pool f,a",
            "push 'f'",
            "function(x:r1) regs=3 flags=FunctionFlags(SUPPRESS_THIS | SUPPRESS_ARGUMENTS | SUPPRESS_SUPER)",
            "  push r1, 1",
            "  Add2",
            "  store r2",
            "  Pop",
            "  push r2",
            "  Return",
            "DefineLocal",
            "push 'a', 1",
            "DefineLocal",
            "push 'a'",
            "GetVariable",
            "push 1, 'f'",
            "CallFunction",
            "Trace",
            "end",
        ]
    );
    let (_, scripts) = compile_frame(frame, &[], 6).expect("compiles");
    let lines = listing(&scripts[0].actions);
    assert_eq!(lines[2], "function(x) v1", "SWF 6: DefineFunction, locals by name: {lines:#?}");
    assert!(lines.iter().all(|l| !l.contains(" r")), "SWF 6: no register: {lines:#?}");
}

#[test]
fn the_typer_binds_names_found_nowhere_to_a_lookup_when_the_frame_runs() {
    let mut cp = crate::classpath::ClassPath::empty();
    cp.add_embedded_std(8);
    let mut sources = SourceMap::default();
    let frames = [FrameSource { frame: 1, path: "frame1.as".into(), text: "var n = 1;\nseg0._x = _xmouse + n;\ntrace(Math.PI);\n".into() }];
    let typer_options = crate::typer::TyperOptions { version: 8, ..Default::default() };
    let typed = crate::typer::type_program_and_frames(&cp, &[], &frames, &typer_options, &mut sources).map_err(|f| f.error.message).expect("types");
    let mut bound: Vec<String> = typed.frames[0].names.bindings.values().map(|b| format!("{b:?}")).collect();
    bound.sort();
    assert_eq!(
        bound,
        ["Builtin(Trace)", "Class(TypePath { package: [], name: \"Math\" })", "Local(\"n\")", "Runtime(\"_xmouse\")", "Runtime(\"seg0\")", "Static { class: TypePath { package: [], name: \"Math\" }, name: \"PI\" }"]
    );
}
