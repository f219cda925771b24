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
//!
//! A file for each part of MTASC's `parser.ml`: `decl` reads the file level and class
//! members, `stmt` statements (`parse_expr`), `expr` expressions (`parse_eval`), and
//! `check` runs MTASC's check of the statements once a file is parsed; this file holds
//! the entry points and the parser's access to tokens.

mod check;
mod decl;
mod expr;
mod stmt;
#[cfg(test)]
mod tests;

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
        let checked = parsed.and_then(|module| check::check_module(&module).map(|()| module));
        (checked, warnings)
    })
}

/// Parses a frame's script (`-timeline`, see `timeline.rs`): imports and statements, then
/// MTASC's check of the statements. A class there is refused as the Flash 8 IDE refused it.
pub fn parse_frame(file: FileId, text: &str) -> (Result<FrameCode, Diagnostic>, Vec<Diagnostic>) {
    crate::stack::deep(move || {
        let mut parser = Parser::new(file, text);
        parser.frame = true;
        let parsed = parser.frame_code(text.len());
        let warnings = std::mem::take(&mut parser.warnings);
        if let Some(error) = parser.lex_error.take() {
            return (Err(error), warnings);
        }
        let checked = parsed.and_then(|code| check::check_frame(&code).map(|()| code));
        (checked, warnings)
    })
}

/// Nesting deeper than this is refused with a diagnostic rather than risking the stack
/// (`stack::deep` holds this many levels of the largest frames).
const MAX_DEPTH: u32 = 256;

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
    /// Parsing frame code, where `function name(...) {...}` is a function statement.
    frame: bool,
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
            frame: false,
        };
        parser.advance();
        parser
    }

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

    /// Items separated by commas, through `close`, whose position is returned: no trailing
    /// comma. MTASC's `parse_args`, `parse_field_list` and `parse_array` each have this shape.
    fn comma_list<T>(&mut self, end: &TokenKind, mut item: impl FnMut(&mut Self) -> PResult<T>) -> PResult<(Vec<T>, Pos)> {
        let mut items = Vec::new();
        if let Some(close) = self.eat(end) {
            return Ok((items, close));
        }
        loop {
            items.push(item(self)?);
            if let Some(close) = self.eat(end) {
                return Ok((items, close));
            }
            self.expect(&TokenKind::Comma)?;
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
}
