//! Tests of expressions.

use super::*;

#[test]
fn node_ids_are_given_as_nodes_are_made() {
    let stmts = body_of("a = b + c;");
    let StmtKind::Expr(assign) = &stmts[0].kind else { panic!("expression expected") };
    let ExprKind::Assign { target, value, .. } = &assign.kind else { panic!("assign expected") };
    let ExprKind::Binary(_, b, c) = &value.kind else { panic!("binary expected") };
    let ids = [target.id, b.id, c.id, value.id, assign.id];
    assert_eq!(ids, [NodeId(0), NodeId(1), NodeId(2), NodeId(3), NodeId(4)]);
}

#[test]
fn numeric_operators_group_left_by_mtasc_priority() {
    assert_eq!(expr_of("a - b - c"), "((a - b) - c)");
    assert_eq!(expr_of("a / b * c"), "((a / b) * c)");
    assert_eq!(expr_of("a * b % c"), "(a * (b % c))");
    assert_eq!(expr_of("a % b * c"), "((a % b) * c)");
    assert_eq!(expr_of("a + b << 2"), "((a + b) << 2)");
    assert_eq!(expr_of("a >> b >>> c"), "((a >> b) >>> c)");
    assert_eq!(expr_of("a | b ^ c & d"), "(((a | b) ^ c) & d)");
    assert_eq!(expr_of("a & b << c"), "(a & (b << c))");
}

#[test]
fn logic_and_comparisons_group_right() {
    assert_eq!(expr_of("a || b && c"), "(a || (b && c))");
    assert_eq!(expr_of("a && b || c"), "((a && b) || c)");
    assert_eq!(expr_of("a || b || c"), "(a || (b || c))");
    assert_eq!(expr_of("a < b == c"), "(a < (b == c))");
    assert_eq!(expr_of("a & b == c"), "((a & b) == c)");
    assert_eq!(expr_of("a == b + c === d"), "(a == ((b + c) === d))");
    assert_eq!(expr_of("a != b && c !== d"), "((a != b) && (c !== d))");
    assert_eq!(expr_of("a <= b || c >= d"), "((a <= b) || (c >= d))");
    assert_eq!(expr_of("a and b"), "(a && b)");
}

#[test]
fn assignments_group_right_and_bind_loosest() {
    assert_eq!(expr_of("a = b = c"), "(a = (b = c))");
    assert_eq!(expr_of("a += b * 2"), "(a += (b * 2))");
    assert_eq!(expr_of("a >>>= 2"), "(a >>>= 2)");
    assert_eq!(expr_of("a <<= b >>= c"), "(a <<= (b >>= c))");
    assert_eq!(expr_of("a -= b"), "(a -= b)");
    assert_eq!(expr_of("a *= b /= c %= d &= e |= f ^= g"), "(a *= (b /= (c %= (d &= (e |= (f ^= g))))))");
}

#[test]
fn conditional_takes_whole_expressions() {
    assert_eq!(expr_of("x + c ? a : b"), "((x + c) ? a : b)");
    assert_eq!(expr_of("x = c ? a : b"), "(x = (c ? a : b))");
    assert_eq!(expr_of("c ? a : b = 1"), "(c ? a : (b = 1))");
    assert_eq!(expr_of("c ? a = 1 : b"), "(c ? (a = 1) : b)");
    assert_eq!(expr_of("a ? b : c ? d : e"), "(a ? b : (c ? d : e))");
    assert_eq!(expr_of("a || b ? c : d"), "((a || b) ? c : d)");
}

#[test]
fn prefix_operators_bind_tightest() {
    assert_eq!(expr_of("-a * b"), "((Neg a) * b)");
    assert_eq!(expr_of("!a == b"), "((Not a) == b)");
    assert_eq!(expr_of("~a & b"), "((BitNot a) & b)");
    assert_eq!(expr_of("- -a"), "(Neg (Neg a))");
    assert_eq!(expr_of("-a.b(c)"), "(Neg a.b(c))");
    assert_eq!(expr_of("!a ? b : c"), "((Not a) ? b : c)");
    assert_eq!(expr_of("typeof a + \"x\""), "((TypeOf a) + \"x\")");
    assert_eq!(expr_of("typeof(a) == \"number\""), "((TypeOf <a>) == \"number\")");
    assert_eq!(expr_of("delete o.k"), "(Delete o.k)");
    assert_eq!(expr_of("delete o[k]"), "(Delete o[k])");
}

#[test]
fn increments_and_decrements() {
    assert_eq!(expr_of("a++ + ++b"), "((IncrementPost a) + (IncrementPre b))");
    assert_eq!(expr_of("--a.b"), "(DecrementPre a.b)");
    assert_eq!(expr_of("a[i]--"), "(DecrementPost a[i])");
    assert_eq!(expr_of("-a++"), "(Neg (IncrementPost a))");
}

#[test]
fn postfix_update_only_follows_names_fields_and_indexes() {
    // As in MTASC, `f()++ x` is a call followed by the statement `++x`.
    let shown: Vec<String> = body_of("f()++ x")
        .iter()
        .map(|s| match &s.kind {
            StmtKind::Expr(e) => show(e),
            other => format!("{other:?}"),
        })
        .collect();
    assert_eq!(shown, ["f()", "(IncrementPre x)"]);
}

#[test]
fn instanceof_binds_to_the_nearest_operands() {
    assert_eq!(expr_of("a instanceof B && c"), "((a instanceof B) && c)");
    assert_eq!(expr_of("a + b instanceof C"), "(a + (b instanceof C))");
    assert_eq!(expr_of("!(a instanceof B)"), "(Not <(a instanceof B)>)");
}

#[test]
fn calls_fields_indexes_and_new() {
    assert_eq!(expr_of("f(a)(b)[c].d"), "f(a)(b)[c].d");
    assert_eq!(expr_of("f()"), "f()");
    assert_eq!(expr_of("new a.b.C(1, 2)"), "new[a.b.C](1, 2)");
    assert_eq!(expr_of("new C"), "new[C]()");
    assert_eq!(expr_of("new this.cls[i](x)"), "new[this.cls[i]](x)");
    assert_eq!(expr_of("x = new Array(3)"), "(x = new[Array](3))");
    assert_eq!(expr_of("f(a;)"), "f(a)");
}

#[test]
fn new_takes_the_whole_expression_after_it() {
    // MTASC: `new C().x` is `new (C().x)`, a call of the class C: its typer refuses it.
    assert_eq!(expr_of("new C().x"), "new[C().x]()");
    assert_eq!(expr_of("new C().f()"), "new[C().f]()");
    assert_eq!(expr_of("new C(1) + 2"), "new[(C(1) + 2)]()");
    assert_eq!(expr_of("a + new C(1)"), "(a + new[C](1))");
}

#[test]
fn typeof_takes_the_conditional_but_not_binary_operators() {
    assert_eq!(expr_of("typeof a == \"number\" ? 1 : 2"), "(TypeOf ((a == \"number\") ? 1 : 2))");
    assert_eq!(expr_of("typeof a == \"number\""), "((TypeOf a) == \"number\")");
    assert_eq!(expr_of("typeof a + b == c"), "(((TypeOf a) + b) == c)");
    assert_eq!(expr_of("x = typeof a"), "(x = (TypeOf a))");
    assert_eq!(expr_of("delete o.k || f"), "((Delete o.k) || f)");
    assert_eq!(expr_of("typeof"), "typeof");
}

#[test]
fn prefix_operators_take_the_leftmost_operand_after_them() {
    assert_eq!(expr_of("!a instanceof B"), "(Not (a instanceof B))");
    assert_eq!(expr_of("-a instanceof B"), "(Neg (a instanceof B))");
    assert_eq!(expr_of("!a = b"), "((Not a) = b)");
    assert_eq!(expr_of("- typeof a + b"), "((Neg (TypeOf a)) + b)");
    assert_eq!(expr_of("++a * b ? c : d"), "(((IncrementPre a) * b) ? c : d)");
}

#[test]
fn bad_escapes_are_kept_for_code_generation() {
    let m = parse("class A {\nfunction f() { s = \"C:\\temp\\q\"; t = 'ok\\n'; }\n}");
    let found: Vec<(u32, u32, char)> = m.bad_escapes.iter().map(|(p, b)| (p.min, p.max, *b as char)).collect();
    assert_eq!(found, [(29, 40, 'q')]);
}

#[test]
fn integer_literals_are_pushed_as_mtasc_reads_them() {
    assert_eq!(expr_of("[0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0x100000000]"), "[2147483647, -2147483648, -1, 4294967296.0]");
    assert_eq!(expr_of("[010, 0777, 2147483647, 2147483648, 99999999999]"), "[10, 777, 2147483647, 2147483648.0, 99999999999.0]");
}

#[test]
fn literals() {
    assert_eq!(expr_of("[true, false, null, undefined, this, super]"), "[true, false, null, undefined, this, super]");
    assert_eq!(expr_of("[0xFF, 2147483647, 2147483648, 0xFFFFFFFF]"), "[255, 2147483647, 2147483648.0, -1]");
    assert_eq!(expr_of("[1.5, .25, 1., 1e3, 2.5E-1, 1.e2]"), "[1.5, 0.25, 1.0, 1000.0, 0.25, 100.0]");
    assert_eq!(expr_of("['a\\tb', \"c\"]"), "[\"a\\tb\", \"c\"]");
    assert_eq!(expr_of("[[], {}, [1, [2]]]"), "[[], {}, [1, [2]]]");
    assert_eq!(expr_of("x = {a: 1, b: {c: [2]}}"), "(x = {a: 1, b: {c: [2]}})");
}

#[test]
fn function_expressions() {
    assert_eq!(expr_of("mc.onPress = function () { trace(1); }"), "(mc.onPress = function/0)");
    let stmts = body_of("f = function (a:Number, b):String { return a; }");
    let StmtKind::Expr(Expr { kind: ExprKind::Assign { value, .. }, .. }) = &stmts[0].kind else { panic!("assign") };
    let ExprKind::Function(func) = &value.kind else { panic!("function expected") };
    assert_eq!(func.params.len(), 2);
    assert_eq!(func.ret.as_ref().map(|t| t.path.name.as_str()), Some("String"));
    assert_eq!(func.body.as_ref().map(|b| b.stmts.len()), Some(1));
}

#[test]
fn parentheses_are_kept() {
    assert_eq!(expr_of("(a + b) * c"), "(<(a + b)> * c)");
    assert_eq!(expr_of("this[\"seg\" + (i - 1)]"), "this[(\"seg\" + <(i - 1)>)]");
}

#[test]
fn expression_ids_are_unique_and_dense() {
    let m = parse(CH14_07);
    struct Ids(Vec<u32>);
    impl<'a> Visitor<'a> for Ids {
        fn expr(&mut self, e: &'a Expr) -> Result<Step, std::convert::Infallible> {
            self.0.push(e.id.0);
            Ok(Step::Into)
        }
    }
    let mut ids = Ids(Vec::new());
    for member in &m.class.members {
        let Ok(()) = match member {
            Member::Var(v) => v.init.iter().try_for_each(|e| walk_expr(&mut ids, e)),
            Member::Function(f) => f.func.body.iter().try_for_each(|b| walk_stmts(&mut ids, &b.stmts)),
        };
    }
    let mut ids = ids.0;
    assert!(ids.len() > 50);
    ids.sort_unstable();
    let expected: Vec<u32> = (0..ids.len() as u32).collect();
    assert_eq!(ids, expected);
}

#[test]
fn expression_errors() {
    assert_eq!(body_error("x = (a, b);"), "A.as:3: characters 6-7 : parse error Unexpected ,");
    assert_eq!(body_error("f(a,);"), "A.as:3: characters 4-5 : parse error Unexpected )");
    assert_eq!(body_error("o.delete();"), "A.as:3: characters 2-8 : parse error Unexpected delete");
    assert_eq!(body_error("x = {a: 1,};"), "A.as:3: characters 10-11 : parse error Unexpected }");
    assert_eq!(body_error("x = {\"a\": 1};"), "A.as:3: characters 5-8 : parse error Unexpected \"a\"");
    assert_eq!(body_error("x = [1,];"), "A.as:3: characters 7-8 : parse error Unexpected ]");
    assert_eq!(body_error("x = +1;"), "A.as:3: characters 4-5 : parse error Unexpected +");
    assert_eq!(body_error("x = a ? b;"), "A.as:3: characters 9-10 : parse error Unexpected ;");
    assert_eq!(body_error("x = a[1;"), "A.as:3: characters 7-8 : parse error Unexpected ;");
    assert_eq!(body_error("x = \"a\" in o;"), "A.as:3: characters 8-10 : parse error Unexpected in");
}
