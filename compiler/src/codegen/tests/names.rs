//! Names as the typer resolved them, run on the test VM at SWF 8 and 6: a name before a
//! later `var` of it, a block's local beside a same-named method or static in a later
//! block, and Flash 8's function-wide `var` where MTASC would have refused the program.

use super::super_accessors::compile_sources;
use super::*;

/// The traces of `Main.main` for `class Main { members }`, compiled for SWF `version`.
fn traces(members: &str, version: u8) -> Vec<String> {
    let main = format!("class Main {{\n{members}\n}}\n");
    run(&compile_sources(&[("Main.as", &main)], version))
}

/// The traces of a generated program: its class blocks, then the main call.
fn run(generated: &Generated) -> Vec<String> {
    let mut machine = vm::Vm::default();
    for block in &generated.classes {
        machine.run_block(&block.actions).expect("class block runs");
    }
    machine.run_block(generated.main.as_ref().expect("a main call")).expect("main runs");
    machine.traces
}

fn assert_traces(members: &str, expected: &[&str]) {
    for version in [8, 6] {
        assert_eq!(traces(members, version), expected, "SWF {version}, class Main {{ {members} }}");
    }
}

#[test]
fn a_name_before_a_later_var_reads_the_static() {
    assert_traces(
        r#"static var level:String = "static";
        static function main(mc:MovieClip):Void {
            trace(level);
            var level:String = "local";
            trace(level);
            trace(Main.level);
        }"#,
        &["static", "local", "static"],
    );
}

#[test]
fn an_assignment_before_a_later_var_writes_the_static() {
    assert_traces(
        r#"static var count:Number = 1;
        static function main(mc:MovieClip):Void {
            count = 2;
            var count:Number = 3;
            trace(Main.count);
            trace(count);
        }"#,
        &["2", "3"],
    );
}

#[test]
fn an_ended_block_local_does_not_hide_the_method_called_later() {
    assert_traces(
        r#"static function isFactoryBean(name:String):Boolean { return name == "factory"; }
        static function main(mc:MovieClip):Void {
            var names:Array = ["bean", "factory"];
            for (var i:Number = 0; i < names.length; i++) {
                var isFactoryBean:Boolean = true;
            }
            for (var j:Number = 0; j < names.length; j++) {
                trace(isFactoryBean(names[j]));
            }
        }"#,
        &["false", "true"],
    );
}

#[test]
fn an_ended_block_local_does_not_hide_the_static_read_later() {
    assert_traces(
        r#"static var n:String = "static";
        static function main(mc:MovieClip):Void {
            if (true) {
                var n:String = "local";
                trace(n);
            }
            trace(n);
        }"#,
        &["local", "static"],
    );
}

#[test]
fn a_loop_variable_used_after_its_loop_keeps_its_value() {
    // MTASC refuses it (`Unknown variable i`); Flash 8's `var` belongs to the whole function.
    assert_traces(
        r#"static function main(mc:MovieClip):Void {
            for (var i:Number = 0; i < 3; i++) {}
            trace(i);
            for (i = 5; i < 7; i++) {}
            trace(i);
        }"#,
        &["3", "7"],
    );
}

#[test]
fn a_redeclared_var_is_the_same_local() {
    assert_traces(
        r#"static function main(mc:MovieClip):Void {
            var dx:Number = 1;
            var f:Function = function () { return dx; };
            var dx:Number = dx + 1;
            trace(dx);
            trace(f());
        }"#,
        &["2", "2"],
    );
}

#[test]
fn a_local_named_like_a_package_sends_the_class_through_global() {
    let thing = "class pkg.Thing { static var label:String = \"thing\"; }";
    let main = "import pkg.Thing;\nclass Main {\n    static function main(mc:MovieClip):Void {\n        var pkg:String = \"local\";\n        trace(Thing.label);\n        trace(pkg);\n    }\n}\n";
    for version in [8, 6] {
        let generated = compile_sources(&[("Main.as", main), ("pkg/Thing.as", thing)], version);
        assert_eq!(run(&generated), ["thing", "local"], "SWF {version}");
        let lines = super::super_accessors::body_of(&generated, super::super_accessors::block_index(&generated, "Main"), "main");
        let global = lines.iter().position(|l| l == "push '_global'").unwrap_or_else(|| panic!("{lines:#?}"));
        assert_eq!(lines[global + 1..global + 4], ["GetVariable", "push 'pkg'", "GetMember"], "SWF {version}: {lines:#?}");
    }
}

#[test]
fn trace_inside_with_on_an_untyped_object_is_a_call_by_name() {
    // MTASC's typer turns the name into a `with` lookup, so its code generator no longer
    // sees the built-in: a call of the function `trace` found through the scope chain.
    let main = "class Main {\n    static function main(mc:MovieClip):Void {\n        var loose = {};\n        with (loose) { trace(\"by name\"); }\n        var typed:Object = {};\n        with (typed) { trace(\"action\"); }\n    }\n}\n";
    let generated = compile_sources(&[("Main.as", main)], 8);
    let lines = super::super_accessors::body_of(&generated, super::super_accessors::block_index(&generated, "Main"), "main");
    // The listing keeps a With body's bytes: CallFunction is 0x3D (61), Pop 0x17 (23), Trace 0x26 (38).
    let withs: Vec<&String> = lines.iter().filter(|l| l.starts_with("With(")).collect();
    assert_eq!(withs.len(), 2, "{lines:#?}");
    assert!(withs[0].ends_with(", 61, 23] })"), "a call by name in the untyped with: {}", withs[0]);
    assert!(withs[1].ends_with(", 38] })"), "the Trace action in the typed with: {}", withs[1]);
}

#[test]
fn a_var_without_value_after_an_ended_local_of_its_name_is_a_new_local() {
    // MTASC gives the second `var x` a register of its own: undefined, not 5 (its SWF in
    // Ruffle traces `undefined`). At SWF 6, where locals are variables, it is reset.
    // (The test VM prints undefined as SWF 7 does at every version.)
    let members = r#"static function main(mc:MovieClip):Void {
            if (true) { var x:Number = 5; }
            if (true) { var x; trace(x); }
        }"#;
    assert_traces(members, &["undefined"]);
}

#[test]
fn a_renewed_local_in_a_loop_keeps_its_own_value_from_pass_to_pass() {
    // MTASC's register for the second `q` starts undefined and is never reset.
    let members = r#"static function main(mc:MovieClip):Void {
            if (true) { var q:String = "old"; }
            var k:Number = 0;
            while (k < 2) { k++; var q; trace(q); q = "pass " + k; }
        }"#;
    assert_eq!(traces(members, 8), ["undefined", "pass 1"]);
}

#[test]
fn a_var_without_value_reached_again_keeps_the_last_value() {
    assert_traces(
        r#"static function main(mc:MovieClip):Void {
            for (var i:Number = 0; i < 2; i++) { var y; trace(y + "|"); y = i; }
        }"#,
        &["undefined|", "0|"],
    );
}

#[test]
fn public_globals_are_properties_of_global_as_in_mtasc() {
    // MTASC's typer rewrites a public static of TopLevel to `_global.name`; private ones
    // (trace, print, FSCommand2, ...) are the player's own actions.
    let main = "class Main {\n    static function main(mc:MovieClip):Void {\n        clearInterval(7);\n        var s:String = newline;\n        FSCommand2(\"a\", 1);\n        print(mc, \"bframe\");\n    }\n}\n";
    let generated = compile_sources(&[("Main.as", main)], 8);
    let lines = super::super_accessors::body_of(&generated, super::super_accessors::block_index(&generated, "Main"), "main");
    let expected = [
        "push 7, 1, '_global'", "GetVariable", "push 'clearInterval'", "CallMethod", "Pop",
        "push '_global'", "GetVariable", "push 'newline'", "GetMember", "store r2", "Pop",
        // FSCommand2 (0x2D), then one Pop for the result and one per argument and count, as MTASC.
        "push 1, 'a', 2", "Unknown(Unknown { opcode: 45, data: [] })", "Pop", "Pop", "Pop",
        "push 'print:#bframe', r1", "GetUrl2(GetUrl2(GetUrlFlags(0x0)))",
    ];
    assert_eq!(lines[1..=expected.len()], expected, "{lines:#?}");
}

#[test]
fn a_postfix_update_gives_the_old_value_as_read() {
    // MTASC pushes the old value unconverted, then updates: "5" stays a string.
    assert_traces(
        r#"static function main(mc:MovieClip):Void {
            var s = "5";
            trace(s++ + 1);
            trace(s);
        }"#,
        &["51", "6"],
    );
}

#[test]
fn a_local_named_like_a_built_in_is_still_compiled_to_its_action() {
    // MTASC goes by the written name: MTASC 1.14 compiles `int(3.7)` on a local `int` to
    // ToInteger (0x18 in its SWF), so the local is never called.
    assert_traces(
        r#"static function main(mc:MovieClip):Void {
            trace(int(2.5));
            var int = function(v) { return "called with " + v; };
            trace(int(2.5));
        }"#,
        &["2", "2"],
    );
}
