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
