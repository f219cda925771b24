//! Statements (MTASC's `parse_expr`).

use super::*;

impl Parser<'_> {
    pub(super) fn starts_statement(&self) -> bool {
        use Keyword::*;
        match self.peek() {
            TokenKind::BraceOpen => true,
            TokenKind::Keyword(For | If | Return | Break | Continue | While | Do | Switch | Var | Try | With) => true,
            _ => self.starts_expr(),
        }
    }

    fn stmt(&self, kind: StmtKind, pos: Pos) -> Stmt {
        Stmt { kind, pos }
    }

    pub(super) fn statement(&mut self) -> PResult<Stmt> {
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
                let (cond, body, pos) = self.keyword_expr_statement(Self::statement_or_empty)?;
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
                let (object, body, pos) = self.keyword_expr_statement(Self::statement)?;
                Ok(self.stmt(StmtKind::With { object, body: Box::new(body) }, pos))
            }
            // Frame code: `function name(...) {...}` declares `name` (timeline.rs).
            TokenKind::Keyword(Function) if self.frame => {
                let Expr { id, kind, pos } = self.function_expr()?;
                match kind {
                    ExprKind::Function(f) if f.name.is_some() => Ok(self.stmt(StmtKind::Function(*f), pos)),
                    kind => Ok(expression_statement(Expr { id, kind, pos }, pos)),
                }
            }
            _ if self.starts_expr() => {
                let e = self.expr()?;
                let pos = e.pos;
                Ok(expression_statement(e, pos))
            }
            _ => Err(self.unexpected()),
        }
    }

    /// `keyword expression statement`, the start of `if`, `while` and `with` (MTASC's
    /// `'(Kwd k,p1); v = parse_eval; e = parse_expr_opt` or `parse_expr`): the expression,
    /// the statement `body` reads, and their position from the keyword through the statement.
    fn keyword_expr_statement(&mut self, body: fn(&mut Self) -> PResult<Stmt>) -> PResult<(Expr, Stmt, Pos)> {
        let start = self.bump();
        let head = self.expr()?;
        let body = body(self)?;
        let pos = start.union(body.pos);
        Ok((head, body, pos))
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
    pub(super) fn body_block(&mut self) -> PResult<Block> {
        let stmt = self.statement()?;
        Ok(match stmt.kind {
            StmtKind::Block(block) => block,
            _ => Block { pos: stmt.pos, stmts: vec![stmt] },
        })
    }

    fn if_statement(&mut self) -> PResult<Stmt> {
        let (cond, then, mut pos) = self.keyword_expr_statement(Self::statement_or_empty)?;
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
