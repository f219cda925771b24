//! MTASC 1.14's output, recorded: its first error lines for a fixed set of broken programs, got by running a
//! native MTASC 1.14 (`mtasc -header 10:10:10 -main -version 8 -cp . -swf m.swf Main.as`,
//! in the program's directory) and asserted against as2c with the same command line: an
//! independent reference for MTASC's parse, order of errors and ranges.

use std::fs;
use std::process::Command;

/// (name, Main.as, extra flags, MTASC 1.14's first line on stderr that is not a warning;
/// it exits 1 on each).
const RECORDED: &[(&str, &str, &[&str], &str)] = &[
    ("new_then_field", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar v = new Main().x;\n\t}\n}\n", &[], "./Main.as:3: characters 14-18 : type error Cannot call non-function object #Main"),
    ("unknown_escape", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\ttrace(\"C:\\temp\\q\");\n\t\ttrace(\"x\\w\");\n\t}\n}\n", &[], "./Main.as:3: characters 8-19 : syntax error Invalid character 'q'"),
    ("parse_error_before_bad_string", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tx = ;\n\t\tvar s = \"abc\n", &[], "./Main.as:3: characters 6-7 : parse error Unexpected ;"),
    ("new_as_statement", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tnew Object();\n\t}\n}\n", &[], "./Main.as:3: characters 2-14 : parse error Invalid Expression"),
    ("include_in_function", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n#include \"x.as\"\n\t\ttrace(1);\n\t}\n}\n", &[], "(unknown) : parse error Invalid Expression"),
    ("throw_plus", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar b = 1;\n\t\tthrow \"a\" + b;\n\t}\n}\n", &[], "./Main.as:4: characters 2-15 : parse error Invalid Expression"),
    ("reserved_on", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar on = 1;\n\t}\n}\n", &[], "./Main.as:3: characters 6-8 : parse error Unexpected on"),
    ("two_classes", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t}\n}\nclass Other {\n}\n", &[], "./Main.as:5: lines 5-6 : type error Cannot declare several classes in same file"),
    ("forin_two_vars", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar o = {};\n\t\tfor (var a, b in o) {}\n\t}\n}\n", &[], "./Main.as:4: characters 2-21 : type error Invalid forin parameter"),
    ("implements_a_class", "class Main implements MovieClip {\n\tstatic function main(mc:MovieClip):Void {\n\t}\n}\n", &[], "./Main.as:1: lines 1-4 : type error Cannot implements a class"),
    ("class_not_found", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar s:Segment = null;\n\t}\n}\n", &[], "./Main.as:3: characters 2-7 : type error class not found : Segment"),
    ("strict_mode", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar a = 1;\n\t}\n}\n", &["-strict"], "./Main.as:3: characters 2-7 : type error Type required in strict mode"),
    ("local_redefinition", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar a:Number = 1;\n\t\tvar a:String = \"x\";\n\t}\n}\n", &[], "./Main.as:4: characters 2-7 : type error Local variable redefinition : a"),
    ("timeline_function_outside_movieclip", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tgotoAndPlay(2);\n\t}\n}\n", &[], "./Main.as:3: characters 2-13 : type error Unknown variable gotoAndPlay"),
    ("unload_movie_num_unknown", "class Main {\n\tfunction f():Void {\n\t\tunloadMovieNum(0);\n\t}\n\tstatic function main(mc:MovieClip):Void {\n\t}\n}\n", &[], "./Main.as:3: characters 2-16 : type error Unknown variable unloadMovieNum"),
    ("lone_cr_ends_a_line", "class Main {\r\tstatic function main(mc:MovieClip):Void {\r\t\tvar a = 1;\r\n\t\tvar s = \"x\ry\";\n\t\t/* c\r\r */ trace(b);\r\t}\r}\r", &[], "./Main.as:8: characters 10-11 : type error Unknown variable b"),
    ("static_in_function_expression", "class Main {\n\tstatic var hits:Number = 0;\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar g = function() { hits++; };\n\t}\n}\n", &[], "./Main.as:4: characters 23-27 : type error Unknown variable hits"),
    ("member_in_function_expression", "class Main {\n\tvar n:Number = 0;\n\tfunction f():Void {\n\t\tvar g = function() { n++; };\n\t}\n\tstatic function main(mc:MovieClip):Void {\n\t}\n}\n", &[], "./Main.as:4: characters 23-24 : type error Unknown variable n"),
    ("object_member_in_function_expression", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar f = function() { return toString(); };\n\t}\n}\n", &[], "./Main.as:3: characters 30-38 : type error Cannot access member variable toString in static function"),
    ("print_bounding_box", "class Main {\n\tstatic function main(mc:MovieClip):Void {\n\t\tprint(mc, \"page\");\n\t}\n}\n", &[], "./Main.as:3: characters 12-18 : type error print parameter should be either bmovie, bframe or bmax"),
    ("byte_order_mark_counts_in_positions", "\u{feff}class Main { static function main(mc:MovieClip):Void { var s:String = 1; } }\n", &[], "./Main.as:1: characters 73-74 : type error Number should be String"),
];

#[test]
fn as2c_prints_the_first_line_mtasc_1_14_printed() {
    let mut failures = Vec::new();
    for (name, source, flags, mtasc) in RECORDED {
        let temp = tempfile::Builder::new().prefix(&format!("as2c-recorded-{name}-")).tempdir().unwrap();
        let dir = temp.path();
        fs::write(dir.join("Main.as"), source).unwrap();
        let mut args = vec!["-header", "10:10:10", "-main", "-version", "8"];
        args.extend(flags.iter());
        args.extend(["-cp", ".", "-out", "a.swf", "Main.as"]);
        let run = Command::new(env!("CARGO_BIN_EXE_as2c")).args(&args).current_dir(dir).output().unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
        let first = stderr.lines().find(|l| !l.contains(" : Warning ")).unwrap_or("").to_string();
        if run.status.code() != Some(1) || first != *mtasc {
            failures.push(format!("{name}: expected (exit 1) {mtasc:?}\n  got (exit {:?}) {first:?}", run.status.code()));
        }
        assert!(!dir.join("a.swf").exists(), "{name}: no SWF on error");
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
