//! Expressions (MTASC's `parse_eval`), built and rearranged as MTASC builds them (see
//! the module's comment): `make_binop`, `make_unop` and their helpers.

use super::*;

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
pub(super) fn starts_expr(token: &TokenKind) -> bool {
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

impl Parser<'_> {
    pub(super) fn starts_expr(&self) -> bool {
        starts_expr(self.peek())
    }

    /// A whole expression. MTASC reads `a op rest` with `rest` a whole expression again
    /// and rearranges the tree by priority (`make_binop`); the operands and operators are
    /// read here in a loop and folded from the right the same way, so a long chain
    /// needs no deep recursion.
    pub(super) fn expr(&mut self) -> PResult<Expr> {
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

    /// `function (a:T, b):R body` — MTASC has no named function expressions. In frame
    /// code `function name(...)` starting a statement is a function statement (`stmt.rs`).
    pub(super) fn function_expr(&mut self) -> PResult<Expr> {
        let start = self.bump();
        let name = match self.peek() {
            TokenKind::Ident(_) if self.frame => Some(self.expect_ident()?.0),
            _ => None,
        };
        self.expect(&TokenKind::ParenOpen)?;
        let (params, _) = self.params()?;
        let ret = self.type_option()?;
        let body = self.body_block()?;
        let pos = start.union(body.pos);
        let func = Function { name, params, ret, body: Some(body), pos };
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
        let (fields, close) = self.comma_list(&TokenKind::BraceClose, |p| {
            let (key, _) = p.expect_name()?;
            p.expect(&TokenKind::Colon)?;
            Ok((key, p.expr()?))
        })?;
        Ok(self.node(ExprKind::Object(fields), open.union(close)))
    }

    /// `[a, b]`: no holes and no trailing comma, as in MTASC.
    fn array_literal(&mut self) -> PResult<Expr> {
        let open = self.bump();
        let (items, close) = self.comma_list(&TokenKind::BracketClose, Self::expr)?;
        Ok(self.node(ExprKind::Array(items), open.union(close)))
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
