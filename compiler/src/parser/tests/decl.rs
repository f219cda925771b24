//! Tests of the file level and class members.

use super::*;

#[test]
fn book_class_parses() {
    let m = parse(CH14_07);
    let c = &m.class;
    assert_eq!(c.path, TypePath::simple("Ch14_07"));
    assert_eq!(c.extends.len(), 1);
    assert_eq!(c.extends[0].path, TypePath::simple("MovieClip"));
    let names: Vec<&str> = c
        .members
        .iter()
        .map(|m| match m {
            Member::Var(v) => v.name.as_str(),
            Member::Function(f) => f.name.as_str(),
        })
        .collect();
    assert_eq!(names, ["segLength", "numSegments", "seg0", "onEnterFrame", "position", "reach", "main"]);
    let Member::Var(seg_length) = &c.members[0] else { panic!("var expected") };
    assert_eq!(seg_length.ty.as_ref().map(|t| t.path.name.as_str()), Some("Number"));
    assert!(matches!(seg_length.init.as_ref().map(|e| &e.kind), Some(ExprKind::Int(60))));
    let Member::Function(main) = &c.members[6] else { panic!("function expected") };
    assert!(main.is_static);
    assert_eq!(main.func.params[0].name, "mc");
    assert_eq!(main.func.ret.as_ref().map(|t| t.path.name.as_str()), Some("Void"));
}

#[test]
fn intrinsic_class_has_signatures_only() {
    let m = parse(
        "intrinsic class MovieClip {\n  var _x:Number;\n  public var _y:Number;\n\
         function attachMovie(id:String, name:String, depth:Number, init:Object):MovieClip;\n\
         function getBounds(bounds:Object):Object\n  static function foo():Void;\n}",
    );
    assert!(m.class.is_intrinsic);
    assert_eq!(m.class.members.len(), 5);
    let Member::Function(attach) = &m.class.members[2] else { panic!("function expected") };
    assert_eq!(attach.name, "attachMovie");
    assert!(attach.func.body.is_none());
    let params: Vec<(&str, &str)> = attach
        .func
        .params
        .iter()
        .map(|p| (p.name.as_str(), p.ty.as_ref().map_or("", |t| t.path.name.as_str())))
        .collect();
    assert_eq!(params, [("id", "String"), ("name", "String"), ("depth", "Number"), ("init", "Object")]);
    assert_eq!(attach.func.ret.as_ref().map(|t| t.path.name.as_str()), Some("MovieClip"));
    let Member::Function(foo) = &m.class.members[4] else { panic!("function expected") };
    assert!(foo.is_static);
}

#[test]
fn several_classes_parse_for_the_typer_to_refuse() {
    let m = parse("class A {}\nclass B {\n}\n");
    assert_eq!(m.class.path.name, "A");
    let more: Vec<(String, u32, u32)> = m.more_classes.iter().map(|c| (c.path.name.clone(), c.body_pos.min, c.body_pos.max)).collect();
    assert_eq!(more, [("B".to_string(), 19, 22)]);
}

#[test]
fn var_positions_run_from_var_to_the_last_name() {
    let stmts = body_of("var a:Number = 1, b = 2;");
    let StmtKind::Var(decls) = &stmts[0].kind else { panic!("var expected") };
    let text = "class A { function f() { var a:Number = 1, b = 2; } }";
    let at = text.find("var a").unwrap() as u32;
    assert!(decls.iter().all(|d| (d.pos.min, d.pos.max) == (at, at + 19)), "{decls:?}");
    assert_eq!((stmts[0].pos.min, stmts[0].pos.max), (at, at + 19));
    let m = parse("class A {\n  static var x:Number = 5;\n}");
    let Member::Var(x) = &m.class.members[0] else { panic!("var expected") };
    assert_eq!((x.pos.min, x.pos.max), (19, 24));
}

#[test]
fn include_among_members_is_skipped_with_a_warning() {
    let text = "class A {\n#include \"../core/ComponentVersion.as\"\n#include \"x.as\"\nfunction f() {}\n}";
    let m = parse(text);
    assert_eq!(m.class.members.len(), 1);
    let warnings: Vec<String> = m.warnings.iter().map(|w| render_error(text, w)).collect();
    // MTASC prints it while the file is parsed, before its line ends are known: line 1,
    // offsets from the file's start (its `Tween.as` warning is `characters 494-515`).
    assert_eq!(warnings, ["A.as:1: characters 49-64 : Warning unsupported #include"]);
}

#[test]
fn imports_and_class_header() {
    let m = parse(
        "import a.b.C;\nimport flash.geom.*\n[Meta(x=\"1\")]\n\
         dynamic class p.q.R extends p.Base implements I, J implements K { }",
    );
    assert_eq!(m.imports.len(), 2);
    assert_eq!(m.imports[0].package, ["a", "b"]);
    assert_eq!(m.imports[0].name.as_deref(), Some("C"));
    assert_eq!(m.imports[1].package, ["flash", "geom"]);
    assert_eq!(m.imports[1].name, None);
    let c = &m.class;
    assert!(c.is_dynamic && !c.is_intrinsic && !c.is_interface);
    assert_eq!(c.path.dotted(), "p.q.R");
    assert_eq!(c.extends[0].path.dotted(), "p.Base");
    let implements: Vec<String> = c.implements.iter().map(|t| t.path.dotted()).collect();
    assert_eq!(implements, ["I", "J", "K"]);
}

#[test]
fn class_and_name_positions() {
    let text = "import a.B;\nclass C {\n}\n";
    let m = parse(text);
    assert_eq!((m.imports[0].pos.min, m.imports[0].pos.max), (0, 6));
    assert_eq!((m.class.pos.min, m.class.pos.max), (12, 23));
    assert_eq!((m.class.name_pos.min, m.class.name_pos.max), (18, 19));
}

#[test]
fn interfaces_have_no_bodies_and_may_extend_several() {
    // MTASC takes one name per `extends`, so several interfaces need several keywords.
    let m = parse("interface I extends J extends K { function f(a:Number):Void; function g() }");
    assert!(m.class.is_interface);
    assert_eq!(m.class.extends.len(), 2);
    assert_eq!(m.class.implements.len(), 0);
    assert_eq!(m.class.members.len(), 2);
    assert!(m.class.members.iter().all(|m| matches!(m, Member::Function(f) if f.func.body.is_none())));
}

#[test]
fn member_modifiers_accessors_and_multi_vars() {
    let m = parse(
        "class A {\n  static private var a:Number = 1, b;\n  private static function f() {}\n\
         public function get x():Number { return 1; }\n  function set x(v:Number):Void { }\n\
         function get() {}\n  function set(v) {}\n}",
    );
    let summary: Vec<String> = m
        .class
        .members
        .iter()
        .map(|m| match m {
            Member::Var(v) => format!("var {} static={} {:?}", v.name, v.is_static, v.visibility),
            Member::Function(f) => format!("fn {} {:?} static={} {:?}", f.name, f.kind, f.is_static, f.visibility),
        })
        .collect();
    assert_eq!(
        summary,
        [
            "var a static=true Private",
            "var b static=true Private",
            "fn f Normal static=true Private",
            "fn x Getter static=false Public",
            "fn x Setter static=false Public",
            "fn get Normal static=false Public",
            "fn set Normal static=false Public",
        ]
    );
}

#[test]
fn method_position_runs_to_the_closing_parenthesis() {
    let m = parse("class A {\n  function f(a) { }\n}");
    let Member::Function(f) = &m.class.members[0] else { panic!("function expected") };
    assert_eq!((f.pos.min, f.pos.max), (12, 25));
    assert_eq!((f.func.pos.min, f.func.pos.max), (12, 29));
}

#[test]
fn intrinsic_classes_may_name_methods_with_keywords() {
    let m = parse("intrinsic class TopLevel { private static function typeof(o):String; static function delete(o):Void; }");
    let names: Vec<&str> = m
        .class
        .members
        .iter()
        .filter_map(|m| match m {
            Member::Function(f) => Some(f.name.as_str()),
            _ => None,
        })
        .collect();
    assert_eq!(names, ["typeof", "delete"]);
}

#[test]
fn unexpected_end_of_file() {
    assert_eq!(error_line("class A {\n  var x = 1;\n"), "A.as:3: character 0 : parse error Unexpected <end of file>");
    // A file without a class parses; MTASC's typer then finds nothing in it.
    assert_eq!(error_line(""), "A.as:1: character 0 : type error Missing class definition");
    assert_eq!(error_line("import a.b.C;"), "A.as:1: character 0 : type error Missing class definition");
    assert_eq!(error_line("[Meta(\n"), "A.as:2: character 0 : parse error Unexpected <end of file>");
    assert_eq!(error_line("class A {\nfunction f() {\nif (a"), "A.as:3: character 5 : parse error Unexpected <end of file>");
}

#[test]
fn class_header_errors() {
    assert_eq!(error_line("class {}"), "A.as:1: characters 6-7 : parse error Unexpected {");
    assert_eq!(error_line("class A extends {}"), "A.as:1: characters 16-17 : parse error Unexpected {");
    assert_eq!(error_line("intrinsic interface I {}"), "A.as:1: characters 10-19 : parse error Unexpected interface");
    assert_eq!(error_line("class A {} function"), "A.as:1: characters 11-19 : parse error Unexpected function");
    assert_eq!(error_line("import a.;"), "A.as:1: characters 9-10 : parse error Unexpected ;");
    assert_eq!(error_line("var x;"), "A.as:1: characters 0-3 : parse error Unexpected var");
}

#[test]
fn member_errors() {
    assert_eq!(member_error("function f()\n}"), "A.as:3: characters 0-1 : parse error Unexpected }");
    assert_eq!(member_error("function f(a,) {}"), "A.as:2: characters 13-14 : parse error Unexpected )");
    assert_eq!(member_error("function f(a b) {}"), "A.as:2: characters 13-14 : parse error Unexpected b");
    assert_eq!(member_error("function f():{}"), "A.as:2: characters 13-14 : parse error Unexpected {");
    assert_eq!(member_error("function delete() {}"), "A.as:2: characters 9-15 : parse error Unexpected delete");
    assert_eq!(
        error_line("intrinsic class A {\nfunction f() {}\n}"),
        "A.as:2: characters 13-14 : parse error Unexpected {"
    );
    assert_eq!(
        error_line("interface I {\nfunction f() {}\n}"),
        "A.as:2: characters 13-14 : parse error Unexpected {"
    );
}
