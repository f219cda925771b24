//! The syntax tree: what the parser makes of one `.as` file, before any type is known.
//!
//! Every expression carries a [`NodeId`], unique within its file, so that later phases can
//! attach what they learn (the typer's bindings) without rebuilding the tree.

use crate::error::Pos;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

/// One source file: its imports and the class or interface it declares.
#[derive(Clone, Debug)]
pub struct Module {
    pub imports: Vec<Import>,
    pub class: ClassDecl,
    /// Further classes in the same file: MTASC parses them and its typer refuses them.
    pub more_classes: Vec<ClassDecl>,
    /// Strings whose escapes MTASC refuses when it generates their code (`"\q"`), in
    /// source order: the string's position and the byte after the backslash.
    pub bad_escapes: Vec<(Pos, u8)>,
    /// The parser's warnings (`unsupported #include`).
    pub warnings: Vec<crate::error::Diagnostic>,
}

/// The actions of one frame of a timeline (`-timeline`): imports and statements, as the
/// Flash 8 IDE took a frame's script. A function statement is [`StmtKind::Function`].
#[derive(Clone, Debug)]
pub struct FrameCode {
    pub imports: Vec<Import>,
    pub stmts: Vec<Stmt>,
    /// The end of the file, empty: where no function starts, so the frame's own scope is
    /// known by it as a function's is by its position.
    pub pos: Pos,
    /// As [`Module::bad_escapes`].
    pub bad_escapes: Vec<(Pos, u8)>,
}

/// `import a.b.C;` or `import a.b.*;`
#[derive(Clone, Debug)]
pub struct Import {
    pub package: Vec<String>,
    /// `None` for `.*`.
    pub name: Option<String>,
    pub pos: Pos,
}

/// A dotted type name: `MovieClip`, `flash.geom.Point`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TypePath {
    pub package: Vec<String>,
    pub name: String,
}

impl TypePath {
    pub fn simple(name: &str) -> TypePath {
        TypePath { package: Vec::new(), name: name.to_string() }
    }
    /// `a.b.C`
    pub fn dotted(&self) -> String {
        let mut s = String::new();
        for p in &self.package {
            s.push_str(p);
            s.push('.');
        }
        s.push_str(&self.name);
        s
    }
}

/// A type annotation as written (`:Number`, `:flash.geom.Point`), with its position.
#[derive(Clone, Debug)]
pub struct TypeRef {
    pub path: TypePath,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub struct ClassDecl {
    pub path: TypePath,
    pub is_interface: bool,
    pub is_intrinsic: bool,
    pub is_dynamic: bool,
    /// Interfaces may extend several interfaces; a class extends at most one.
    pub extends: Vec<TypeRef>,
    pub implements: Vec<TypeRef>,
    pub members: Vec<Member>,
    /// From `class` (or the first modifier) to the closing brace.
    pub pos: Pos,
    /// The class name alone.
    pub name_pos: Pos,
    /// From `{` to `}`: where MTASC reports what is wrong with the class as a whole
    /// (its name, its superclass and interfaces).
    pub body_pos: Pos,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Visibility {
    #[default]
    Public,
    Private,
}

#[derive(Clone, Debug)]
pub enum Member {
    Var(VarMember),
    Function(FunctionMember),
}

/// `[static] [public|private] var name[:Type] [= init];`. Its position is MTASC's:
/// from `var` to the last name the statement declares, initialisers and types left out
/// unless another name follows.
#[derive(Clone, Debug)]
pub struct VarMember {
    pub name: String,
    pub ty: Option<TypeRef>,
    pub init: Option<Expr>,
    pub is_static: bool,
    pub visibility: Visibility,
    pub pos: Pos,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccessorKind {
    Normal,
    /// `function get name()`
    Getter,
    /// `function set name(v)`
    Setter,
}

#[derive(Clone, Debug)]
pub struct FunctionMember {
    pub name: String,
    pub kind: AccessorKind,
    pub is_static: bool,
    pub visibility: Visibility,
    pub func: Function,
    pub pos: Pos,
}

/// A function's signature and body: methods, local function statements and function
/// expressions all share it.
#[derive(Clone, Debug)]
pub struct Function {
    /// Named function expressions and local function statements have a name.
    pub name: Option<String>,
    pub params: Vec<Param>,
    pub ret: Option<TypeRef>,
    /// `None` in interfaces and intrinsic classes.
    pub body: Option<Block>,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub struct Param {
    pub name: String,
    pub ty: Option<TypeRef>,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub struct Block {
    pub stmts: Vec<Stmt>,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub struct Stmt {
    pub kind: StmtKind,
    pub pos: Pos,
}

/// One name of a `var` statement: `var a:Number = 1, b;` has two. Each has the
/// statement's position, MTASC's: from `var` to the last name (`var a:Number = 1, b`).
#[derive(Clone, Debug)]
pub struct VarDecl {
    pub name: String,
    pub ty: Option<TypeRef>,
    pub init: Option<Expr>,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub enum ForInit {
    Var(Vec<VarDecl>),
    Exprs(Vec<Expr>),
}

#[derive(Clone, Debug)]
pub enum ForInTarget {
    /// `for (var k in o)`
    Var(VarDecl),
    /// `for (k in o)`, `for (o.k in p)`
    Expr(Expr),
}

#[derive(Clone, Debug)]
pub struct SwitchCase {
    /// `None` for `default:`.
    pub test: Option<Expr>,
    pub body: Vec<Stmt>,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub struct Catch {
    pub name: String,
    pub ty: Option<TypeRef>,
    pub body: Block,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub enum StmtKind {
    Empty,
    Var(Vec<VarDecl>),
    Expr(Expr),
    Block(Block),
    /// `function name(...) {...}` inside a function body.
    Function(Function),
    If { cond: Expr, then: Box<Stmt>, otherwise: Option<Box<Stmt>> },
    While { cond: Expr, body: Box<Stmt> },
    DoWhile { body: Box<Stmt>, cond: Expr },
    For { init: Option<ForInit>, cond: Option<Expr>, update: Vec<Expr>, body: Box<Stmt> },
    ForIn { target: ForInTarget, object: Expr, body: Box<Stmt> },
    Switch { subject: Expr, cases: Vec<SwitchCase> },
    Break,
    Continue,
    Return(Option<Expr>),
    Throw(Expr),
    Try { body: Block, catches: Vec<Catch>, finally: Option<Block> },
    With { object: Expr, body: Box<Stmt> },
}

#[derive(Clone, Debug)]
pub struct Expr {
    pub id: NodeId,
    pub kind: ExprKind,
    pub pos: Pos,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnaryOp {
    /// `-x`
    Neg,
    /// `+x`
    Plus,
    /// `!x`
    Not,
    /// `~x`
    BitNot,
    /// `typeof x`
    TypeOf,
    /// `delete x`, `delete o.k`, `delete o[k]`
    Delete,
    /// `void x`
    Void,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Shl,
    /// `>>`
    Shr,
    /// `>>>`
    UShr,
    BitAnd,
    BitOr,
    BitXor,
    Eq,
    NotEq,
    StrictEq,
    StrictNotEq,
    Lt,
    LtEq,
    Gt,
    GtEq,
    /// `&&`, with short-circuit value
    And,
    /// `||`, with short-circuit value
    Or,
    InstanceOf,
    In,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UpdateOp {
    Increment,
    Decrement,
}

#[derive(Clone, Debug)]
pub enum ExprKind {
    /// A whole-number literal that fits in 32 bits (`60`, `0xFF`).
    Int(i32),
    /// Any other number literal (`0.5`, `1e10`, `4294967296`).
    Float(f64),
    String(String),
    Bool(bool),
    Null,
    Undefined,
    This,
    Super,
    Ident(String),
    /// `a.b`
    Field(Box<Expr>, String),
    /// `a[b]`
    Index(Box<Expr>, Box<Expr>),
    Call(Box<Expr>, Vec<Expr>),
    New(Box<Expr>, Vec<Expr>),
    Unary(UnaryOp, Box<Expr>),
    Update { op: UpdateOp, prefix: bool, target: Box<Expr> },
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// `target = value`, or `target op= value` when `op` is set.
    Assign { op: Option<BinaryOp>, target: Box<Expr>, value: Box<Expr> },
    Conditional(Box<Expr>, Box<Expr>, Box<Expr>),
    Array(Vec<Expr>),
    /// `{tx:tx, ty:ty}`; keys may be identifiers, strings or numbers, kept as text.
    Object(Vec<(String, Expr)>),
    Function(Box<Function>),
    /// `(e)`: kept so that positions and `(a, b)` print as written.
    Paren(Box<Expr>),
    /// `a, b`
    Sequence(Vec<Expr>),
}

impl ExprKind {
    /// A literal, `this`, `super` or a plain name: nothing inside to evaluate,
    /// and evaluating it again gives the same value and changes nothing. (A
    /// function expression is not one: each evaluation makes a new closure.)
    pub fn is_leaf(&self) -> bool {
        matches!(
            self,
            ExprKind::Int(_)
                | ExprKind::Float(_)
                | ExprKind::String(_)
                | ExprKind::Bool(_)
                | ExprKind::Null
                | ExprKind::Undefined
                | ExprKind::This
                | ExprKind::Super
                | ExprKind::Ident(_)
        )
    }
}

impl Expr {
    /// The direct sub-expressions, in source order. A function expression has none:
    /// its body runs later, not when the expression is evaluated.
    pub fn children(&self) -> Vec<&Expr> {
        match &self.kind {
            kind if kind.is_leaf() => Vec::new(),
            ExprKind::Function(_) => Vec::new(),
            ExprKind::Field(o, _) | ExprKind::Unary(_, o) | ExprKind::Paren(o) => vec![o],
            ExprKind::Update { target, .. } => vec![target],
            ExprKind::Index(a, b) | ExprKind::Binary(_, a, b) => vec![a, b],
            ExprKind::Assign { target, value, .. } => vec![target, value],
            ExprKind::Call(c, args) | ExprKind::New(c, args) => std::iter::once(&**c).chain(args.iter()).collect(),
            ExprKind::Conditional(a, b, c) => vec![a, b, c],
            ExprKind::Array(items) | ExprKind::Sequence(items) => items.iter().collect(),
            ExprKind::Object(fields) => fields.iter().map(|(_, v)| v).collect(),
            // The leaves, returned by the first arm; listing them again here
            // would only repeat is_leaf.
            _ => Vec::new(),
        }
    }
}

/// What a [`Visitor`] wants after seeing a node: its insides too, or not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    Into,
    Over,
}

/// A walk over statements and expressions, in source order, each node seen before what
/// is inside it. Every hook may stop the whole walk with an error `E` (the parser's check
/// does; a walk that cannot fail leaves `E` as [`Infallible`](std::convert::Infallible)).
///
/// Nested functions (local function statements and function expressions) are met as
/// nodes like any other, and then through [`Visitor::function`]: return [`Step::Over`]
/// there to stay in the function being walked, or walk on into the body and count
/// the depth with [`Visitor::leave_function`].
///
/// The walk recurses as deep as the tree: run it where the phases run, on
/// [`crate::stack::deep`].
pub trait Visitor<'a, E = std::convert::Infallible> {
    fn stmt(&mut self, _stmt: &'a Stmt) -> Result<Step, E> {
        Ok(Step::Into)
    }
    fn expr(&mut self, _expr: &'a Expr) -> Result<Step, E> {
        Ok(Step::Into)
    }
    /// A nested function, met as a statement or an expression: whether to walk its body.
    fn function(&mut self, _function: &'a Function) -> Result<Step, E> {
        Ok(Step::Into)
    }
    /// After the body of a nested function that [`Visitor::function`] walked into.
    fn leave_function(&mut self, _function: &'a Function) {}
}

/// Walks `stmts` (a function's body, a block) with `v`.
pub fn walk_stmts<'a, E>(v: &mut impl Visitor<'a, E>, stmts: &'a [Stmt]) -> Result<(), E> {
    stmts.iter().try_for_each(|s| walk_stmt(v, s))
}

/// Walks `stmt` and, as `v` asks, the statements and expressions inside it.
pub fn walk_stmt<'a, E>(v: &mut impl Visitor<'a, E>, stmt: &'a Stmt) -> Result<(), E> {
    if v.stmt(stmt)? == Step::Over {
        return Ok(());
    }
    let decls = |v: &mut _, decls: &'a [VarDecl]| decls.iter().filter_map(|d| d.init.as_ref()).try_for_each(|e| walk_expr(v, e));
    match &stmt.kind {
        StmtKind::Empty | StmtKind::Break | StmtKind::Continue | StmtKind::Return(None) => Ok(()),
        StmtKind::Var(list) => decls(v, list),
        StmtKind::Expr(e) | StmtKind::Throw(e) | StmtKind::Return(Some(e)) => walk_expr(v, e),
        StmtKind::Block(b) => walk_stmts(v, &b.stmts),
        StmtKind::Function(f) => walk_function(v, f),
        StmtKind::If { cond, then, otherwise } => {
            walk_expr(v, cond)?;
            walk_stmt(v, then)?;
            otherwise.as_deref().map_or(Ok(()), |o| walk_stmt(v, o))
        }
        StmtKind::While { cond, body } => {
            walk_expr(v, cond)?;
            walk_stmt(v, body)
        }
        StmtKind::DoWhile { body, cond } => {
            walk_stmt(v, body)?;
            walk_expr(v, cond)
        }
        StmtKind::For { init, cond, update, body } => {
            match init {
                Some(ForInit::Var(list)) => decls(v, list)?,
                Some(ForInit::Exprs(exprs)) => exprs.iter().try_for_each(|e| walk_expr(v, e))?,
                None => {}
            }
            cond.iter().chain(update).try_for_each(|e| walk_expr(v, e))?;
            walk_stmt(v, body)
        }
        StmtKind::ForIn { target, object, body } => {
            match target {
                ForInTarget::Var(d) => decls(v, std::slice::from_ref(d))?,
                ForInTarget::Expr(e) => walk_expr(v, e)?,
            }
            walk_expr(v, object)?;
            walk_stmt(v, body)
        }
        StmtKind::Switch { subject, cases } => {
            walk_expr(v, subject)?;
            cases.iter().try_for_each(|c| {
                c.test.as_ref().map_or(Ok(()), |t| walk_expr(v, t))?;
                walk_stmts(v, &c.body)
            })
        }
        StmtKind::Try { body, catches, finally } => {
            walk_stmts(v, &body.stmts)?;
            catches.iter().try_for_each(|c| walk_stmts(v, &c.body.stmts))?;
            finally.as_ref().map_or(Ok(()), |f| walk_stmts(v, &f.stmts))
        }
        StmtKind::With { object, body } => {
            walk_expr(v, object)?;
            walk_stmt(v, body)
        }
    }
}

/// Walks `expr` and, as `v` asks, the expressions inside it ([`Expr::children`]) and the
/// bodies of function expressions.
pub fn walk_expr<'a, E>(v: &mut impl Visitor<'a, E>, expr: &'a Expr) -> Result<(), E> {
    if v.expr(expr)? == Step::Over {
        return Ok(());
    }
    match &expr.kind {
        ExprKind::Function(f) => walk_function(v, f),
        _ => expr.children().into_iter().try_for_each(|e| walk_expr(v, e)),
    }
}

fn walk_function<'a, E>(v: &mut impl Visitor<'a, E>, function: &'a Function) -> Result<(), E> {
    if v.function(function)? == Step::Over {
        return Ok(());
    }
    if let Some(body) = &function.body {
        walk_stmts(v, &body.stmts)?;
    }
    v.leave_function(function);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const BODY: &str = "var a = x1;\n\
        if (c1) f1(); else { f2(); }\n\
        do { d1(); } while (c2);\n\
        for (var i = i0; c3; u1++) s1();\n\
        for (k in o1) {}\n\
        switch (s) { case t1: b1(); default: b2(); }\n\
        try { t(); } catch (e) { h(); } finally { z(); }\n\
        with (w) { y = 1; }\n\
        g = function () { inner(); };\n\
        local = function () { l(); };\n\
        return r;";

    /// The statements of `function f() { BODY }`, with `local = function ...` made the
    /// local function statement `function local() ...` (which MTASC's parser refuses).
    fn body() -> Vec<Stmt> {
        let module = crate::parser::parse_module(crate::error::FileId(0), &format!("class A {{ function f() {{ {BODY} }} }}"))
            .expect("the test's class parses");
        let Some(Member::Function(f)) = module.class.members.into_iter().next() else { panic!("a method expected") };
        let mut stmts = f.func.body.expect("a body").stmts;
        let local = &mut stmts[9];
        let StmtKind::Expr(Expr { kind: ExprKind::Assign { value, .. }, .. }) = &local.kind else { panic!("an assignment expected") };
        let ExprKind::Function(function) = &value.kind else { panic!("a function expected") };
        local.kind = StmtKind::Function(Function { name: Some("local".into()), ..(**function).clone() });
        stmts
    }

    /// Writes down the names it meets, and `{`/`}` around the nested functions it enters.
    #[derive(Default)]
    struct Names {
        seen: Vec<String>,
        skip_functions: bool,
        fail_at: Option<&'static str>,
    }

    impl<'a> Visitor<'a, String> for Names {
        fn expr(&mut self, e: &'a Expr) -> Result<Step, String> {
            if let ExprKind::Ident(name) = &e.kind {
                self.seen.push(name.clone());
                if self.fail_at == Some(name.as_str()) {
                    return Err(format!("stopped at {name}"));
                }
            }
            Ok(Step::Into)
        }
        fn function(&mut self, _: &'a Function) -> Result<Step, String> {
            if self.skip_functions {
                return Ok(Step::Over);
            }
            self.seen.push("{".into());
            Ok(Step::Into)
        }
        fn leave_function(&mut self, _: &'a Function) {
            self.seen.push("}".into());
        }
    }

    fn names(visitor: &mut Names) -> (Result<(), String>, String) {
        let stmts = body();
        let result = walk_stmts(visitor, &stmts);
        (result, visitor.seen.join(" "))
    }

    #[test]
    fn the_walk_meets_every_statement_and_expression_in_source_order() {
        let (result, seen) = names(&mut Names::default());
        assert_eq!(result, Ok(()));
        assert_eq!(seen, "x1 c1 f1 f2 d1 c2 i0 c3 u1 s1 k o1 s t1 b1 b2 t h z w y g { inner } { l } r");
    }

    #[test]
    fn a_visitor_may_stay_out_of_nested_functions() {
        let (_, seen) = names(&mut Names { skip_functions: true, ..Names::default() });
        assert_eq!(seen, "x1 c1 f1 f2 d1 c2 i0 c3 u1 s1 k o1 s t1 b1 b2 t h z w y g r");
    }

    #[test]
    fn an_error_ends_the_walk() {
        let (result, seen) = names(&mut Names { fail_at: Some("c2"), ..Names::default() });
        assert_eq!(result, Err("stopped at c2".to_string()));
        assert_eq!(seen, "x1 c1 f1 f2 d1 c2");
    }

    #[test]
    fn over_leaves_out_what_is_inside_a_node() {
        /// Counts the statements, but goes into none but the body's own.
        struct TopLevel(usize);
        impl<'a> Visitor<'a> for TopLevel {
            fn stmt(&mut self, _: &'a Stmt) -> Result<Step, std::convert::Infallible> {
                self.0 += 1;
                Ok(Step::Over)
            }
        }
        let stmts = body();
        let mut top = TopLevel(0);
        let Ok(()) = walk_stmts(&mut top, &stmts);
        assert_eq!(top.0, 11);
    }
}
