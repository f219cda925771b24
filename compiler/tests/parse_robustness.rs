//! The parser on large and on broken input: fast on big files, and never anything but
//! a tree or a diagnostic on any prefix or mutation of a valid file.

mod common;
use common::Rng;
use std::time::Instant;

use as2c::ast::{Member, Module};
use as2c::error::{Diagnostic, FileId, Phase};
use as2c::parser::parse_module;

/// One file using every construct the grammar has.
const EVERYTHING: &str = r#"
import flash.geom.Point;
import mx.utils.*;
[Event("change")]
dynamic class demo.Everything extends MovieClip implements Runnable, Named
{
    static private var count:Number = 0x1F;
    private static var names:Array = ["a", 'b\n', "\x41\u00e9"];
    public var point:flash.geom.Point;
    var a = 1, b:String, c = {x: 1.5, y: .5e1};

    function Everything() { super(); count++; }

    public function get size():Number { return _width * 2; }
    public function set size(v:Number):Void { _width = v / 2; }

    function run(list:Array, n:Number):Object
    {
        var total:Number = 0, i;
        for (i = 0; i < n; i++) { total += list[i] >>> 1; }
        for (var k in list) { if (typeof list[k] == "number") continue; else break; }
        for (k in this) ;
        while (total > 10 && !(total % 3 == 0)) total -= 1
        do { total <<= 1; } while (total < 1000 || total === undefined);
        switch (total & 7) {
            case 0: trace("zero");
            case 1:
            case 2: total ^= 3; break;
            default: total |= ~total;
        }
        try { throw new Error("x"); }
        catch (e:Error) { trace(e.message); }
        catch (other) { }
        finally { delete c.x; }
        with (point) { x = y = -1; }
        var f:Function = function (p:Number):Number { return p * p; };
        var g = n > 0 ? f(n) : (n < 0 ? -n : null);
        var same = this instanceof MovieClip and true;
        return {total: total, g: g, same: same, arr: [1, [2, [3]]], neg: -total--};
    }

    #include "ComponentVersion.as"
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = demo.Everything.prototype;
        mc.onEnterFrame = function () { this._rotation += 5; };
    }
}
"#;

fn assert_diagnostic_not_crash(d: &Diagnostic, input: &str) {
    // A file with no class in it parses; MTASC's typer reports it, at its first character.
    let no_class = d.phase == Phase::Type && d.message == "Missing class definition";
    assert!(
        (matches!(d.phase, Phase::Syntax | Phase::Parse) || no_class) && d.pos.is_some(),
        "bad diagnostic {d:?} for input {input:?}"
    );
}

fn parse_or_diagnose(text: &str) -> Option<Module> {
    match parse_module(FileId(0), text) {
        Ok(m) => Some(m),
        Err(d) => {
            assert_diagnostic_not_crash(&d, text);
            None
        }
    }
}

#[test]
fn the_sample_parses_whole() {
    let m = parse_module(FileId(0), EVERYTHING).expect("the sample is valid");
    assert_eq!(m.imports.len(), 2);
    assert_eq!(m.class.members.len(), 11);
    assert!(matches!(&m.class.members[9], Member::Function(f) if f.name == "run"));
}

#[test]
fn every_prefix_gives_a_tree_or_a_diagnostic() {
    let mut parsed_ok = 0;
    for end in 0..=EVERYTHING.len() {
        if !EVERYTHING.is_char_boundary(end) {
            continue;
        }
        if parse_or_diagnose(&EVERYTHING[..end]).is_some() {
            parsed_ok += 1;
        }
    }
    // Only the prefixes ending after the class's closing brace are complete files.
    let after_close = EVERYTHING.len() - EVERYTHING.rfind('}').expect("has a brace");
    assert_eq!(parsed_ok, after_close);
}


const FRAGMENTS: &[&str] = &[
    "(", ")", "{", "}", "[", "]", ";", ",", ".", ":", "?", "=", "+", "-", "++", ">>>=", "!", "~", "'", "\"",
    "/*", "*/", "//", "\n", "#", "@", "é", "var", "function", "class", "if", "else", "for", "in", "new",
    "switch", "case", "default", "try", "catch", "typeof", "delete", "throw", "x", "0x", "1.5e", "1", " ",
];

fn mutate(rng: &mut Rng, text: &str) -> String {
    common::mutate(rng, text, FRAGMENTS, 4)
}

#[test]
fn random_mutations_give_a_tree_or_a_diagnostic() {
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    for _ in 0..3000 {
        let text = mutate(&mut rng, EVERYTHING);
        parse_or_diagnose(&text);
    }
}

#[test]
fn random_token_soup_gives_a_tree_or_a_diagnostic() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..2000 {
        let mut text = String::from("class A { function f() { ");
        for _ in 0..rng.below(40) {
            text.push_str(FRAGMENTS[rng.below(FRAGMENTS.len())]);
            text.push(' ');
        }
        parse_or_diagnose(&text);
    }
}

/// The body of one generated method, using the chapter's kind of code.
fn method(i: usize) -> String {
    format!(
        r#"
    function reach{i}(seg:MovieClip, x:Number, y:Number):Object
    {{
        var dx:Number = x - seg._x;
        var dy:Number = y - seg._y;
        var angle:Number = Math.atan2(dy, dx);
        seg._rotation = angle * 180 / Math.PI;
        for (var j:Number = 1; j < numSegments; j++) {{
            target = reach(this["seg" + j], target.tx, target.ty);
        }}
        if (dx > 0 && dy < 0 || !visible) {{ trace("q" + {i}); }} else {{ dx = -dx; }}
        var tx:Number = x - Math.cos(angle) * segLength;
        var ty:Number = y - Math.sin(angle) * segLength;
        return {{tx:tx, ty:ty}};
    }}
"#
    )
}

#[test]
fn a_large_file_parses_quickly() {
    let mut text = String::from("class Big extends MovieClip {\n  var segLength:Number = 60;\n");
    for i in 0..3000 {
        text.push_str(&method(i));
    }
    text.push_str("}\n");
    let started = Instant::now();
    let m = parse_module(FileId(0), &text).expect("generated code is valid");
    let elapsed = started.elapsed();
    assert_eq!(m.class.members.len(), 3001);
    eprintln!("parsed {} KB in {:?}", text.len() / 1024, elapsed);
    // About 1.8 MB, 3 000 methods, 36 000 statements: even an unoptimised build must stay well under this.
    assert!(elapsed.as_secs_f64() < 5.0, "took {elapsed:?}");
}
