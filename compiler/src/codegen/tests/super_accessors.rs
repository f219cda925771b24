//! `super.x` on a getter/setter of the direct superclass: MTASC calls the superclass's
//! `__get__x`/`__set__x` functions through `super` (so they run on `this`) instead of
//! reading or writing a member of the super object.

use std::borrow::Cow;

use super::*;

const BASE: &str = r#"
class Base {
    var stored:Number;
    var plain:Number;
    function Base() { stored = 1; plain = 7; }
    function get x():Number { trace("Base get"); return stored; }
    function set x(v:Number):Void { trace("Base set " + v); stored = v; }
    function describe():String { return "Base"; }
}
"#;

/// Source text through the parser and typer, then code generation for SWF `version`.
pub(super) fn compile_sources(files: &[(&str, &str)], version: u8) -> Generated {
    let mut cp = crate::classpath::ClassPath::empty();
    cp.add_files("", files.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(8);
    let mut sources = SourceMap::default();
    let typer_options = crate::typer::TyperOptions { version, main: true, ..Default::default() };
    let typed = crate::typer::type_program(&cp, &[path("Main")], &typer_options, &mut sources)
        .unwrap_or_else(|f| panic!("{}", sources.render(&f.error, crate::error::PosStyle::Java)));
    let opts = CodegenOptions { version, ..options() };
    generate(&typed.program, &sources, &opts).expect("generates")
}

/// The body of method `name` of the class whose block is `block`, one action a line.
pub(super) fn body_of(generated: &Generated, block: usize, name: &str) -> Vec<String> {
    let only = Generated { classes: vec![ClassBlock { export_name: String::new(), actions: generated.classes[block].actions.clone() }], main: None };
    method_listing(&only, name)
}

pub(super) fn block_index(generated: &Generated, class: &str) -> usize {
    let export = format!("__Packages.{class}");
    generated.classes.iter().position(|c| c.export_name == export).expect("class generated")
}

/// `Sub extends Base` with the given members, and a `Main` that does nothing.
fn with_sub(sub_members: &str) -> Vec<(&'static str, String)> {
    vec![
        ("Base.as", BASE.to_string()),
        ("Sub.as", format!("class Sub extends Base {{\n{sub_members}\n}}\n")),
        ("Main.as", "class Main { static function main(mc:MovieClip):Void { var s:Sub; } }".to_string()),
    ]
}

fn compile_sub(sub_members: &str, version: u8) -> Vec<Vec<String>> {
    let files = with_sub(sub_members);
    let refs: Vec<(&str, &str)> = files.iter().map(|(p, t)| (*p, t.as_str())).collect();
    let generated = compile_sources(&refs, version);
    let sub = block_index(&generated, "Sub");
    ["read", "write"].iter().filter_map(|m| std::panic::catch_unwind(|| body_of(&generated, sub, m)).ok()).collect()
}

#[test]
fn reading_super_getter_calls_its_get_function_on_super() {
    let bodies = compile_sub("function read():Number { return super.x; }", 8);
    // this is not used: super is preloaded into r1.
    assert_eq!(bodies[0][1..], ["push 0, r1, '__get__x'", "CallMethod", "Return"]);
}

#[test]
fn writing_super_setter_calls_its_set_function_with_the_value() {
    let bodies = compile_sub("function write(v:Number):Void { super.x = v; }", 8);
    // super in r1, v in r2; the setter's result is dropped.
    assert_eq!(bodies[0][1..], ["push r2, 1, r1, '__set__x'", "CallMethod", "Pop"]);
}

#[test]
fn compound_and_increment_read_through_the_getter_and_write_through_the_setter() {
    let bodies = compile_sub("function write():Void { super.x += 5; super.x++; }", 8);
    let expected = [
        // super.x += 5
        "push 0, r1, '__get__x'", "CallMethod", "push 5", "Add2", "push 1, r1, '__set__x'", "CallMethod", "Pop",
        // super.x++ (value unused)
        "push 0, r1, '__get__x'", "CallMethod", "Increment", "push 1, r1, '__set__x'", "CallMethod", "Pop",
    ];
    assert_eq!(bodies[0][1..], expected);
}

#[test]
fn super_method_calls_and_plain_fields_stay_member_accesses() {
    let bodies = compile_sub("function read():String { return super.describe() + super.plain; }", 8);
    assert_eq!(bodies[0][1..], ["push 0, r1, 'describe'", "CallMethod", "push r1, 'plain'", "GetMember", "Add2", "Return"]);
}

#[test]
fn only_the_direct_superclass_accessors_count_as_mtasc_does() {
    let files = [
        ("Base.as", BASE),
        ("Mid.as", "class Mid extends Base { }"),
        ("Leaf.as", "class Leaf extends Mid { function read():Number { return super.x; } }"),
        ("Main.as", "class Main { static function main(mc:MovieClip):Void { var l:Leaf; } }"),
    ];
    let generated = compile_sources(&files, 8);
    let leaf = block_index(&generated, "Leaf");
    assert_eq!(body_of(&generated, leaf, "read")[1..], ["push r1, 'x'", "GetMember", "Return"]);
}

#[test]
fn swf6_calls_the_accessor_functions_of_the_superclass_prototype_on_this() {
    let bodies = compile_sub("function read():Number { return super.x; }\nfunction write(v:Number):Void { super.x = v; }", 6);
    let read = [
        "push 'this'", "GetVariable", "push 1, 'Sub'", "GetVariable", "push 'prototype'", "GetMember", "push '__proto__'", "GetMember",
        "push '__get__x'", "GetMember", "push 'call'", "CallMethod", "Return",
    ];
    assert_eq!(bodies[0][1..], read);
    let write = [
        "push 'v'", "GetVariable", "push 'this'", "GetVariable", "push 2, 'Sub'", "GetVariable", "push 'prototype'", "GetMember",
        "push '__proto__'", "GetMember", "push '__set__x'", "GetMember", "push 'call'", "CallMethod", "Pop",
    ];
    assert_eq!(bodies[1][1..], write);
}

const SUB_RUN: &str = r#"
class Sub extends Base {
    function Sub() { super(); }
    function get x():Number { trace("Sub get"); return super.x * 10; }
    function set x(v:Number):Void { trace("Sub set " + v); super.x = v + 1; }
    function describe():String { return "Sub of " + super.describe(); }
}
"#;

const MAIN_RUN: &str = r#"
class Main {
    static function main(mc:MovieClip):Void {
        var s:Sub = new Sub();
        trace(s.x);
        s.x = 4;
        trace(s.stored);
        trace(s.describe());
    }
}
"#;

#[test]
fn overriding_accessors_reach_the_superclass_ones_when_run() {
    for version in [8, 6] {
        let generated = compile_sources(&[("Base.as", BASE), ("Sub.as", SUB_RUN), ("Main.as", MAIN_RUN)], version);
        let mut machine = vm::Vm::default();
        for block in &generated.classes {
            machine.run_block(&block.actions).expect("class block runs");
        }
        machine.run_block(generated.main.as_ref().unwrap()).expect("main runs");
        let expected = [
            "Sub get", "Base get", "10",
            // Each setter ends with `return this.__get__x()`, and on `this` that is Sub's getter:
            // once after Base's setter, once after Sub's.
            "Sub set 4", "Base set 5", "Sub get", "Base get", "Sub get", "Base get",
            "5", "Sub of Base",
        ];
        assert_eq!(machine.traces, expected, "SWF {version}");
    }
}
