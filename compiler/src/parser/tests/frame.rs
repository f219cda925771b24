//! Frame code (`parse_frame`): imports and statements to the end of the file, a function
//! statement where a statement starts with `function name`, a class refused.

use super::*;

fn frame(text: &str) -> FrameCode {
    match parse_frame(FileId(0), text).0 {
        Ok(code) => code,
        Err(d) => panic!("{}", render_error(text, &d)),
    }
}

fn frame_error(text: &str) -> String {
    render_error(text, &parse_frame(FileId(0), text).0.expect_err("should not parse"))
}

/// Each statement's kind, and a function statement's name.
fn kinds(stmts: &[Stmt]) -> Vec<String> {
    stmts
        .iter()
        .map(|s| match &s.kind {
            StmtKind::Function(f) => format!("function {}", f.name.as_deref().unwrap_or("?")),
            StmtKind::Var(_) => "var".into(),
            StmtKind::Expr(_) => "expr".into(),
            StmtKind::Block(_) => "block".into(),
            other => format!("{other:?}").split([' ', '(', '{']).next().unwrap_or("").to_string(),
        })
        .collect()
}

#[test]
fn statements_and_imports_in_any_order() {
    let code = frame("import a.B;\ntrace(1);\nimport c.*;\nvar x = 2;\n;\n");
    assert_eq!(code.imports.len(), 2);
    assert_eq!(kinds(&code.stmts), ["expr", "var"]);
}

#[test]
fn function_name_starting_a_statement_is_a_function_statement() {
    let code = frame("go();\nfunction go():Void { function inner() {} }\nvar f = function () {};\n");
    assert_eq!(kinds(&code.stmts), ["expr", "function go", "var"]);
    let StmtKind::Function(go) = &code.stmts[1].kind else { unreachable!() };
    assert_eq!(kinds(&go.body.as_ref().unwrap().stmts), ["function inner"]);
    assert_eq!(code.stmts[1].pos, go.pos, "the statement spans the function");
}

#[test]
fn class_code_keeps_mtascs_grammar() {
    assert_eq!(
        error_line("class A { function f() { function g() {} } }"),
        "A.as:1: characters 34-35 : parse error Unexpected g"
    );
}

#[test]
fn mistakes_are_refused_in_mtascs_format() {
    assert_eq!(
        frame_error("trace(1);\nclass A {}\n"),
        "A.as:2: characters 0-5 : parse error Classes may only be defined in external ActionScript 2.0 class scripts"
    );
    assert_eq!(
        frame_error("intrinsic class A {}\n"),
        "A.as:1: characters 0-9 : parse error Classes may only be defined in external ActionScript 2.0 class scripts"
    );
    assert_eq!(frame_error("function () {};\n"), "A.as:1: characters 0-14 : parse error Invalid Expression");
    assert_eq!(frame_error("x;\n"), "A.as:1: characters 0-1 : parse error Invalid Expression");
    assert_eq!(frame_error("var x = ;\n"), "A.as:1: characters 8-9 : parse error Unexpected ;");
}
