//! The parser's tests, a file for each part of the parser, and here the helpers they share
//! and the tests of token access: positions, the lexer's errors, nesting.

mod check;
mod decl;
mod expr;
mod frame;
mod stmt;

use super::*;
use crate::error::{PosStyle, SourceFile, SourceMap};

fn parse(text: &str) -> Module {
    match parse_module(FileId(0), text) {
        Ok(m) => m,
        Err(d) => panic!("{}", render_error(text, &d)),
    }
}

fn render_error(text: &str, d: &Diagnostic) -> String {
    let mut map = SourceMap::default();
    map.add(SourceFile::new("A.as", text.to_string()));
    map.render(d, PosStyle::Java)
}

fn error_line(text: &str) -> String {
    let d = parse_module(FileId(0), text).expect_err("should not parse");
    render_error(text, &d)
}

/// A compact, unambiguous rendering of an expression tree, to compare shapes.
fn show(e: &Expr) -> String {
    use ExprKind::*;
    match &e.kind {
        Int(i) => i.to_string(),
        Float(f) => format!("{f:?}"),
        String(s) => format!("{s:?}"),
        Bool(b) => b.to_string(),
        Null => "null".into(),
        Undefined => "undefined".into(),
        This => "this".into(),
        Super => "super".into(),
        Ident(n) => n.clone(),
        Field(o, f) => format!("{}.{f}", show(o)),
        Index(o, i) => format!("{}[{}]", show(o), show(i)),
        Call(f, args) => format!("{}({})", show(f), list(args)),
        New(c, args) => format!("new[{}]({})", show(c), list(args)),
        Unary(op, x) => format!("({op:?} {})", show(x)),
        Update { op, prefix, target } => format!("({op:?}{} {})", if *prefix { "Pre" } else { "Post" }, show(target)),
        Binary(op, a, b) => format!("({} {} {})", show(a), crate::lexer::binop_str(*op), show(b)),
        Assign { op, target, value } => {
            let op = op.map_or("", crate::lexer::binop_str);
            format!("({} {op}= {})", show(target), show(value))
        }
        Conditional(c, a, b) => format!("({} ? {} : {})", show(c), show(a), show(b)),
        Array(items) => format!("[{}]", list(items)),
        Object(fields) => {
            let parts: Vec<std::string::String> = fields.iter().map(|(k, v)| format!("{k}: {}", show(v))).collect();
            format!("{{{}}}", parts.join(", "))
        }
        Function(f) => format!("function/{}", f.params.len()),
        Paren(x) => format!("<{}>", show(x)),
        Sequence(items) => format!("seq({})", list(items)),
    }
}

fn list(items: &[Expr]) -> std::string::String {
    items.iter().map(show).collect::<Vec<_>>().join(", ")
}

/// The statements of `function f() { <body> }` in a class.
fn body_of(body: &str) -> Vec<Stmt> {
    let m = parse(&format!("class A {{ function f() {{ {body} }} }}"));
    match m.class.members.into_iter().next() {
        Some(Member::Function(f)) => f.func.body.expect("has a body").stmts,
        other => panic!("expected a method, got {other:?}"),
    }
}

/// The tree of an expression, read as a `var`'s initialiser (MTASC refuses most
/// expressions as statements).
fn expr_of(src: &str) -> std::string::String {
    let stmts = body_of(&format!("var v = {src}"));
    assert_eq!(stmts.len(), 1, "one statement expected in {src:?}");
    match &stmts[0].kind {
        StmtKind::Var(decls) if decls.len() == 1 => show(decls[0].init.as_ref().expect("an initialiser")),
        other => panic!("expected one var, got {other:?}"),
    }
}

const CH14_07: &str = r#"
class Ch14_07 extends MovieClip
{
    var segLength:Number = 60;
    var numSegments:Number = 2;
    var seg0:MovieClip;

    function onEnterFrame():Void
    {
        var target = reach(seg0, _xmouse, _ymouse);
        for(var i:Number = 1;i<numSegments;i++)
        {
            target = reach(this["seg" + i], target.tx, target.ty);
        }
        for(i = numSegments-1;i>=1;i--)
        {
            position(this["seg" + i], this["seg" + (i-1)]);
        }
    }

    function position(segA:MovieClip, segB:MovieClip):Void
    {
        var angle:Number = segA._rotation * Math.PI / 180;
        segB._x = segA._x + Math.cos(angle) * segLength;
        segB._y = segA._y + Math.sin(angle) * segLength;
    }

    function reach(seg:MovieClip, x:Number, y:Number):Object
    {
        var dx:Number = x - seg._x;
        var dy:Number = y - seg._y;
        var angle:Number = Math.atan2(dy, dx);
        seg._rotation = angle * 180 / Math.PI;

        var tx:Number = x - Math.cos(angle) * segLength;
        var ty:Number = y - Math.sin(angle) * segLength;

        return {tx:tx, ty:ty};
    }

    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_07.prototype;
    }
}
"#;

#[test]
fn unexpected_token_is_named_with_its_position() {
    assert_eq!(error_line("class A {\n  var x = ;\n}\n"), "A.as:2: characters 10-11 : parse error Unexpected ;");
}

#[test]
fn end_of_file_inside_a_block_is_an_unclosed_parenthesis() {
    assert_eq!(
        error_line("class A {\n  function f() {\n    x = 1;\n"),
        "A.as:2: characters 15-16 : parse error Unclosed parenthesis"
    );
}

#[test]
fn the_first_error_is_the_first_token_the_parser_reaches() {
    // The lexer runs only as far as the parser has read: a parse error before an
    // unterminated string or a bad character further down wins.
    assert_eq!(body_error("x = ;\ny = \"abc"), "A.as:3: characters 4-5 : parse error Unexpected ;");
    assert_eq!(body_error("x = );\n@"), "A.as:3: characters 4-5 : parse error Unexpected )");
    assert_eq!(body_error("x = 1 @ 2;\ny = ;"), "A.as:3: character 6 : syntax error Invalid character '@'");
    assert_eq!(error_line("class A {\n} @"), "A.as:2: character 2 : syntax error Invalid character '@'");
    assert_eq!(error_line("class A {\n} }"), "A.as:2: characters 2-3 : parse error Unexpected }");
}

#[test]
fn reserved_words_cannot_be_names() {
    assert_eq!(body_error("var on = 1;"), "A.as:3: characters 4-6 : parse error Unexpected on");
    assert_eq!(body_error("x = a or b;"), "A.as:3: characters 6-8 : parse error Unexpected or");
    assert_eq!(body_error("void(0);"), "A.as:3: characters 0-4 : parse error Unexpected void");
}

/// A one-line summary of a statement tree, to compare shapes.
fn show_stmt(s: &Stmt) -> String {
    use StmtKind::*;
    let stmts = |v: &[Stmt]| v.iter().map(show_stmt).collect::<Vec<_>>().join(" ");
    let decl = |d: &VarDecl| match &d.init {
        Some(e) => format!("{}={}", d.name, show(e)),
        None => d.name.clone(),
    };
    match &s.kind {
        Empty => ";".into(),
        Var(decls) => format!("var({})", decls.iter().map(decl).collect::<Vec<_>>().join(", ")),
        Expr(e) => show(e),
        Block(b) => format!("{{{}}}", stmts(&b.stmts)),
        Function(f) => format!("function {:?}", f.name),
        If { cond, then, otherwise } => match otherwise {
            Some(o) => format!("if {} {} else {}", show(cond), show_stmt(then), show_stmt(o)),
            None => format!("if {} {}", show(cond), show_stmt(then)),
        },
        While { cond, body } => format!("while {} {}", show(cond), show_stmt(body)),
        DoWhile { body, cond } => format!("do {} while {}", show_stmt(body), show(cond)),
        For { init, cond, update, body } => {
            let init = match init {
                Some(ForInit::Var(d)) => format!("var({})", d.iter().map(decl).collect::<Vec<_>>().join(", ")),
                Some(ForInit::Exprs(e)) => list(e),
                None => String::new(),
            };
            let cond = cond.as_ref().map(show).unwrap_or_default();
            format!("for({init}; {cond}; {}) {}", list(update), show_stmt(body))
        }
        ForIn { target, object, body } => {
            let target = match target {
                ForInTarget::Var(d) => format!("var {}", decl(d)),
                ForInTarget::Expr(e) => show(e),
            };
            format!("for({target} in {}) {}", show(object), show_stmt(body))
        }
        Switch { subject, cases } => {
            let cases: Vec<String> = cases
                .iter()
                .map(|c| match &c.test {
                    Some(t) => format!("case {}: {}", show(t), stmts(&c.body)),
                    None => format!("default: {}", stmts(&c.body)),
                })
                .collect();
            format!("switch {} [{}]", show(subject), cases.join(" | "))
        }
        Break => "break".into(),
        Continue => "continue".into(),
        Return(v) => format!("return {}", v.as_ref().map(show).unwrap_or_default()).trim_end().to_string(),
        Throw(e) => format!("throw {}", show(e)),
        Try { body, catches, finally } => {
            let mut out = format!("try {{{}}}", stmts(&body.stmts));
            for c in catches {
                let ty = c.ty.as_ref().map(|t| format!(":{}", t.path.dotted())).unwrap_or_default();
                out += &format!(" catch({}{ty}) {{{}}}", c.name, stmts(&c.body.stmts));
            }
            if let Some(f) = finally {
                out += &format!(" finally {{{}}}", stmts(&f.stmts));
            }
            out
        }
        With { object, body } => format!("with {} {}", show(object), show_stmt(body)),
    }
}

fn stmts_of(body: &str) -> Vec<String> {
    body_of(body).iter().map(show_stmt).collect()
}

fn member_error(members: &str) -> String {
    error_line(&format!("class A {{\n{members}\n}}"))
}

fn body_error(body: &str) -> String {
    error_line(&format!("class A {{\nfunction f() {{\n{body}\n}}\n}}"))
}

#[test]
fn unexpected_tokens_print_as_mtasc_spells_them() {
    assert_eq!(member_error("\"x\""), "A.as:2: characters 0-3 : parse error Unexpected \"x\"");
    assert_eq!(member_error("'a\tb'"), "A.as:2: characters 0-5 : parse error Unexpected \"a\\tb\"");
    assert_eq!(member_error("1.5"), "A.as:2: characters 0-3 : parse error Unexpected 1.5");
    assert_eq!(member_error("0x1F"), "A.as:2: characters 0-4 : parse error Unexpected 0x1F");
    assert_eq!(member_error("static static var x;"), "A.as:2: characters 7-13 : parse error Unexpected static");
    assert_eq!(member_error("public private var x;"), "A.as:2: characters 7-14 : parse error Unexpected private");
    assert_eq!(member_error("x = 1;"), "A.as:2: characters 0-1 : parse error Unexpected x");
    assert_eq!(member_error("var x:Number = >>>= 1;"), "A.as:2: characters 15-19 : parse error Unexpected >>>=");
}

#[test]
fn syntax_errors_come_from_the_lexer() {
    assert_eq!(body_error("x = 'abc"), "A.as:3: character 4 : syntax error Unterminated string");
    assert_eq!(body_error("/* x"), "A.as:3: character 0 : syntax error Unclosed comment");
    assert_eq!(body_error("x = a @ b;"), "A.as:3: character 6 : syntax error Invalid character '@'");
}

#[test]
fn deep_nesting_is_refused_without_overflowing() {
    let open = "(".repeat(5000);
    let close = ")".repeat(5000);
    let line = body_error(&format!("x = {open}1{close};"));
    assert!(line.ends_with("parse error Expression too deeply nested"), "{line}");
    let unary = "!".repeat(5000);
    let line = body_error(&format!("x = {unary}a;"));
    assert!(line.ends_with("parse error Expression too deeply nested"), "{line}");
    let blocks = "{".repeat(5000);
    let line = body_error(&blocks);
    assert!(line.ends_with("parse error Expression too deeply nested"), "{line}");
}

#[test]
fn moderate_nesting_is_fine() {
    let open = "(".repeat(60);
    let close = ")".repeat(60);
    assert_eq!(stmts_of(&format!("x = {open}1{close};")).len(), 1);
    assert_eq!(stmts_of(&format!("{}{}", "{".repeat(200), "}".repeat(200))).len(), 1);
    // Long operator chains are not nesting: they parse in a loop, at any length.
    let chain = vec!["a"; 3000].join(" || ");
    assert_eq!(body_of(&format!("x = {chain};")).len(), 1);
    let sum = vec!["a"; 3000].join(" + ");
    assert_eq!(body_of(&format!("x = {sum};")).len(), 1);
}
