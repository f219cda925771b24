//! Turns AS2 source text into tokens, the way MTASC's lexer does: byte positions, comments
//! dropped, `syntax error` diagnostics for bad characters, strings and comments.

use std::fmt;

use crate::ast::BinaryOp;
use crate::error::{Diagnostic, FileId, Phase, Pos};

/// Words the lexer never hands out as identifiers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keyword {
    Function,
    Class,
    Var,
    If,
    Else,
    While,
    Do,
    For,
    Break,
    Continue,
    Return,
    Interface,
    Extends,
    Implements,
    Import,
    Switch,
    Case,
    Default,
    Static,
    Intrinsic,
    Dynamic,
    Public,
    Private,
    Try,
    Catch,
    Finally,
    Throw,
    With,
    New,
    This,
    Delete,
    Typeof,
    InstanceOf,
    In,
    /// Flash 5's spelling of `&&`.
    And,
    /// Words MTASC reserves without giving them any meaning (`void`, Flash 4's `or`,
    /// `eq`, `lt`..., and `on`, `tellTarget`...): a program cannot use them as names.
    Void,
    Or,
    Eq,
    Ne,
    Not,
    Le,
    Lt,
    Ge,
    Gt,
    IfFrameLoaded,
    On,
    OnClipEvent,
    TellTarget,
}

const KEYWORDS: &[(&str, Keyword)] = &[
    ("function", Keyword::Function),
    ("class", Keyword::Class),
    ("var", Keyword::Var),
    ("if", Keyword::If),
    ("else", Keyword::Else),
    ("while", Keyword::While),
    ("do", Keyword::Do),
    ("for", Keyword::For),
    ("break", Keyword::Break),
    ("continue", Keyword::Continue),
    ("return", Keyword::Return),
    ("interface", Keyword::Interface),
    ("extends", Keyword::Extends),
    ("implements", Keyword::Implements),
    ("import", Keyword::Import),
    ("switch", Keyword::Switch),
    ("case", Keyword::Case),
    ("default", Keyword::Default),
    ("static", Keyword::Static),
    ("intrinsic", Keyword::Intrinsic),
    ("dynamic", Keyword::Dynamic),
    ("public", Keyword::Public),
    ("private", Keyword::Private),
    ("try", Keyword::Try),
    ("catch", Keyword::Catch),
    ("finally", Keyword::Finally),
    ("throw", Keyword::Throw),
    ("with", Keyword::With),
    ("new", Keyword::New),
    ("this", Keyword::This),
    ("delete", Keyword::Delete),
    ("typeof", Keyword::Typeof),
    ("instanceof", Keyword::InstanceOf),
    ("in", Keyword::In),
    ("and", Keyword::And),
    ("void", Keyword::Void),
    ("or", Keyword::Or),
    ("eq", Keyword::Eq),
    ("ne", Keyword::Ne),
    ("not", Keyword::Not),
    ("le", Keyword::Le),
    ("lt", Keyword::Lt),
    ("ge", Keyword::Ge),
    ("gt", Keyword::Gt),
    ("ifFrameLoaded", Keyword::IfFrameLoaded),
    ("on", Keyword::On),
    ("onClipEvent", Keyword::OnClipEvent),
    ("tellTarget", Keyword::TellTarget),
];

/// Which entries of a table of spellings start with a given ASCII byte: bit `i` of
/// `index[b]` is set when entry `i` starts with `b`. The lexer looks at a handful of
/// candidates instead of the whole table (a table may have at most 64 entries).
const fn first_byte_index<T>(table: &[(&str, T)]) -> [u64; 128] {
    assert!(table.len() <= 64);
    let mut index = [0u64; 128];
    let mut i = 0;
    while i < table.len() {
        let first = table[i].0.as_bytes()[0];
        assert!(first < 128);
        index[first as usize] |= 1 << i;
        i += 1;
    }
    index
}

/// The entries (in table order) whose spelling starts with `first`.
fn by_first_byte(index: &[u64; 128], first: u8) -> impl Iterator<Item = usize> {
    let mut candidates = index.get(usize::from(first)).copied().unwrap_or(0);
    std::iter::from_fn(move || {
        if candidates == 0 {
            return None;
        }
        let i = candidates.trailing_zeros() as usize;
        candidates &= candidates - 1;
        Some(i)
    })
}

const KEYWORDS_BY_FIRST_BYTE: [u64; 128] = first_byte_index(KEYWORDS);

impl Keyword {
    pub fn from_word(word: &str) -> Option<Keyword> {
        let first = *word.as_bytes().first()?;
        by_first_byte(&KEYWORDS_BY_FIRST_BYTE, first).map(|i| KEYWORDS[i]).find(|(w, _)| *w == word).map(|(_, k)| k)
    }

    pub fn as_str(self) -> &'static str {
        KEYWORDS.iter().find(|(_, k)| *k == self).map(|(w, _)| *w).unwrap_or("")
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum TokenKind {
    Eof,
    Ident(String),
    Keyword(Keyword),
    /// A decimal or `0x` integer, as written.
    Int(String),
    /// A number with a fraction or an exponent, as written.
    Float(String),
    /// The text between the quotes, escapes as written: MTASC prints it so in
    /// `Unexpected "..."`, and resolves the escapes only when it generates code
    /// ([`unescape`]).
    Str(String),
    /// A binary operator other than assignment.
    Binop(BinaryOp),
    /// `=` (`None`) or a compound assignment such as `+=`.
    Assign(Option<BinaryOp>),
    Increment,
    Decrement,
    /// `!`
    Not,
    /// `~`
    BitNot,
    Semicolon,
    Comma,
    BraceOpen,
    BraceClose,
    BracketOpen,
    BracketClose,
    ParenOpen,
    ParenClose,
    Dot,
    Colon,
    Question,
    /// `#`, only meaningful in `#include`.
    Sharp,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub pos: Pos,
}

/// MTASC's spelling of an operator (`s_binop`).
pub fn binop_str(op: BinaryOp) -> &'static str {
    use BinaryOp::*;
    match op {
        Add => "+",
        Sub => "-",
        Mul => "*",
        Div => "/",
        Mod => "%",
        Shl => "<<",
        Shr => ">>",
        UShr => ">>>",
        BitAnd => "&",
        BitOr => "|",
        BitXor => "^",
        Eq => "==",
        NotEq => "!=",
        StrictEq => "===",
        StrictNotEq => "!==",
        Lt => "<",
        LtEq => "<=",
        Gt => ">",
        GtEq => ">=",
        And => "&&",
        Or => "||",
        InstanceOf => "instanceof",
        In => "in",
    }
}

/// MTASC escapes only these three characters when it prints a string token.
fn escape_for_message(raw: &str) -> String {
    let mut s = String::with_capacity(raw.len());
    for c in raw.chars() {
        match c {
            '\n' => s.push_str("\\n"),
            '\t' => s.push_str("\\t"),
            '\r' => s.push_str("\\r"),
            c => s.push(c),
        }
    }
    s
}

/// Prints a token the way MTASC's `s_token` does, for `Unexpected <token>`.
impl fmt::Display for TokenKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use TokenKind::*;
        match self {
            Eof => f.write_str("<end of file>"),
            Ident(s) | Int(s) | Float(s) => f.write_str(s),
            Keyword(k) => f.write_str(k.as_str()),
            Str(raw) => write!(f, "\"{}\"", escape_for_message(raw)),
            Binop(op) => f.write_str(binop_str(*op)),
            Assign(None) => f.write_str("="),
            Assign(Some(op)) => write!(f, "{}=", binop_str(*op)),
            Increment => f.write_str("++"),
            Decrement => f.write_str("--"),
            Not => f.write_str("!"),
            BitNot => f.write_str("~"),
            Semicolon => f.write_str(";"),
            Comma => f.write_str(","),
            BraceOpen => f.write_str("{"),
            BraceClose => f.write_str("}"),
            BracketOpen => f.write_str("["),
            BracketClose => f.write_str("]"),
            ParenOpen => f.write_str("("),
            ParenClose => f.write_str(")"),
            Dot => f.write_str("."),
            Colon => f.write_str(":"),
            Question => f.write_str("?"),
            Sharp => f.write_str("#"),
        }
    }
}

/// Operators by spelling, longest first so that the first match is the longest one.
const OPERATORS: &[(&str, TokenKind)] = &[
    (">>>=", TokenKind::Assign(Some(BinaryOp::UShr))),
    ("===", TokenKind::Binop(BinaryOp::StrictEq)),
    ("!==", TokenKind::Binop(BinaryOp::StrictNotEq)),
    ("<<=", TokenKind::Assign(Some(BinaryOp::Shl))),
    (">>=", TokenKind::Assign(Some(BinaryOp::Shr))),
    (">>>", TokenKind::Binop(BinaryOp::UShr)),
    ("++", TokenKind::Increment),
    ("--", TokenKind::Decrement),
    ("%=", TokenKind::Assign(Some(BinaryOp::Mod))),
    ("&=", TokenKind::Assign(Some(BinaryOp::BitAnd))),
    ("|=", TokenKind::Assign(Some(BinaryOp::BitOr))),
    ("^=", TokenKind::Assign(Some(BinaryOp::BitXor))),
    ("+=", TokenKind::Assign(Some(BinaryOp::Add))),
    ("-=", TokenKind::Assign(Some(BinaryOp::Sub))),
    ("*=", TokenKind::Assign(Some(BinaryOp::Mul))),
    ("/=", TokenKind::Assign(Some(BinaryOp::Div))),
    ("==", TokenKind::Binop(BinaryOp::Eq)),
    ("!=", TokenKind::Binop(BinaryOp::NotEq)),
    ("<=", TokenKind::Binop(BinaryOp::LtEq)),
    (">=", TokenKind::Binop(BinaryOp::GtEq)),
    ("&&", TokenKind::Binop(BinaryOp::And)),
    ("||", TokenKind::Binop(BinaryOp::Or)),
    ("<<", TokenKind::Binop(BinaryOp::Shl)),
    (">>", TokenKind::Binop(BinaryOp::Shr)),
    ("~", TokenKind::BitNot),
    ("!", TokenKind::Not),
    ("<", TokenKind::Binop(BinaryOp::Lt)),
    (">", TokenKind::Binop(BinaryOp::Gt)),
    (";", TokenKind::Semicolon),
    (":", TokenKind::Colon),
    (",", TokenKind::Comma),
    (".", TokenKind::Dot),
    ("%", TokenKind::Binop(BinaryOp::Mod)),
    ("&", TokenKind::Binop(BinaryOp::BitAnd)),
    ("|", TokenKind::Binop(BinaryOp::BitOr)),
    ("^", TokenKind::Binop(BinaryOp::BitXor)),
    ("+", TokenKind::Binop(BinaryOp::Add)),
    ("*", TokenKind::Binop(BinaryOp::Mul)),
    ("/", TokenKind::Binop(BinaryOp::Div)),
    ("-", TokenKind::Binop(BinaryOp::Sub)),
    ("=", TokenKind::Assign(None)),
    ("[", TokenKind::BracketOpen),
    ("]", TokenKind::BracketClose),
    ("{", TokenKind::BraceOpen),
    ("}", TokenKind::BraceClose),
    ("(", TokenKind::ParenOpen),
    (")", TokenKind::ParenClose),
    ("?", TokenKind::Question),
    ("#", TokenKind::Sharp),
];

const OPERATORS_BY_FIRST_BYTE: [u64; 128] = first_byte_index(OPERATORS);

const UTF8_BOM: &[u8] = b"\xEF\xBB\xBF";

const fn is_ident_start(b: u8) -> bool {
    b == b'_' || b == b'$' || b.is_ascii_alphabetic()
}

/// Bytes that may continue an identifier, as a table: the lexer asks once per byte.
const IDENT_CHAR: [bool; 256] = {
    let mut table = [false; 256];
    let mut b = 0;
    while b < 256 {
        let byte = b as u8;
        table[b] = is_ident_start(byte) || byte.is_ascii_digit();
        b += 1;
    }
    table
};

fn is_ident_char(b: u8) -> bool {
    IDENT_CHAR[usize::from(b)]
}

/// Hands out one token at a time, as the parser asks for them: like MTASC's, it never
/// looks further, so a bad character is an error only once the parser has got there.
pub struct Lexer<'a> {
    file: FileId,
    text: &'a str,
    bytes: &'a [u8],
    at: usize,
}

/// All tokens of a file, comments and blanks dropped, ending with one `Eof` token.
pub fn tokenize(file: FileId, text: &str) -> Result<Vec<Token>, Diagnostic> {
    let mut lexer = Lexer::new(file, text);
    let mut tokens = Vec::with_capacity(text.len() / 4 + 1);
    loop {
        let token = lexer.next_token()?;
        let done = token.kind == TokenKind::Eof;
        tokens.push(token);
        if done {
            return Ok(tokens);
        }
    }
}

impl<'a> Lexer<'a> {
    pub fn new(file: FileId, text: &'a str) -> Lexer<'a> {
        Lexer { file, text, bytes: text.as_bytes(), at: 0 }
    }

    fn pos(&self, min: usize, max: usize) -> Pos {
        Pos::new(self.file, min, max)
    }

    /// Lexer errors point at one character, like MTASC's (`pmin = pmax`).
    fn error(&self, at: usize, message: impl Into<String>) -> Diagnostic {
        Diagnostic::error(Phase::Syntax, self.pos(at, at), message)
    }

    fn peek_at(&self, offset: usize) -> Option<u8> {
        self.bytes.get(self.at + offset).copied()
    }

    fn rest(&self) -> &'a [u8] {
        &self.bytes[self.at..]
    }

    fn token(&self, kind: TokenKind, start: usize) -> Token {
        Token { kind, pos: self.pos(start, self.at) }
    }

    /// The next token; at the end, `Eof` every time.
    pub fn next_token(&mut self) -> Result<Token, Diagnostic> {
        self.skip_blanks_and_comments()?;
        let start = self.at;
        let Some(b) = self.peek_at(0) else {
            return Ok(self.token(TokenKind::Eof, start));
        };
        if b.is_ascii_digit() || (b == b'.' && self.peek_at(1).is_some_and(|c| c.is_ascii_digit())) {
            return Ok(self.number());
        }
        if is_ident_start(b) {
            return Ok(self.word());
        }
        if b == b'"' || b == b'\'' {
            return self.string(b);
        }
        for (spelling, kind) in by_first_byte(&OPERATORS_BY_FIRST_BYTE, b).map(|i| &OPERATORS[i]) {
            if self.rest().starts_with(spelling.as_bytes()) {
                self.at += spelling.len();
                return Ok(self.token(kind.clone(), start));
            }
        }
        Err(self.error(start, invalid_character(b)))
    }

    fn skip_blanks_and_comments(&mut self) -> Result<(), Diagnostic> {
        loop {
            match self.peek_at(0) {
                Some(b' ' | b'\t' | b'\n' | b'\r') => self.at += 1,
                Some(0xEF) if self.rest().starts_with(UTF8_BOM) => self.at += UTF8_BOM.len(),
                Some(b'/') if self.peek_at(1) == Some(b'/') => self.skip_line_comment(),
                Some(b'/') if self.peek_at(1) == Some(b'*') => self.skip_block_comment()?,
                _ => return Ok(()),
            }
        }
    }

    fn skip_line_comment(&mut self) {
        let rest = self.rest();
        self.at += rest.iter().position(|&b| b == b'\n' || b == b'\r').unwrap_or(rest.len());
    }

    fn skip_block_comment(&mut self) -> Result<(), Diagnostic> {
        let start = self.at;
        match self.text[start + 2..].find("*/") {
            Some(length) => {
                self.at = start + 2 + length + 2;
                Ok(())
            }
            None => {
                self.at = self.bytes.len();
                Err(self.error(start, "Unclosed comment"))
            }
        }
    }

    fn skip_digits(&mut self, hex: bool) -> usize {
        let from = self.at;
        while let Some(b) = self.peek_at(0) {
            if b.is_ascii_digit() || (hex && b.is_ascii_hexdigit()) {
                self.at += 1;
            } else {
                break;
            }
        }
        self.at - from
    }

    /// Longest match over MTASC's number forms: `0x1F`, `12`, `1.`, `1.5`, `.5`, `1.5e-3`.
    fn number(&mut self) -> Token {
        let start = self.at;
        // Only a lower-case `0x` starts a hex number in MTASC.
        if self.rest().starts_with(b"0x") && self.peek_at(2).is_some_and(|b| b.is_ascii_hexdigit()) {
            self.at += 2;
            self.skip_digits(true);
            return self.token(TokenKind::Int(self.text[start..self.at].to_string()), start);
        }
        let mut is_float = false;
        self.skip_digits(false);
        if self.peek_at(0) == Some(b'.') {
            self.at += 1;
            self.skip_digits(false);
            is_float = true;
        }
        if self.skip_exponent() {
            is_float = true;
        }
        let text = self.text[start..self.at].to_string();
        let kind = if is_float { TokenKind::Float(text) } else { TokenKind::Int(text) };
        self.token(kind, start)
    }

    /// `e5`, `E+5`, `e-5`: taken only when digits follow, else the `e` starts an identifier.
    fn skip_exponent(&mut self) -> bool {
        if !matches!(self.peek_at(0), Some(b'e' | b'E')) {
            return false;
        }
        let sign = usize::from(matches!(self.peek_at(1), Some(b'+' | b'-')));
        if !self.peek_at(1 + sign).is_some_and(|b| b.is_ascii_digit()) {
            return false;
        }
        self.at += 1 + sign;
        self.skip_digits(false);
        true
    }

    fn word(&mut self) -> Token {
        let start = self.at;
        let rest = self.rest();
        self.at += rest.iter().position(|&b| !is_ident_char(b)).unwrap_or(rest.len());
        let word = &self.text[start..self.at];
        let kind = match Keyword::from_word(word) {
            Some(k) => TokenKind::Keyword(k),
            None => TokenKind::Ident(word.to_string()),
        };
        self.token(kind, start)
    }

    /// A string in either quote; it may span lines. `\` takes the next character along,
    /// so an escaped quote does not end it.
    fn string(&mut self, quote: u8) -> Result<Token, Diagnostic> {
        let start = self.at;
        self.at += 1;
        let content_start = self.at;
        loop {
            match self.peek_at(0) {
                None => return Err(self.error(start, "Unterminated string")),
                Some(b'\\') => self.at += if self.peek_at(1).is_some() { 2 } else { 1 },
                Some(b) if b == quote => break,
                Some(_) => self.at += 1,
            }
        }
        // Both ends sit next to an ASCII quote, so they are char boundaries.
        let raw = self.text.get(content_start..self.at).unwrap_or("").to_string();
        self.at += 1;
        Ok(self.token(TokenKind::Str(raw), start))
    }
}

/// MTASC's message for a character it cannot take, in a token or in a string's escape.
pub fn invalid_character(b: u8) -> String {
    if b > 32 && b < 128 {
        format!("Invalid character '{}'", b as char)
    } else {
        format!("Invalid character 0x{b:02X}")
    }
}

/// A string's escapes resolved by MTASC's rules (its code generator's `unescape_chars`):
/// `\b \f \n \r \t \" \' \\`, three octal digits from `\0`-`\3`, `\xHH`, `\uHHHH`
/// (written as UTF-8). Any other escape is an error, `Invalid character` naming the byte
/// after the backslash: `Err` carries that byte, and the value read up to it.
pub fn unescape(raw: &str) -> Result<String, (u8, String)> {
    let bytes = raw.as_bytes();
    let mut out: Vec<u8> = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        i += 1;
        if b != b'\\' {
            out.push(b);
            continue;
        }
        // A backslash ending the string stands for nothing.
        let Some(&c) = bytes.get(i) else { break };
        let digits = |from: usize, len: usize, radix: u32| {
            raw.get(from..from + len)
                .filter(|d| d.bytes().all(|x| (x as char).is_digit(radix)))
                .and_then(|d| u32::from_str_radix(d, radix).ok())
        };
        let (taken, value) = match c {
            b'b' => (1, Some(0x08)),
            b'f' => (1, Some(0x0C)),
            b'n' => (1, Some(u32::from(b'\n'))),
            b'r' => (1, Some(u32::from(b'\r'))),
            b't' => (1, Some(u32::from(b'\t'))),
            b'"' | b'\'' | b'\\' => (1, Some(u32::from(c))),
            b'0'..=b'3' => (3, digits(i, 3, 8)),
            b'x' => (3, digits(i + 1, 2, 16)),
            b'u' => (5, digits(i + 1, 4, 16)),
            _ => (1, None),
        };
        let Some(value) = value else {
            return Err((c, String::from_utf8_lossy(&out).into_owned()));
        };
        // MTASC writes `\xE9` as the byte itself, not UTF-8; a byte above 0x7F is kept
        // here as the character of that code, the one text the SWF can hold.
        let ch = char::from_u32(value).unwrap_or(char::REPLACEMENT_CHARACTER);
        out.extend_from_slice(ch.encode_utf8(&mut [0; 4]).as_bytes());
        i += taken;
    }
    Ok(String::from_utf8_lossy(&out).into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::{PosStyle, SourceFile, SourceMap};

    fn kinds(text: &str) -> Vec<TokenKind> {
        tokenize(FileId(0), text).unwrap().into_iter().map(|t| t.kind).collect()
    }

    fn error_line(text: &str) -> String {
        let mut map = SourceMap::default();
        let id = map.add(SourceFile::new("A.as", text.to_string()));
        let d = tokenize(id, text).unwrap_err();
        map.render(&d, PosStyle::Java)
    }

    fn ident(s: &str) -> TokenKind {
        TokenKind::Ident(s.to_string())
    }

    fn string(raw: &str) -> TokenKind {
        TokenKind::Str(raw.to_string())
    }

    #[test]
    fn words_numbers_and_punctuation() {
        assert_eq!(
            kinds("var segLength:Number = 60;"),
            vec![
                TokenKind::Keyword(Keyword::Var),
                ident("segLength"),
                TokenKind::Colon,
                ident("Number"),
                TokenKind::Assign(None),
                TokenKind::Int("60".into()),
                TokenKind::Semicolon,
                TokenKind::Eof,
            ]
        );
    }

    #[test]
    fn identifiers_may_hold_dollar_and_underscore() {
        assert_eq!(kinds("_x $a a$1"), vec![ident("_x"), ident("$a"), ident("a$1"), TokenKind::Eof]);
    }

    #[test]
    fn number_forms() {
        assert_eq!(
            kinds("0xFF 12 1. 1.5 .5 1e3 2.5E-3 1e 0x 0X1"),
            vec![
                TokenKind::Int("0xFF".into()),
                TokenKind::Int("12".into()),
                TokenKind::Float("1.".into()),
                TokenKind::Float("1.5".into()),
                TokenKind::Float(".5".into()),
                TokenKind::Float("1e3".into()),
                TokenKind::Float("2.5E-3".into()),
                TokenKind::Int("1".into()),
                ident("e"),
                TokenKind::Int("0".into()),
                ident("x"),
                TokenKind::Int("0".into()),
                ident("X1"),
                TokenKind::Eof,
            ]
        );
    }

    #[test]
    fn longest_operator_wins() {
        assert_eq!(
            kinds(">>>= >>> >> >>= === !== == = ! !="),
            vec![
                TokenKind::Assign(Some(BinaryOp::UShr)),
                TokenKind::Binop(BinaryOp::UShr),
                TokenKind::Binop(BinaryOp::Shr),
                TokenKind::Assign(Some(BinaryOp::Shr)),
                TokenKind::Binop(BinaryOp::StrictEq),
                TokenKind::Binop(BinaryOp::StrictNotEq),
                TokenKind::Binop(BinaryOp::Eq),
                TokenKind::Assign(None),
                TokenKind::Not,
                TokenKind::Binop(BinaryOp::NotEq),
                TokenKind::Eof,
            ]
        );
    }

    #[test]
    fn comments_and_bom_are_skipped() {
        assert_eq!(
            kinds("\u{FEFF}a // one\r\n/* two\n * lines */ b"),
            vec![ident("a"), ident("b"), TokenKind::Eof]
        );
    }

    #[test]
    fn strings_keep_their_escapes_as_written() {
        assert_eq!(
            kinds(r#""a\n\"b" 'it\'s' "\\""#),
            vec![string(r#"a\n\"b"#), string(r"it\'s"), string(r"\\"), TokenKind::Eof]
        );
    }

    #[test]
    fn escapes_resolve_by_mtasc_rules() {
        assert_eq!(unescape(r#"a\n\t\r\\\"\'"#), Ok("a\n\t\r\\\"'".to_string()));
        assert_eq!(unescape(r"\b\f"), Ok("\u{8}\u{c}".to_string()));
        assert_eq!(unescape(r"\x41\u00e9\101\0123"), Ok("A\u{e9}A\n3".to_string()));
        assert_eq!(unescape("end\\"), Ok("end".to_string()));
        assert_eq!(unescape(r"C:\temp\q"), Err((b'q', "C:\temp".to_string())));
        assert_eq!(unescape(r"\x4"), Err((b'x', String::new())));
        assert_eq!(unescape(r"\u12G4"), Err((b'u', String::new())));
        assert_eq!(unescape(r"\08"), Err((b'0', String::new())));
        assert_eq!(unescape(r"\4"), Err((b'4', String::new())));
    }

    #[test]
    fn strings_may_span_lines() {
        assert_eq!(kinds("\"a\nb\""), vec![string("a\nb"), TokenKind::Eof]);
    }

    #[test]
    fn positions_are_byte_ranges() {
        let tokens = tokenize(FileId(0), "ab  \"cd\"").unwrap();
        assert_eq!((tokens[0].pos.min, tokens[0].pos.max), (0, 2));
        assert_eq!((tokens[1].pos.min, tokens[1].pos.max), (4, 8));
        assert_eq!((tokens[2].pos.min, tokens[2].pos.max), (8, 8));
    }

    #[test]
    fn tokens_print_like_mtasc() {
        let printed: Vec<String> = kinds("a 1.5 'x\ty' >>>= instanceof ++ ;").iter().map(|k| k.to_string()).collect();
        assert_eq!(printed, vec!["a", "1.5", "\"x\\ty\"", ">>>=", "instanceof", "++", ";", "<end of file>"]);
    }

    #[test]
    fn every_spelling_of_the_tables_lexes_to_its_entry() {
        for (word, keyword) in KEYWORDS {
            assert_eq!(kinds(word), vec![TokenKind::Keyword(*keyword), TokenKind::Eof], "keyword {word}");
        }
        for (spelling, kind) in OPERATORS {
            assert_eq!(kinds(spelling), vec![kind.clone(), TokenKind::Eof], "operator {spelling}");
        }
        // Sharing a first byte (or a prefix) with a keyword does not make a keyword.
        assert_eq!(kinds("i functions n tellTargets"), vec![ident("i"), ident("functions"), ident("n"), ident("tellTargets"), TokenKind::Eof]);
    }

    #[test]
    fn reserved_words_are_keywords() {
        assert_eq!(
            kinds("void or on tellTarget add"),
            vec![
                TokenKind::Keyword(Keyword::Void),
                TokenKind::Keyword(Keyword::Or),
                TokenKind::Keyword(Keyword::On),
                TokenKind::Keyword(Keyword::TellTarget),
                ident("add"),
                TokenKind::Eof,
            ]
        );
    }

    #[test]
    fn invalid_character_in_source() {
        assert_eq!(error_line("class A {\n  @x\n}"), "A.as:2: character 2 : syntax error Invalid character '@'");
    }

    #[test]
    fn invalid_control_or_non_ascii_character() {
        assert_eq!(error_line("a\u{0c}"), "A.as:1: character 1 : syntax error Invalid character 0x0C");
        assert_eq!(error_line("é"), "A.as:1: character 0 : syntax error Invalid character 0xC3");
    }

    #[test]
    fn unterminated_string() {
        assert_eq!(error_line("var s = \"abc\n"), "A.as:1: character 8 : syntax error Unterminated string");
        assert_eq!(error_line("var s = 'abc\\'"), "A.as:1: character 8 : syntax error Unterminated string");
    }

    #[test]
    fn unclosed_comment() {
        assert_eq!(error_line("a\n  /* never\nclosed"), "A.as:2: character 2 : syntax error Unclosed comment");
    }
}
