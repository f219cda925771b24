//! Names as the typer resolved them, run on the test VM at SWF 8 and 6: a name before a
//! later `var` of it, a block's local beside a same-named method or static in a later
//! block, and Flash 8's function-wide `var` where MTASC would have refused the program.

use super::super_accessors::compile_sources;
use super::*;

/// The traces of `Main.main` for `class Main { members }`, compiled for SWF `version`.
fn traces(members: &str, version: u8) -> Vec<String> {
    let main = format!("class Main {{\n{members}\n}}\n");
    let generated = compile_sources(&[("Main.as", &main)], version);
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
        let mut machine = vm::Vm::default();
        for block in &generated.classes {
            machine.run_block(&block.actions).expect("class block runs");
        }
        machine.run_block(generated.main.as_ref().expect("a main call")).expect("main runs");
        assert_eq!(machine.traces, ["thing", "local"], "SWF {version}");
        let lines = super::super_accessors::body_of(&generated, super::super_accessors::block_index(&generated, "Main"), "main");
        let global = lines.iter().position(|l| l == "push '_global'").unwrap_or_else(|| panic!("{lines:#?}"));
        assert_eq!(lines[global + 1..global + 4], ["GetVariable", "push 'pkg'", "GetMember"], "SWF {version}: {lines:#?}");
    }
}
