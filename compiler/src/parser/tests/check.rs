//! Tests of MTASC's check of statements.

use super::*;

#[test]
fn throw_is_a_call_on_the_leftmost_operand() {
    assert_eq!(stmts_of("throw e;"), ["throw e"]);
    assert_eq!(stmts_of("throw a ? b : c;"), ["throw (a ? b : c)"]);
    // `throw "a" + b` is `(throw "a") + b`: not a statement MTASC takes.
    assert_eq!(body_error("throw \"a\" + b;"), "A.as:3: characters 0-13 : parse error Invalid Expression");
}

#[test]
fn statements_must_do_something() {
    assert_eq!(body_error("new C();"), "A.as:3: characters 0-7 : parse error Invalid Expression");
    assert_eq!(body_error("x;"), "A.as:3: character 0-1 : parse error Invalid Expression".replace("character 0-1", "characters 0-1"));
    assert_eq!(body_error("a.b;"), "A.as:3: characters 0-3 : parse error Invalid Expression");
    assert_eq!(body_error("a == b;"), "A.as:3: characters 0-6 : parse error Invalid Expression");
    assert_eq!(body_error("(a + 1);"), "A.as:3: characters 1-6 : parse error Invalid Expression");
    assert_eq!(body_error("!f();"), "A.as:3: characters 0-4 : parse error Invalid Expression");
    assert_eq!(body_error("if (a) { [1]; }"), "A.as:3: characters 9-12 : parse error Invalid Expression");
    assert_eq!(body_error("for (i; i < 2; i++) {}"), "A.as:3: characters 5-6 : parse error Invalid Expression");
    assert_eq!(body_error("function () {};"), "A.as:3: characters 0-14 : parse error Invalid Expression");
    assert_eq!(
        stmts_of("f(); a = 1; a++; --a; c ? d() : e(); typeof a; delete o.k; a instanceof B; (f());"),
        ["f()", "(a = 1)", "(IncrementPost a)", "(DecrementPre a)", "(c ? d() : e())", "(TypeOf a)", "(Delete o.k)", "(a instanceof B)", "<f()>"]
    );
    // Function expressions' bodies are not looked into.
    assert_eq!(stmts_of("f = function () { x; };"), ["(f = function/0)"]);
}
