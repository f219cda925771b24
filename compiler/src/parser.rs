//! Recursive-descent parser for one `.as` file, following MTASC's grammar (`parser.ml`):
//! which tokens start what, optional semicolons everywhere, and `parse error Unexpected
//! <token>` at the first token that fits nowhere.
//!
//! Expressions are built the way MTASC builds them, so that a program means what it
//! means to MTASC: an operator's right operand is the whole rest of the expression, and
//! the tree is then rearranged by MTASC's priorities (`make_binop`); a prefix operator is
//! pushed down onto the leftmost operand of what follows it (`make_unop`), but `typeof`,
//! `delete` and `throw` only through binary operators, so `typeof a == "n" ? 1 : 2` is
//! `typeof (a == "n" ? 1 : 2)`; `new` takes the whole expression after it, so
//! `new C().x` is `new (C().x)`.

use crate::ast::*;
use crate::error::{Diagnostic, FileId, Phase, Pos};
use crate::lexer::{self, Keyword, Lexer, Token, TokenKind};

/// Parses a whole file: its imports and its class or interface, then MTASC's check of
/// the statements (`Invalid Expression`).
pub fn parse_module(file: FileId, text: &str) -> Result<Module, Diagnostic> {
    parse_module_warning(file, text).0
}

/// [`parse_module`] with the parser's warnings (`unsupported #include`), which MTASC
/// prints as it meets them, so also when an error follows.
pub fn parse_module_warning(file: FileId, text: &str) -> (Result<Module, Diagnostic>, Vec<Diagnostic>) {
    // Recursive descent needs stack in proportion to nesting.
    crate::stack::deep(move || {
        let mut parser = Parser::new(file, text);
        let parsed = parser.module();
        let warnings = match &parsed {
            Ok(module) => module.warnings.clone(),
            Err(_) => std::mem::take(&mut parser.warnings),
        };
        // The parser cannot get past a token the lexer refused, so once the lexer has
        // refused one, that is the file's first error, whatever the parser made of it.
        if let Some(error) = parser.lex_error.take() {
            return (Err(error), warnings);
        }
        let checked = parsed.and_then(|module| check_module(&module).map(|()| module));
        (checked, warnings)
    })
}

/// Nesting deeper than this is refused with a diagnostic rather than risking the stack
/// (`stack::deep` holds this many levels of the largest frames).
const MAX_DEPTH: u32 = 256;

/// A binary operator as MTASC's `make_binop` sees it: assignments are operators too.
#[derive(Clone, Copy, PartialEq)]
enum ChainOp {
    Binary(BinaryOp),
    Assign(Option<BinaryOp>),
}

impl ChainOp {
    /// MTASC's `priority`: higher binds tighter.
    fn priority(self) -> i8 {
        use BinaryOp::*;
        match self {
            ChainOp::Assign(_) => -4,
            ChainOp::Binary(op) => match op {
                Or => -3,
                And => -2,
                Eq | NotEq | Gt | Lt | GtEq | LtEq | StrictEq | StrictNotEq => -1,
                BitOr | BitAnd | BitXor => 0,
                Shl | Shr | UShr => 1,
                Add | Sub => 2,
                Mul | Div => 3,
                Mod => 4,
                // Never an operator of a chain: MTASC makes `instanceof` a call.
                InstanceOf | In => 5,
            },
        }
    }

    fn is_assign(self) -> bool {
        matches!(self, ChainOp::Assign(_))
    }
}

/// MTASC's `can_swap`: whether `outer`, met to the left of a node of operator `inner`,
/// goes into that node's left operand. Numeric operators group to the left; `||`, `&&`,
/// comparisons and assignments, of equal priority, to the right.
fn can_swap(inner: ChainOp, outer: ChainOp) -> bool {
    let (p1, p2) = (inner.priority(), outer.priority());
    p1 < p2 || (p1 == p2 && p1 >= 0)
}

/// The operator of a node MTASC's tree rewrites can look into (its `EBinop`).
/// `instanceof` is not one: MTASC makes it a call.
fn chain_op_of(e: &Expr) -> Option<ChainOp> {
    match &e.kind {
        ExprKind::Binary(BinaryOp::InstanceOf | BinaryOp::In, ..) => None,
        ExprKind::Binary(op, ..) => Some(ChainOp::Binary(*op)),
        ExprKind::Assign { op, .. } => Some(ChainOp::Assign(*op)),
        _ => None,
    }
}

/// The left operand of a binary node or the condition of `?:`.
fn left_operand(kind: &mut ExprKind) -> &mut Expr {
    match kind {
        ExprKind::Binary(_, left, _) | ExprKind::Conditional(left, _, _) => left,
        ExprKind::Assign { target, .. } => target,
        _ => unreachable!("only binary nodes and conditionals are descended into"),
    }
}

/// Literals and names MTASC's lexer reports as plain identifiers.
fn named_constant(name: &str) -> Option<ExprKind> {
    Some(match name {
        "true" => ExprKind::Bool(true),
        "false" => ExprKind::Bool(false),
        "null" => ExprKind::Null,
        "undefined" => ExprKind::Undefined,
        "super" => ExprKind::Super,
        _ => return None,
    })
}

/// MTASC's first tokens of `parse_eval`.
fn starts_expr(token: &TokenKind) -> bool {
    use Keyword::*;
    matches!(
        token,
        TokenKind::Ident(_)
            | TokenKind::Int(_)
            | TokenKind::Float(_)
            | TokenKind::Str(_)
            | TokenKind::Keyword(Function | Throw | Delete | Typeof | New | This)
            | TokenKind::ParenOpen
            | TokenKind::BraceOpen
            | TokenKind::BracketOpen
            | TokenKind::Increment
            | TokenKind::Decrement
            | TokenKind::Not
            | TokenKind::BitNot
            | TokenKind::Binop(BinaryOp::Sub)
            | TokenKind::Sharp
    )
}

/// MTASC lets `++`/`--` follow only names, fields, indexes and constants.
fn takes_postfix_update(e: &Expr) -> bool {
    use ExprKind::*;
    matches!(
        e.kind,
        Ident(_) | Field(..) | Index(..) | Int(_) | Float(_) | String(_) | Bool(_) | Null | Undefined | This | Super
    )
}

/// An integer literal as MTASC pushes it (OCaml's `Int32.of_string`, else a float):
/// decimal up to 2147483647; `0x` up to 32 bits, read as a signed 32-bit integer, so
/// `0xFFFFFFFF` is -1. A leading zero means nothing (`010` is ten).
fn int_literal(text: &str) -> ExprKind {
    match text.strip_prefix("0x") {
        Some(hex) => match u32::from_str_radix(hex, 16) {
            Ok(v) => ExprKind::Int(v as i32),
            Err(_) => ExprKind::Float(u128::from_str_radix(hex, 16).map_or(f64::INFINITY, |v| v as f64)),
        },
        None => match text.parse::<i32>() {
            Ok(v) => ExprKind::Int(v),
            Err(_) => ExprKind::Float(text.parse::<f64>().unwrap_or(f64::INFINITY)),
        },
    }
}

fn float_literal(text: &str) -> ExprKind {
    // Rust's float syntax wants a digit between "." and an exponent ("1.e3").
    let normalized = text.replacen(".e", ".0e", 1).replacen(".E", ".0E", 1);
    ExprKind::Float(normalized.parse::<f64>().unwrap_or(0.0))
}

struct Parser<'a> {
    lexer: Lexer<'a>,
    file: FileId,
    /// The token the parser looks at: MTASC's parser looks no further than one token.
    current: Token,
    /// The lexer's error, once it has refused a token (`current` is then `Eof`).
    lex_error: Option<Diagnostic>,
    /// Expression ids are handed out as the nodes are made.
    next_id: u32,
    depth: u32,
    bad_escapes: Vec<(Pos, u8)>,
    warnings: Vec<Diagnostic>,
}

type PResult<T> = Result<T, Diagnostic>;

impl<'a> Parser<'a> {
    fn new(file: FileId, text: &'a str) -> Parser<'a> {
        let start = Token { kind: TokenKind::Eof, pos: Pos::new(file, 0, 0) };
        let mut parser = Parser {
            lexer: Lexer::new(file, text),
            file,
            current: start,
            lex_error: None,
            next_id: 0,
            depth: 0,
            bad_escapes: Vec::new(),
            warnings: Vec::new(),
        };
        parser.advance();
        parser
    }

    // ---- token access -------------------------------------------------------------

    /// Reads the next token into `current`; after a lexer error, `Eof` for ever.
    fn advance(&mut self) {
        if self.lex_error.is_some() {
            self.current.kind = TokenKind::Eof;
            return;
        }
        match self.lexer.next_token() {
            Ok(token) => self.current = token,
            Err(error) => {
                self.current = Token { kind: TokenKind::Eof, pos: error.pos.unwrap_or(self.current.pos) };
                self.lex_error = Some(error);
            }
        }
    }

    fn peek(&self) -> &TokenKind {
        &self.current.kind
    }

    fn pos(&self) -> Pos {
        self.current.pos
    }

    fn is(&self, kind: &TokenKind) -> bool {
        self.peek() == kind
    }

    fn is_keyword(&self, k: Keyword) -> bool {
        *self.peek() == TokenKind::Keyword(k)
    }

    /// Consumes the current token (never the final `Eof`) and returns its position.
    fn bump(&mut self) -> Pos {
        self.take().1
    }

    /// Consumes the current token and hands back its kind.
    fn take(&mut self) -> (TokenKind, Pos) {
        let pos = self.pos();
        if self.current.kind == TokenKind::Eof {
            return (TokenKind::Eof, pos);
        }
        let kind = std::mem::replace(&mut self.current.kind, TokenKind::Eof);
        self.advance();
        (kind, pos)
    }

    fn eat(&mut self, kind: &TokenKind) -> Option<Pos> {
        if self.is(kind) {
            Some(self.bump())
        } else {
            None
        }
    }

    fn eat_keyword(&mut self, k: Keyword) -> Option<Pos> {
        self.eat(&TokenKind::Keyword(k))
    }

    fn unexpected(&self) -> Diagnostic {
        Diagnostic::error(Phase::Parse, self.pos(), format!("Unexpected {}", self.peek()))
    }

    fn expect(&mut self, kind: &TokenKind) -> PResult<Pos> {
        self.eat(kind).ok_or_else(|| self.unexpected())
    }

    /// Takes the identifier the caller has seen is there.
    fn expect_ident(&mut self) -> PResult<(String, Pos)> {
        match self.take() {
            (TokenKind::Ident(name), pos) => Ok((name, pos)),
            _ => unreachable!("expect_ident is called after checking for an identifier"),
        }
    }

    fn expect_name(&mut self) -> PResult<(String, Pos)> {
        if matches!(self.peek(), TokenKind::Ident(_)) {
            self.expect_ident()
        } else {
            Err(self.unexpected())
        }
    }

    fn enter(&mut self) -> PResult<()> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(Diagnostic::error(Phase::Parse, self.pos(), "Expression too deeply nested"));
        }
        Ok(())
    }

    fn leave(&mut self) {
        self.depth -= 1;
    }

    fn node(&mut self, kind: ExprKind, pos: Pos) -> Expr {
        let id = NodeId(self.next_id);
        self.next_id += 1;
        Expr { id, kind, pos }
    }

    // ---- file level ---------------------------------------------------------------

    /// MTASC's `parse_code`: imports and classes, in any order and number.
    fn module(&mut self) -> PResult<Module> {
        let mut imports = Vec::new();
        let mut classes = Vec::new();
        loop {
            match self.peek() {
                TokenKind::Eof => break,
                TokenKind::Semicolon => {
                    self.bump();
                }
                TokenKind::BracketOpen => self.skip_metadata()?,
                TokenKind::Sharp => self.skip_include()?,
                TokenKind::Keyword(Keyword::Import) => imports.push(self.import()?),
                TokenKind::Keyword(Keyword::Interface | Keyword::Class | Keyword::Intrinsic | Keyword::Dynamic) => {
                    classes.push(self.class_decl()?)
                }
                _ => return Err(self.unexpected()),
            }
        }
        let mut classes = classes.into_iter();
        let Some(class) = classes.next() else {
            return Err(Diagnostic::error(Phase::Type, Pos::new(self.file, 0, 0), "Missing class definition"));
        };
        Ok(Module {
            imports,
            class,
            more_classes: classes.collect(),
            bad_escapes: std::mem::take(&mut self.bad_escapes),
            warnings: std::mem::take(&mut self.warnings),
        })
    }

    /// `[Inspectable(...)]`-style metadata: MTASC skips every token up to the first `]`.
    fn skip_metadata(&mut self) -> PResult<()> {
        self.bump();
        loop {
            match self.peek() {
                TokenKind::BracketClose => {
                    self.bump();
                    return Ok(());
                }
                // MTASC reads on for ever here; end of file is an error instead.
                TokenKind::Eof => return Err(self.unexpected()),
                _ => {
                    self.bump();
                }
            }
        }
    }

    /// `#include "file"`: MTASC accepts and ignores it, and warns unless it names
    /// ComponentVersion.as.
    fn skip_include(&mut self) -> PResult<()> {
        let start = self.expect(&TokenKind::Sharp)?;
        match self.peek() {
            TokenKind::Ident(name) if name == "include" => {
                self.bump();
            }
            _ => return Err(self.unexpected()),
        }
        match self.take() {
            (TokenKind::Str(name), end) => {
                if !name.ends_with("ComponentVersion.as") {
                    self.warnings.push(Diagnostic::warning(Phase::Parse, start.union(end), "unsupported #include"));
                }
                Ok(())
            }
            (kind, pos) => Err(Diagnostic::error(Phase::Parse, pos, format!("Unexpected {kind}"))),
        }
    }

    /// `import a.b.C` or `import a.b.*`. Its position is the `import` keyword alone, as in MTASC.
    fn import(&mut self) -> PResult<Import> {
        let pos = self.bump();
        let mut package = Vec::new();
        loop {
            if self.eat(&TokenKind::Binop(BinaryOp::Mul)).is_some() {
                return Ok(Import { package, name: None, pos });
            }
            let (name, _) = self.expect_name()?;
            if self.eat(&TokenKind::Dot).is_none() {
                return Ok(Import { package, name: Some(name), pos });
            }
            package.push(name);
        }
    }

    fn class_decl(&mut self) -> PResult<ClassDecl> {
        if self.is_keyword(Keyword::Interface) {
            let start = self.bump();
            return self.class_rest(start, true, false, false);
        }
        let (mut is_intrinsic, mut is_dynamic) = (false, false);
        loop {
            if self.eat_keyword(Keyword::Intrinsic).is_some() {
                is_intrinsic = true;
            } else if self.eat_keyword(Keyword::Dynamic).is_some() {
                is_dynamic = true;
            } else {
                break;
            }
        }
        let start = self.expect(&TokenKind::Keyword(Keyword::Class))?;
        self.class_rest(start, false, is_intrinsic, is_dynamic)
    }

    /// Everything after `class`/`interface`; the position runs from that keyword to `}`.
    fn class_rest(&mut self, start: Pos, is_interface: bool, is_intrinsic: bool, is_dynamic: bool) -> PResult<ClassDecl> {
        let path = self.type_ref()?;
        let (extends, implements) = self.heritage()?;
        let open = self.expect(&TokenKind::BraceOpen)?;
        let without_bodies = is_interface || is_intrinsic;
        let (members, end) = self.class_body(without_bodies, is_intrinsic)?;
        Ok(ClassDecl {
            path: path.path,
            is_interface,
            is_intrinsic,
            is_dynamic,
            extends,
            implements,
            members,
            pos: start.union(end),
            name_pos: path.pos,
            body_pos: open.union(end),
        })
    }

    /// `extends A implements B, C`, in any order and any number.
    fn heritage(&mut self) -> PResult<(Vec<TypeRef>, Vec<TypeRef>)> {
        let (mut extends, mut implements) = (Vec::new(), Vec::new());
        loop {
            if self.eat_keyword(Keyword::Extends).is_some() {
                extends.push(self.type_ref()?);
            } else if self.eat_keyword(Keyword::Implements).is_some() {
                implements.push(self.type_ref()?);
                while self.eat(&TokenKind::Comma).is_some() {
                    implements.push(self.type_ref()?);
                }
            } else {
                return Ok((extends, implements));
            }
        }
    }

    /// Members up to the closing brace, whose position is returned.
    fn class_body(&mut self, without_bodies: bool, keyword_names: bool) -> PResult<(Vec<Member>, Pos)> {
        let mut members = Vec::new();
        loop {
            match self.peek() {
                TokenKind::BraceClose => return Ok((members, self.bump())),
                TokenKind::Semicolon => {
                    self.bump();
                }
                TokenKind::BracketOpen => self.skip_metadata()?,
                TokenKind::Sharp => self.skip_include()?,
                _ => self.member(without_bodies, keyword_names, &mut members)?,
            }
        }
    }

    /// `static`, `public`, `private` in any order, each at most once.
    fn member_flags(&mut self) -> (bool, Option<Visibility>) {
        let (mut is_static, mut visibility) = (false, None);
        loop {
            if !is_static && self.eat_keyword(Keyword::Static).is_some() {
                is_static = true;
            } else if visibility.is_none() && self.eat_keyword(Keyword::Public).is_some() {
                visibility = Some(Visibility::Public);
            } else if visibility.is_none() && self.eat_keyword(Keyword::Private).is_some() {
                visibility = Some(Visibility::Private);
            } else {
                return (is_static, visibility);
            }
        }
    }

    fn member(&mut self, without_bodies: bool, keyword_names: bool, members: &mut Vec<Member>) -> PResult<()> {
        let (is_static, visibility) = self.member_flags();
        let visibility = visibility.unwrap_or_default();
        if let Some(var_pos) = self.eat_keyword(Keyword::Var) {
            for decl in self.var_decls(var_pos)? {
                members.push(Member::Var(VarMember {
                    name: decl.name,
                    ty: decl.ty,
                    init: decl.init,
                    is_static,
                    visibility,
                    pos: decl.pos,
                }));
            }
            return Ok(());
        }
        let start = self.expect(&TokenKind::Keyword(Keyword::Function))?;
        let (name, kind) = self.method_name(keyword_names)?;
        self.expect(&TokenKind::ParenOpen)?;
        let (params, close) = self.params()?;
        let ret = self.type_option()?;
        let body = if without_bodies { None } else { Some(self.body_block()?) };
        let end = body.as_ref().map(|b| b.pos).or(ret.as_ref().map(|t| t.pos)).unwrap_or(close);
        let func = Function { name: Some(name.clone()), params, ret, body, pos: start.union(end) };
        // MTASC positions a method from `function` to the closing parenthesis.
        let pos = start.union(close);
        members.push(Member::Function(FunctionMember { name, kind, is_static, visibility, func, pos }));
        Ok(())
    }

    /// `name`, `get name`, `set name`; a method may be called `get` or `set` itself.
    /// Intrinsic classes (MTASC: TopLevel.as) may also use keywords such as `typeof`.
    fn method_name(&mut self, keyword_names: bool) -> PResult<(String, AccessorKind)> {
        if let TokenKind::Keyword(k) = self.peek() {
            if keyword_names {
                let name = k.as_str().to_string();
                self.bump();
                return Ok((name, AccessorKind::Normal));
            }
        }
        let (name, _) = self.expect_name()?;
        let kind = match name.as_str() {
            "get" => AccessorKind::Getter,
            "set" => AccessorKind::Setter,
            _ => return Ok((name, AccessorKind::Normal)),
        };
        if matches!(self.peek(), TokenKind::Ident(_)) {
            let (real, _) = self.expect_ident()?;
            return Ok((real, kind));
        }
        Ok((name, AccessorKind::Normal))
    }

    /// Parameters after `(`, through `)`, whose position is returned too.
    fn params(&mut self) -> PResult<(Vec<Param>, Pos)> {
        let mut params = Vec::new();
        if let Some(close) = self.eat(&TokenKind::ParenClose) {
            return Ok((params, close));
        }
        loop {
            let (name, name_pos) = self.expect_name()?;
            let ty = self.type_option()?;
            let pos = ty.as_ref().map_or(name_pos, |t| name_pos.union(t.pos));
            params.push(Param { name, ty, pos });
            if let Some(close) = self.eat(&TokenKind::ParenClose) {
                return Ok((params, close));
            }
            self.expect(&TokenKind::Comma)?;
        }
    }

    fn type_option(&mut self) -> PResult<Option<TypeRef>> {
        if self.eat(&TokenKind::Colon).is_none() {
            return Ok(None);
        }
        self.type_ref().map(Some)
    }

    /// A dotted name: `Number`, `flash.geom.Point`.
    fn type_ref(&mut self) -> PResult<TypeRef> {
        let (first, mut pos) = self.expect_name()?;
        let mut parts = vec![first];
        while self.eat(&TokenKind::Dot).is_some() {
            let (name, p) = self.expect_name()?;
            parts.push(name);
            pos = pos.union(p);
        }
        let name = parts.pop().unwrap_or_default();
        Ok(TypeRef { path: TypePath { package: parts, name }, pos })
    }

    /// Declarators after `var` (at `var_pos`): `a:Number = 1, b`. MTASC also accepts none
    /// at all, and a trailing comma. Every declarator gets the statement's position,
    /// MTASC's: `var` to the last name.
    fn var_decls(&mut self, var_pos: Pos) -> PResult<Vec<VarDecl>> {
        let mut decls = Vec::new();
        let mut head = var_pos;
        while matches!(self.peek(), TokenKind::Ident(_)) {
            let (name, name_pos) = self.expect_ident()?;
            head = var_pos.union(name_pos);
            let ty = self.type_option()?;
            let init = if self.eat(&TokenKind::Assign(None)).is_some() { Some(self.expr()?) } else { None };
            decls.push(VarDecl { name, ty, init, pos: head });
            if self.eat(&TokenKind::Comma).is_none() {
                break;
            }
        }
        for d in &mut decls {
            d.pos = head;
        }
        Ok(decls)
    }

    // ---- statements (MTASC's parse_expr) --------------------------------------------

    fn starts_statement(&self) -> bool {
        use Keyword::*;
        match self.peek() {
            TokenKind::BraceOpen => true,
            TokenKind::Keyword(For | If | Return | Break | Continue | While | Do | Switch | Var | Try | With) => true,
            _ => self.starts_expr(),
        }
    }

    fn starts_expr(&self) -> bool {
        starts_expr(self.peek())
    }

    fn stmt(&self, kind: StmtKind, pos: Pos) -> Stmt {
        Stmt { kind, pos }
    }

    fn statement(&mut self) -> PResult<Stmt> {
        self.enter()?;
        let stmt = self.statement_inner();
        self.leave();
        stmt
    }

    fn statement_inner(&mut self) -> PResult<Stmt> {
        use Keyword::*;
        match self.peek() {
            TokenKind::BraceOpen => {
                let block = self.block()?;
                let pos = block.pos;
                Ok(self.stmt(StmtKind::Block(block), pos))
            }
            TokenKind::Keyword(For) => self.for_statement(),
            TokenKind::Keyword(If) => self.if_statement(),
            TokenKind::Keyword(Return) => {
                let start = self.bump();
                let value = if self.starts_expr() { Some(self.expr()?) } else { None };
                let pos = value.as_ref().map_or(start, |v| start.union(v.pos));
                Ok(self.stmt(StmtKind::Return(value), pos))
            }
            TokenKind::Keyword(Break) => {
                let pos = self.bump();
                Ok(self.stmt(StmtKind::Break, pos))
            }
            TokenKind::Keyword(Continue) => {
                let pos = self.bump();
                Ok(self.stmt(StmtKind::Continue, pos))
            }
            TokenKind::Keyword(While) => {
                let start = self.bump();
                let cond = self.expr()?;
                let body = self.statement_or_empty()?;
                let pos = start.union(body.pos);
                Ok(self.stmt(StmtKind::While { cond, body: Box::new(body) }, pos))
            }
            TokenKind::Keyword(Do) => {
                let start = self.bump();
                let body = self.statement()?;
                self.expect(&TokenKind::Keyword(While))?;
                let cond = self.expr()?;
                let pos = start.union(cond.pos);
                Ok(self.stmt(StmtKind::DoWhile { body: Box::new(body), cond }, pos))
            }
            TokenKind::Keyword(Switch) => self.switch_statement(),
            TokenKind::Keyword(Var) => {
                let start = self.bump();
                let decls = self.var_decls(start)?;
                let pos = decls.first().map_or(start, |d| d.pos);
                Ok(self.stmt(StmtKind::Var(decls), pos))
            }
            TokenKind::Keyword(Try) => self.try_statement(),
            TokenKind::Keyword(With) => {
                let start = self.bump();
                let object = self.expr()?;
                let body = self.statement()?;
                let pos = start.union(body.pos);
                Ok(self.stmt(StmtKind::With { object, body: Box::new(body) }, pos))
            }
            _ if self.starts_expr() => {
                let e = self.expr()?;
                let pos = e.pos;
                Ok(expression_statement(e, pos))
            }
            _ => Err(self.unexpected()),
        }
    }

    /// A statement, or a lone `;` standing for an empty one (MTASC's `parse_expr_opt`).
    fn statement_or_empty(&mut self) -> PResult<Stmt> {
        match self.eat(&TokenKind::Semicolon) {
            Some(pos) => Ok(self.stmt(StmtKind::Empty, pos)),
            None => self.statement(),
        }
    }

    /// `{ ... }`; end of file inside is MTASC's `Unclosed parenthesis`, at the `{`.
    fn block(&mut self) -> PResult<Block> {
        let open = self.expect(&TokenKind::BraceOpen)?;
        let mut stmts = Vec::new();
        loop {
            if self.starts_statement() {
                stmts.push(self.statement()?);
                continue;
            }
            match self.peek() {
                TokenKind::Semicolon => {
                    self.bump();
                }
                TokenKind::BraceClose => {
                    let close = self.bump();
                    return Ok(Block { stmts, pos: open.union(close) });
                }
                TokenKind::Eof => return Err(Diagnostic::error(Phase::Parse, open, "Unclosed parenthesis")),
                _ => return Err(self.unexpected()),
            }
        }
    }

    /// A function or `try` body: MTASC takes any statement; a non-block one is wrapped.
    fn body_block(&mut self) -> PResult<Block> {
        let stmt = self.statement()?;
        Ok(match stmt.kind {
            StmtKind::Block(block) => block,
            _ => Block { pos: stmt.pos, stmts: vec![stmt] },
        })
    }

    fn if_statement(&mut self) -> PResult<Stmt> {
        let start = self.bump();
        let cond = self.expr()?;
        let then = self.statement_or_empty()?;
        let mut pos = start.union(then.pos);
        while self.eat(&TokenKind::Semicolon).is_some() {}
        let otherwise = if self.eat_keyword(Keyword::Else).is_some() {
            let s = self.statement()?;
            pos = pos.union(s.pos);
            Some(Box::new(s))
        } else {
            None
        };
        Ok(self.stmt(StmtKind::If { cond, then: Box::new(then), otherwise }, pos))
    }

    /// `for (...)`; its position runs from `for` to `)`, as in MTASC.
    fn for_statement(&mut self) -> PResult<Stmt> {
        let start = self.bump();
        self.expect(&TokenKind::ParenOpen)?;
        let init = self.for_init()?;
        if self.is_keyword(Keyword::In) {
            return self.for_in_rest(start, init);
        }
        let init = match init {
            Some(ForInit::Exprs(mut exprs)) => {
                while self.eat(&TokenKind::Comma).is_some() {
                    exprs.push(self.expr()?);
                }
                self.eat(&TokenKind::Semicolon);
                Some(ForInit::Exprs(exprs))
            }
            Some(ForInit::Var(decls)) => {
                self.eat(&TokenKind::Semicolon);
                Some(ForInit::Var(decls))
            }
            None => None,
        };
        let conds = self.for_expr_list()?;
        let update = self.for_expr_list()?;
        let close = self.expect(&TokenKind::ParenClose)?;
        let body = self.statement_or_empty()?;
        let cond = self.join_conditions(conds);
        Ok(self.stmt(StmtKind::For { init, cond, update, body: Box::new(body) }, start.union(close)))
    }

    /// `var ...`, one expression, or a `;` that leaves the initialiser out.
    fn for_init(&mut self) -> PResult<Option<ForInit>> {
        if self.eat(&TokenKind::Semicolon).is_some() {
            return Ok(None);
        }
        if let Some(var_pos) = self.eat_keyword(Keyword::Var) {
            return Ok(Some(ForInit::Var(self.var_decls(var_pos)?)));
        }
        if !self.starts_expr() {
            return Err(self.unexpected());
        }
        Ok(Some(ForInit::Exprs(vec![self.expr()?])))
    }

    /// MTASC's `parse_eval_list`: `a, b` then an optional `;`, or just `;`, or nothing.
    fn for_expr_list(&mut self) -> PResult<Vec<Expr>> {
        let mut list = Vec::new();
        if self.eat(&TokenKind::Semicolon).is_some() {
            return Ok(list);
        }
        if !self.starts_expr() {
            return Ok(list);
        }
        list.push(self.expr()?);
        while self.eat(&TokenKind::Comma).is_some() {
            list.push(self.expr()?);
        }
        self.eat(&TokenKind::Semicolon);
        Ok(list)
    }

    /// Several conditions (`for (; a, b; )`) are evaluated in turn; the last decides.
    fn join_conditions(&mut self, mut conds: Vec<Expr>) -> Option<Expr> {
        match conds.len() {
            0 => None,
            1 => conds.pop(),
            _ => {
                let pos = conds[0].pos.union(conds[conds.len() - 1].pos);
                Some(self.node(ExprKind::Sequence(conds), pos))
            }
        }
    }

    /// `for (x in o)`. MTASC parses any first part and its typer takes only a name or
    /// one `var` without initialiser; anything else stands here as an empty sequence,
    /// which the typer refuses as `Invalid forin parameter`.
    fn for_in_rest(&mut self, start: Pos, init: Option<ForInit>) -> PResult<Stmt> {
        let init_pos = self.pos();
        let target = match init {
            Some(ForInit::Var(mut decls)) if decls.len() == 1 && decls[0].init.is_none() => ForInTarget::Var(decls.remove(0)),
            Some(ForInit::Exprs(mut exprs)) if exprs.len() == 1 => ForInTarget::Expr(exprs.remove(0)),
            _ => ForInTarget::Expr(self.node(ExprKind::Sequence(Vec::new()), init_pos)),
        };
        self.bump();
        let object = self.expr()?;
        let close = self.expect(&TokenKind::ParenClose)?;
        let body = self.statement_or_empty()?;
        Ok(self.stmt(StmtKind::ForIn { target, object, body: Box::new(body) }, start.union(close)))
    }

    fn switch_statement(&mut self) -> PResult<Stmt> {
        let start = self.bump();
        let subject = self.expr()?;
        self.expect(&TokenKind::BraceOpen)?;
        let mut cases = Vec::new();
        let mut defaults = Vec::new();
        loop {
            let case_pos = self.pos();
            let test = if self.eat_keyword(Keyword::Case).is_some() {
                Some(self.expr()?)
            } else if self.eat_keyword(Keyword::Default).is_some() {
                defaults.push(case_pos);
                None
            } else if self.is(&TokenKind::BraceClose) {
                break;
            } else {
                return Err(self.unexpected());
            };
            self.expect(&TokenKind::Colon)?;
            let body = self.case_body()?;
            let pos = body.last().map_or(case_pos, |s| case_pos.union(s.pos));
            cases.push(SwitchCase { test, body, pos });
        }
        // MTASC checks on reading the closing brace, before the token after it, and
        // names the last extra default.
        if defaults.len() > 1 {
            return Err(Diagnostic::error(Phase::Parse, defaults[defaults.len() - 1], "Duplicate default"));
        }
        let close = self.bump();
        Ok(self.stmt(StmtKind::Switch { subject, cases }, start.union(close)))
    }

    /// Statements after `case x:` up to whatever cannot start one.
    fn case_body(&mut self) -> PResult<Vec<Stmt>> {
        let mut body = Vec::new();
        loop {
            if self.eat(&TokenKind::Semicolon).is_some() {
                continue;
            }
            if !self.starts_statement() {
                return Ok(body);
            }
            body.push(self.statement()?);
        }
    }

    fn try_statement(&mut self) -> PResult<Stmt> {
        let start = self.bump();
        let body = self.body_block()?;
        let mut pos = start.union(body.pos);
        let mut catches = Vec::new();
        while let Some(catch_pos) = self.eat_keyword(Keyword::Catch) {
            self.expect(&TokenKind::ParenOpen)?;
            let (name, _) = self.expect_name()?;
            let ty = self.type_option()?;
            self.expect(&TokenKind::ParenClose)?;
            let body = self.body_block()?;
            pos = pos.union(body.pos);
            catches.push(Catch { name, ty, pos: catch_pos.union(body.pos), body });
        }
        let finally = if self.eat_keyword(Keyword::Finally).is_some() {
            let block = self.body_block()?;
            pos = pos.union(block.pos);
            Some(block)
        } else {
            None
        };
        Ok(self.stmt(StmtKind::Try { body, catches, finally }, pos))
    }

    // ---- expressions (MTASC's parse_eval) -------------------------------------------

    /// A whole expression. MTASC reads `a op rest` with `rest` a whole expression again
    /// and rearranges the tree by priority (`make_binop`); the operands and operators are
    /// read here in a loop and folded from the right the same way, so a long chain
    /// needs no deep recursion.
    fn expr(&mut self) -> PResult<Expr> {
        self.enter()?;
        let e = self.expr_chain();
        self.leave();
        e
    }

    fn expr_chain(&mut self) -> PResult<Expr> {
        let mut pending = Vec::new();
        let mut folded = loop {
            let operand = self.operand()?;
            match self.chain_op() {
                Some(op) => {
                    self.bump();
                    pending.push((operand, op));
                }
                None => break operand,
            }
        };
        while let Some((left, op)) = pending.pop() {
            folded = self.make_binop(op, left, folded);
        }
        Ok(folded)
    }

    fn chain_op(&self) -> Option<ChainOp> {
        match self.peek() {
            TokenKind::Binop(op) => Some(ChainOp::Binary(*op)),
            TokenKind::Keyword(Keyword::And) => Some(ChainOp::Binary(BinaryOp::And)),
            TokenKind::Assign(op) => Some(ChainOp::Assign(*op)),
            _ => None,
        }
    }

    /// MTASC's `make_binop`: `left op right`, where `right` is the rest of the
    /// expression. While `right`'s leftmost operator binds looser than `op` (or as tight,
    /// for numeric ones), `left op` goes into its left operand; `?:` takes it into its
    /// condition unless `op` is an assignment.
    fn make_binop(&mut self, op: ChainOp, left: Expr, right: Expr) -> Expr {
        let left_pos = left.pos;
        let descend = |e: &Expr| match chain_op_of(e) {
            Some(inner) => can_swap(inner, op) && !(inner.is_assign() && op.is_assign()),
            None => matches!(e.kind, ExprKind::Conditional(..)) && !op.is_assign(),
        };
        rewrite_leftmost(right, descend, |operand| self.binary_node(op, left, operand), |p| left_pos.union(p))
    }

    fn binary_node(&mut self, op: ChainOp, left: Expr, right: Expr) -> Expr {
        let pos = left.pos.union(right.pos);
        let kind = match op {
            ChainOp::Binary(op) => ExprKind::Binary(op, Box::new(left), Box::new(right)),
            ChainOp::Assign(op) => ExprKind::Assign { op, target: Box::new(left), value: Box::new(right) },
        };
        self.node(kind, pos)
    }

    /// One operand with what follows it short of a binary operator (MTASC's `parse_eval`
    /// up to `parse_eval_next`'s binary operators).
    fn operand(&mut self) -> PResult<Expr> {
        let start = self.pos();
        let keyword_call = match self.peek() {
            TokenKind::Not | TokenKind::BitNot | TokenKind::Binop(BinaryOp::Sub) | TokenKind::Increment | TokenKind::Decrement => {
                return self.prefix_operation();
            }
            TokenKind::Keyword(k @ (Keyword::Typeof | Keyword::Delete | Keyword::Throw)) => Some(*k),
            _ => None,
        };
        let e = match keyword_call {
            Some(keyword) => {
                self.bump();
                if self.starts_expr() {
                    let operand = self.expr()?;
                    self.keyword_call(keyword, start, operand)
                } else {
                    // Without an operand it is a plain name (TopLevel's `typeof`, ...).
                    self.node(ExprKind::Ident(keyword.as_str().to_string()), start)
                }
            }
            None => self.primary()?,
        };
        self.suffixes(e)
    }

    /// `!`, `~`, `-`, `++`, `--`: MTASC reads the whole rest of the expression and puts
    /// the operator on its leftmost operand, through binary operators and `?:`.
    fn prefix_operation(&mut self) -> PResult<Expr> {
        let (token, start) = self.take();
        let rest = self.expr()?;
        let descend = |e: &Expr| chain_op_of(e).is_some() || matches!(e.kind, ExprKind::Conditional(..));
        Ok(rewrite_leftmost(
            rest,
            descend,
            |operand| {
                let pos = start.union(operand.pos);
                let kind = match token {
                    TokenKind::Not => ExprKind::Unary(UnaryOp::Not, Box::new(operand)),
                    TokenKind::BitNot => ExprKind::Unary(UnaryOp::BitNot, Box::new(operand)),
                    TokenKind::Increment => ExprKind::Update { op: UpdateOp::Increment, prefix: true, target: Box::new(operand) },
                    TokenKind::Decrement => ExprKind::Update { op: UpdateOp::Decrement, prefix: true, target: Box::new(operand) },
                    _ => ExprKind::Unary(UnaryOp::Neg, Box::new(operand)),
                };
                self.node(kind, pos)
            },
            |p| start.union(p),
        ))
    }

    /// `typeof`, `delete`, `throw` with an operand: MTASC's `parse_delete` makes them
    /// calls on the leftmost operand of the rest, looking only through binary operators
    /// (not `?:`). `throw` stays a call to `throw`; a statement made of it is a throw.
    fn keyword_call(&mut self, keyword: Keyword, start: Pos, rest: Expr) -> Expr {
        let whole = start.union(rest.pos);
        rewrite_leftmost(
            rest,
            |e| chain_op_of(e).is_some(),
            |operand| {
                let pos = start.union(operand.pos);
                let kind = match keyword {
                    Keyword::Typeof => ExprKind::Unary(UnaryOp::TypeOf, Box::new(operand)),
                    Keyword::Delete => ExprKind::Unary(UnaryOp::Delete, Box::new(operand)),
                    _ => {
                        let callee = self.node(ExprKind::Ident("throw".to_string()), start);
                        ExprKind::Call(Box::new(callee), vec![operand])
                    }
                };
                self.node(kind, pos)
            },
            |_| whole,
        )
    }

    /// MTASC's `parse_eval_next` short of binary operators: `.f`, `[i]`, `(args)`,
    /// postfix `++`/`--`, `? a : b` and `instanceof`, as long as they come.
    fn suffixes(&mut self, mut e: Expr) -> PResult<Expr> {
        loop {
            e = match self.peek() {
                TokenKind::Dot => {
                    self.bump();
                    let (name, name_pos) = self.expect_name()?;
                    let pos = e.pos.union(name_pos);
                    self.node(ExprKind::Field(Box::new(e), name), pos)
                }
                TokenKind::BracketOpen => {
                    self.bump();
                    let index = self.expr()?;
                    let close = self.expect(&TokenKind::BracketClose)?;
                    let pos = e.pos.union(close);
                    self.node(ExprKind::Index(Box::new(e), Box::new(index)), pos)
                }
                TokenKind::ParenOpen => {
                    self.bump();
                    let (args, close) = self.call_args()?;
                    let pos = e.pos.union(close);
                    self.node(ExprKind::Call(Box::new(e), args), pos)
                }
                TokenKind::Increment | TokenKind::Decrement if takes_postfix_update(&e) => {
                    let op = if self.is(&TokenKind::Increment) { UpdateOp::Increment } else { UpdateOp::Decrement };
                    let end = self.bump();
                    let pos = e.pos.union(end);
                    self.node(ExprKind::Update { op, prefix: false, target: Box::new(e) }, pos)
                }
                TokenKind::Question => {
                    self.bump();
                    let then = self.expr()?;
                    self.expect(&TokenKind::Colon)?;
                    let otherwise = self.expr()?;
                    let pos = e.pos.union(otherwise.pos);
                    self.node(ExprKind::Conditional(Box::new(e), Box::new(then), Box::new(otherwise)), pos)
                }
                TokenKind::Keyword(Keyword::InstanceOf) => {
                    let at = self.bump();
                    let rest = self.expr()?;
                    self.instanceof(e, at, rest)
                }
                _ => return Ok(e),
            };
        }
    }

    /// `e instanceof rest`: MTASC tests `e` against the leftmost operand of the rest,
    /// through binary operators and `?:`, so `a instanceof B || c` is `(a instanceof B) || c`.
    fn instanceof(&mut self, e: Expr, at: Pos, rest: Expr) -> Expr {
        let descend = |n: &Expr| chain_op_of(n).is_some() || matches!(n.kind, ExprKind::Conditional(..));
        rewrite_leftmost(
            rest,
            descend,
            |class| {
                let pos = e.pos.union(class.pos);
                self.node(ExprKind::Binary(BinaryOp::InstanceOf, Box::new(e), Box::new(class)), pos)
            },
            |p| at.union(p),
        )
    }

    /// Arguments after `(`: `a, b`, optionally followed by `;` (MTASC allows it), then `)`.
    fn call_args(&mut self) -> PResult<(Vec<Expr>, Pos)> {
        let mut args = Vec::new();
        if self.starts_expr() {
            args.push(self.expr()?);
            while self.eat(&TokenKind::Comma).is_some() {
                args.push(self.expr()?);
            }
        }
        self.eat(&TokenKind::Semicolon);
        let close = self.expect(&TokenKind::ParenClose)?;
        Ok((args, close))
    }

    fn primary(&mut self) -> PResult<Expr> {
        match self.peek() {
            TokenKind::Int(_) | TokenKind::Float(_) | TokenKind::Str(_) | TokenKind::Ident(_) => Ok(self.constant()),
            TokenKind::Keyword(Keyword::This) => {
                let pos = self.bump();
                Ok(self.node(ExprKind::This, pos))
            }
            TokenKind::Keyword(Keyword::Function) => self.function_expr(),
            TokenKind::Keyword(Keyword::New) => self.new_expr(),
            TokenKind::ParenOpen => {
                let open = self.bump();
                let inner = self.expr()?;
                let close = self.expect(&TokenKind::ParenClose)?;
                Ok(self.node(ExprKind::Paren(Box::new(inner)), open.union(close)))
            }
            TokenKind::BraceOpen => self.object_literal(),
            TokenKind::BracketOpen => self.array_literal(),
            // MTASC reads `#include "x"` here as an empty object with no position.
            TokenKind::Sharp => {
                self.skip_include()?;
                let pos = Pos::unknown(self.file);
                Ok(self.node(ExprKind::Object(Vec::new()), pos))
            }
            _ => Err(self.unexpected()),
        }
    }

    fn constant(&mut self) -> Expr {
        let (token, pos) = self.take();
        let kind = match token {
            TokenKind::Int(text) => int_literal(&text),
            TokenKind::Float(text) => float_literal(&text),
            TokenKind::Str(raw) => match lexer::unescape(&raw) {
                Ok(value) => ExprKind::String(value),
                Err((byte, value)) => {
                    self.bad_escapes.push((pos, byte));
                    ExprKind::String(value)
                }
            },
            TokenKind::Ident(name) => named_constant(&name).unwrap_or(ExprKind::Ident(name)),
            _ => unreachable!("constant() is called on literal tokens only"),
        };
        self.node(kind, pos)
    }

    /// `function (a:T, b):R body` — MTASC has no named function expressions.
    fn function_expr(&mut self) -> PResult<Expr> {
        let start = self.bump();
        self.expect(&TokenKind::ParenOpen)?;
        let (params, _) = self.params()?;
        let ret = self.type_option()?;
        let body = self.body_block()?;
        let pos = start.union(body.pos);
        let func = Function { name: None, params, ret, body: Some(body), pos };
        Ok(self.node(ExprKind::Function(Box::new(func)), pos))
    }

    /// `new rest`: MTASC takes the whole expression after `new`; a call is the class and
    /// its arguments, anything else the class (`new C().x` is `new (C().x)`).
    fn new_expr(&mut self) -> PResult<Expr> {
        let start = self.bump();
        let rest = self.expr()?;
        let pos = start.union(rest.pos);
        let kind = match rest.kind {
            ExprKind::Call(callee, args) => ExprKind::New(callee, args),
            _ => ExprKind::New(Box::new(rest), Vec::new()),
        };
        Ok(self.node(kind, pos))
    }

    /// `{a: 1, b: 2}`: MTASC takes identifiers only as keys, and no trailing comma.
    fn object_literal(&mut self) -> PResult<Expr> {
        let open = self.bump();
        let mut fields = Vec::new();
        if let Some(close) = self.eat(&TokenKind::BraceClose) {
            return Ok(self.node(ExprKind::Object(fields), open.union(close)));
        }
        loop {
            let (key, _) = self.expect_name()?;
            self.expect(&TokenKind::Colon)?;
            fields.push((key, self.expr()?));
            if let Some(close) = self.eat(&TokenKind::BraceClose) {
                return Ok(self.node(ExprKind::Object(fields), open.union(close)));
            }
            self.expect(&TokenKind::Comma)?;
        }
    }

    /// `[a, b]`: no holes and no trailing comma, as in MTASC.
    fn array_literal(&mut self) -> PResult<Expr> {
        let open = self.bump();
        let mut items = Vec::new();
        if let Some(close) = self.eat(&TokenKind::BracketClose) {
            return Ok(self.node(ExprKind::Array(items), open.union(close)));
        }
        loop {
            items.push(self.expr()?);
            if let Some(close) = self.eat(&TokenKind::BracketClose) {
                return Ok(self.node(ExprKind::Array(items), open.union(close)));
            }
            self.expect(&TokenKind::Comma)?;
        }
    }
}

/// Rebuilds `e` with `wrap` applied to its leftmost operand, found by going down left
/// operands while `descend` says so; each node passed through gets `repos` of its
/// position. MTASC's tree rewrites (`make_binop`, `make_unop`, ...) all have this shape;
/// done in a loop, a long chain needs no deep recursion.
fn rewrite_leftmost(
    mut e: Expr,
    descend: impl Fn(&Expr) -> bool,
    wrap: impl FnOnce(Expr) -> Expr,
    repos: impl Fn(Pos) -> Pos,
) -> Expr {
    let mut spine = Vec::new();
    while descend(&e) {
        let placeholder = Expr { id: e.id, kind: ExprKind::Null, pos: e.pos };
        let inner = std::mem::replace(left_operand(&mut e.kind), placeholder);
        spine.push(e);
        e = inner;
    }
    let mut result = wrap(e);
    while let Some(mut parent) = spine.pop() {
        parent.pos = repos(parent.pos);
        *left_operand(&mut parent.kind) = result;
        result = parent;
    }
    result
}

/// A statement made of an expression: MTASC's `throw x` is a call to `throw`.
fn expression_statement(e: Expr, pos: Pos) -> Stmt {
    match e.kind {
        ExprKind::Call(callee, mut args) if args.len() == 1 && matches!(&callee.kind, ExprKind::Ident(n) if n == "throw") => {
            Stmt { kind: StmtKind::Throw(args.remove(0)), pos }
        }
        kind => Stmt { kind: StmtKind::Expr(Expr { kind, ..e }), pos },
    }
}

// ---- MTASC's check of statements ----------------------------------------------------

/// MTASC's `check_sign`, run on each file once parsed: an expression standing as a
/// statement must do something (assign, call, `++`/`--`, `?:`); `x;`, `new C();`,
/// `a + b;` are `parse error Invalid Expression`. Function expressions' bodies are not
/// looked into, as in MTASC.
fn check_module(module: &Module) -> PResult<()> {
    for class in std::iter::once(&module.class).chain(&module.more_classes) {
        for member in &class.members {
            if let Member::Function(f) = member {
                if let Some(body) = &f.func.body {
                    check_block(&body.stmts)?;
                }
            }
        }
    }
    Ok(())
}

fn check_block(stmts: &[Stmt]) -> PResult<()> {
    stmts.iter().try_for_each(check_statement)
}

fn check_statement(s: &Stmt) -> PResult<()> {
    match &s.kind {
        StmtKind::Expr(e) => check_effect(e),
        StmtKind::Block(b) => check_block(&b.stmts),
        StmtKind::For { init, body, .. } => {
            if let Some(ForInit::Exprs(exprs)) = init {
                exprs.iter().try_for_each(check_effect)?;
            }
            check_statement(body)
        }
        StmtKind::ForIn { body, .. } | StmtKind::While { body, .. } | StmtKind::DoWhile { body, .. } | StmtKind::With { body, .. } => {
            check_statement(body)
        }
        StmtKind::If { then, otherwise, .. } => {
            check_statement(then)?;
            otherwise.as_deref().map_or(Ok(()), check_statement)
        }
        StmtKind::Switch { cases, .. } => cases.iter().try_for_each(|c| check_block(&c.body)),
        StmtKind::Try { body, catches, finally } => {
            check_block(&body.stmts)?;
            catches.iter().try_for_each(|c| check_block(&c.body.stmts))?;
            finally.as_ref().map_or(Ok(()), |f| check_block(&f.stmts))
        }
        StmtKind::Function(f) => f.body.as_ref().map_or(Ok(()), |b| check_block(&b.stmts)),
        StmtKind::Empty
        | StmtKind::Var(_)
        | StmtKind::Break
        | StmtKind::Continue
        | StmtKind::Return(_)
        | StmtKind::Throw(_) => Ok(()),
    }
}

/// MTASC's `check_val`. `typeof`, `delete` and `instanceof` are calls to MTASC, so they pass.
fn check_effect(e: &Expr) -> PResult<()> {
    match &e.kind {
        ExprKind::Assign { .. }
        | ExprKind::Call(..)
        | ExprKind::Update { .. }
        | ExprKind::Conditional(..)
        | ExprKind::Unary(UnaryOp::TypeOf | UnaryOp::Delete, _)
        | ExprKind::Binary(BinaryOp::InstanceOf, ..) => Ok(()),
        ExprKind::Paren(inner) => check_effect(inner),
        _ => Err(Diagnostic::error(Phase::Parse, e.pos, "Invalid Expression")),
    }
}

#[cfg(test)]
mod tests {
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
        map.add(SourceFile::new("A.as", text));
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
    fn node_ids_are_given_as_nodes_are_made() {
        let stmts = body_of("a = b + c;");
        let StmtKind::Expr(assign) = &stmts[0].kind else { panic!("expression expected") };
        let ExprKind::Assign { target, value, .. } = &assign.kind else { panic!("assign expected") };
        let ExprKind::Binary(_, b, c) = &value.kind else { panic!("binary expected") };
        let ids = [target.id, b.id, c.id, value.id, assign.id];
        assert_eq!(ids, [NodeId(0), NodeId(1), NodeId(2), NodeId(3), NodeId(4)]);
    }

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
    fn bad_escapes_are_kept_for_code_generation() {
        let m = parse("class A {\nfunction f() { s = \"C:\\temp\\q\"; t = 'ok\\n'; }\n}");
        let found: Vec<(u32, u32, char)> = m.bad_escapes.iter().map(|(p, b)| (p.min, p.max, *b as char)).collect();
        assert_eq!(found, [(29, 40, 'q')]);
    }

    #[test]
    fn reserved_words_cannot_be_names() {
        assert_eq!(body_error("var on = 1;"), "A.as:3: characters 4-6 : parse error Unexpected on");
        assert_eq!(body_error("x = a or b;"), "A.as:3: characters 6-8 : parse error Unexpected or");
        assert_eq!(body_error("void(0);"), "A.as:3: characters 0-4 : parse error Unexpected void");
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
    fn include_in_a_function_is_an_expression_without_position() {
        // MTASC's parse_eval reads it as an empty object at null_pos, refused as a statement.
        assert_eq!(body_error("#include \"x.as\"\n a();"), "(unknown) : parse error Invalid Expression");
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
    fn expression_ids_are_unique_and_dense() {
        let m = parse(CH14_07);
        let mut ids = Vec::new();
        fn collect(e: &Expr, ids: &mut Vec<u32>) {
            ids.push(e.id.0);
            match &e.kind {
                ExprKind::Field(a, _) | ExprKind::Unary(_, a) | ExprKind::Paren(a) => collect(a, ids),
                ExprKind::Update { target, .. } => collect(target, ids),
                ExprKind::Index(a, b) | ExprKind::Binary(_, a, b) => {
                    collect(a, ids);
                    collect(b, ids);
                }
                ExprKind::Assign { target, value, .. } => {
                    collect(target, ids);
                    collect(value, ids);
                }
                ExprKind::Call(f, args) | ExprKind::New(f, args) => {
                    collect(f, ids);
                    args.iter().for_each(|a| collect(a, ids));
                }
                ExprKind::Array(items) | ExprKind::Sequence(items) => items.iter().for_each(|a| collect(a, ids)),
                ExprKind::Object(fields) => fields.iter().for_each(|(_, v)| collect(v, ids)),
                _ => {}
            }
        }
        fn walk_stmt(s: &Stmt, ids: &mut Vec<u32>) {
            match &s.kind {
                StmtKind::Var(d) => d.iter().filter_map(|d| d.init.as_ref()).for_each(|e| collect(e, ids)),
                StmtKind::Expr(e) | StmtKind::Return(Some(e)) => collect(e, ids),
                StmtKind::Block(b) => b.stmts.iter().for_each(|s| walk_stmt(s, ids)),
                StmtKind::For { init, cond, update, body } => {
                    match init {
                        Some(ForInit::Var(d)) => d.iter().filter_map(|d| d.init.as_ref()).for_each(|e| collect(e, ids)),
                        Some(ForInit::Exprs(e)) => e.iter().for_each(|e| collect(e, ids)),
                        None => {}
                    }
                    cond.iter().for_each(|e| collect(e, ids));
                    update.iter().for_each(|e| collect(e, ids));
                    walk_stmt(body, ids);
                }
                _ => {}
            }
        }
        for member in &m.class.members {
            match member {
                Member::Var(v) => v.init.iter().for_each(|e| collect(e, &mut ids)),
                Member::Function(f) => f.func.body.iter().flat_map(|b| &b.stmts).for_each(|s| walk_stmt(s, &mut ids)),
            }
        }
        assert!(ids.len() > 50);
        ids.sort_unstable();
        let expected: Vec<u32> = (0..ids.len() as u32).collect();
        assert_eq!(ids, expected);
    }

    fn member_error(members: &str) -> String {
        error_line(&format!("class A {{\n{members}\n}}"))
    }

    fn body_error(body: &str) -> String {
        error_line(&format!("class A {{\nfunction f() {{\n{body}\n}}\n}}"))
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

    #[test]
    fn duplicate_default_names_the_last_extra_default() {
        assert_eq!(
            body_error("switch (x) {\ndefault: a();\ndefault: b();\ndefault: c();\n}"),
            "A.as:6: characters 0-7 : parse error Duplicate default"
        );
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
}
