//! Tests of statements.

use super::*;

#[test]
fn book_reach_body_has_the_right_shape() {
    let m = parse(CH14_07);
    let Member::Function(reach) = &m.class.members[5] else { panic!("function expected") };
    let stmts = &reach.func.body.as_ref().expect("body").stmts;
    assert_eq!(stmts.len(), 7);
    let StmtKind::Var(decls) = &stmts[0].kind else { panic!("var expected") };
    assert_eq!(decls[0].name, "dx");
    assert_eq!(show(decls[0].init.as_ref().expect("init")), "(x - seg._x)");
    let StmtKind::Expr(rotation) = &stmts[3].kind else { panic!("expression expected") };
    assert_eq!(show(rotation), "(seg._rotation = ((angle * 180) / Math.PI))");
    let StmtKind::Var(tx) = &stmts[4].kind else { panic!("var expected") };
    assert_eq!(show(tx[0].init.as_ref().expect("init")), "(x - (Math.cos(angle) * segLength))");
    let StmtKind::Return(Some(value)) = &stmts[6].kind else { panic!("return expected") };
    assert_eq!(show(value), "{tx: tx, ty: ty}");
}

#[test]
fn book_loops_have_the_right_shape() {
    let m = parse(CH14_07);
    let Member::Function(on_enter) = &m.class.members[3] else { panic!("function expected") };
    let stmts = &on_enter.func.body.as_ref().expect("body").stmts;
    let StmtKind::For { init: Some(ForInit::Var(decls)), cond: Some(cond), update, body } = &stmts[1].kind else {
        panic!("for expected, got {:?}", stmts[1].kind)
    };
    assert_eq!(decls[0].name, "i");
    assert_eq!(show(cond), "(i < numSegments)");
    assert_eq!(list(update), "(IncrementPost i)");
    let StmtKind::Block(block) = &body.kind else { panic!("block expected") };
    let StmtKind::Expr(call) = &block.stmts[0].kind else { panic!("expression expected") };
    assert_eq!(show(call), "(target = reach(this[(\"seg\" + i)], target.tx, target.ty))");
    let StmtKind::For { init: Some(ForInit::Exprs(init)), update, .. } = &stmts[2].kind else { panic!("for expected") };
    assert_eq!(list(init), "(i = (numSegments - 1))");
    assert_eq!(list(update), "(DecrementPost i)");
}

#[test]
fn semicolons_are_optional_between_statements() {
    assert_eq!(stmts_of("a = 1 b = 2;; c()"), ["(a = 1)", "(b = 2)", "c()"]);
    assert_eq!(stmts_of("var a = 1, b:String, c; return"), ["var(a=1, b, c)", "return"]);
    assert_eq!(stmts_of("return a + 1;"), ["return (a + 1)"]);
    assert_eq!(stmts_of("{ a(); { b(); } } ;"), ["{a() {b()}}"]);
}

#[test]
fn if_while_and_do() {
    assert_eq!(stmts_of("if (a) b = 1; else c = 2;"), ["if <a> (b = 1) else (c = 2)"]);
    assert_eq!(stmts_of("if (a) ; else { b(); }"), ["if <a> ; else {b()}"]);
    assert_eq!(stmts_of("if (a) if (b) c(); else d();"), ["if <a> if <b> c() else d()"]);
    assert_eq!(stmts_of("if (a) { b(); } c();"), ["if <a> {b()}", "c()"]);
    assert_eq!(stmts_of("while (i < 3) i++;"), ["while <(i < 3)> (IncrementPost i)"]);
    assert_eq!(stmts_of("do { i++; } while (i < 3);"), ["do {(IncrementPost i)} while <(i < 3)>"]);
    assert_eq!(stmts_of("break; continue;"), ["break", "continue"]);
}

#[test]
fn for_loops() {
    assert_eq!(stmts_of("for (;;) break;"), ["for(; ; ) break"]);
    assert_eq!(
        stmts_of("for (i = 0, j = 9; i < j; i++, j--) {}"),
        ["for((i = 0), (j = 9); (i < j); (IncrementPost i), (DecrementPost j)) {}"]
    );
    assert_eq!(stmts_of("for (; a, b; ) {}"), ["for(; seq(a, b); ) {}"]);
    assert_eq!(stmts_of("for (var i = 0, n = 3; i < n; ) ;"), ["for(var(i=0, n=3); (i < n); ) ;"]);
    assert_eq!(stmts_of("for (var k in o) trace(k);"), ["for(var k in o) trace(k)"]);
    assert_eq!(stmts_of("for (var k:String in o) {}"), ["for(var k in o) {}"]);
    assert_eq!(stmts_of("for (k in o) {}"), ["for(k in o) {}"]);
    assert_eq!(stmts_of("for (o.k in p) {}"), ["for(o.k in p) {}"]);
}

#[test]
fn switch_with_fall_through_and_default() {
    assert_eq!(
        stmts_of("switch (x) { case 1: a(); case 2: b(); break; default: c(); case 3: }"),
        ["switch <x> [case 1: a() | case 2: b() break | default: c() | case 3: ]"]
    );
    assert_eq!(stmts_of("switch (x) { }"), ["switch <x> []"]);
}

#[test]
fn try_catch_finally_throw_and_with() {
    assert_eq!(
        stmts_of("try { a(); } catch (e:Error) { b(); } catch (f) { } finally { c(); }"),
        ["try {a()} catch(e:Error) {b()} catch(f) {} finally {c()}"]
    );
    assert_eq!(stmts_of("try { a(); } finally { }"), ["try {a()} finally {}"]);
    assert_eq!(stmts_of("throw new Error(\"x\");"), ["throw new[Error](\"x\")"]);
    assert_eq!(stmts_of("with (mc) { _x = 1; }"), ["with <mc> {(_x = 1)}"]);
}

#[test]
fn include_in_a_function_is_an_expression_without_position() {
    // MTASC's parse_eval reads it as an empty object at null_pos, refused as a statement.
    assert_eq!(body_error("#include \"x.as\"\n a();"), "(unknown) : parse error Invalid Expression");
}

#[test]
fn statement_errors() {
    assert_eq!(body_error("var class = 1;"), "A.as:3: characters 4-9 : parse error Unexpected class");
    assert_eq!(body_error("function g() {}"), "A.as:3: characters 9-10 : parse error Unexpected g");
    assert_eq!(body_error("do x++; while (a);"), "A.as:3: characters 6-7 : parse error Unexpected ;");
    assert_eq!(body_error("if (a) b(); else ;"), "A.as:3: characters 17-18 : parse error Unexpected ;");
    assert_eq!(body_error("with (o);"), "A.as:3: characters 8-9 : parse error Unexpected ;");
    assert_eq!(body_error("for (a, b in c) {}"), "A.as:3: characters 10-12 : parse error Unexpected in");
    assert_eq!(body_error("{a: 1}"), "A.as:3: characters 2-3 : parse error Unexpected :");
    assert_eq!(body_error("else"), "A.as:3: characters 0-4 : parse error Unexpected else");
    assert_eq!(body_error("switch (x) { case 1: else }"), "A.as:3: characters 21-25 : parse error Unexpected else");
    assert_eq!(body_error("try {} catch e {}"), "A.as:3: characters 13-14 : parse error Unexpected e");
    assert_eq!(body_error("#include x"), "A.as:3: characters 9-10 : parse error Unexpected x");
}

#[test]
fn duplicate_default_names_the_last_extra_default() {
    assert_eq!(
        body_error("switch (x) {\ndefault: a();\ndefault: b();\ndefault: c();\n}"),
        "A.as:6: characters 0-7 : parse error Duplicate default"
    );
}
