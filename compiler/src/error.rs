//! Source positions and diagnostics, printed the way MTASC prints them:
//! `<file>:<line>: characters <a>-<b> : <kind> <message>`.

use std::borrow::Cow;
use std::fmt;
use std::sync::OnceLock;

/// Index of a file in a [`SourceMap`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// A byte range in one source file; `max` is exclusive (MTASC's `pmin`/`pmax`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Pos {
    pub file: FileId,
    pub min: u32,
    pub max: u32,
}

impl Pos {
    pub fn new(file: FileId, min: usize, max: usize) -> Pos {
        Pos { file, min: min as u32, max: max as u32 }
    }

    /// MTASC's `null_pos`: no place in the file, printed `(unknown)`. `#include` in an
    /// expression gives one.
    pub fn unknown(file: FileId) -> Pos {
        Pos { file, min: u32::MAX, max: u32::MAX }
    }

    pub fn is_unknown(self) -> bool {
        self.min == u32::MAX
    }

    /// The smallest range covering both (same file assumed); unknown if either is, as
    /// in MTASC.
    pub fn union(self, other: Pos) -> Pos {
        if self.is_unknown() || other.is_unknown() {
            return Pos::unknown(self.file);
        }
        Pos { file: self.file, min: self.min.min(other.min), max: self.max.max(other.max) }
    }
}

/// Which phase rejected the input; MTASC prints this word before the message.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Syntax,
    Parse,
    Type,
    /// Messages MTASC prints without a phase word (`Main entry point not found`, ...).
    Plain,
}

impl Phase {
    fn word(self) -> &'static str {
        match self {
            Phase::Syntax => "syntax error ",
            Phase::Parse => "parse error ",
            Phase::Type => "type error ",
            Phase::Plain => "",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub phase: Phase,
    pub message: String,
    pub pos: Option<Pos>,
    pub warning: bool,
}

impl Diagnostic {
    pub fn error(phase: Phase, pos: Pos, message: impl Into<String>) -> Diagnostic {
        Diagnostic { phase, message: message.into(), pos: Some(pos), warning: false }
    }
    pub fn warning(phase: Phase, pos: Pos, message: impl Into<String>) -> Diagnostic {
        Diagnostic { phase, message: message.into(), pos: Some(pos), warning: true }
    }
    /// An error with no position (command line, missing files, ...).
    pub fn plain(message: impl Into<String>) -> Diagnostic {
        Diagnostic { phase: Phase::Plain, message: message.into(), pos: None, warning: false }
    }
}

/// How positions are printed: MTASC's default `file:line:` or `-msvc`'s `file(line):`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PosStyle {
    #[default]
    Java,
    Msvc,
}

pub struct SourceFile {
    /// The path as MTASC would print it (as found on the class path or given on the command line).
    pub path: String,
    /// Borrowed for a file embedded in the compiler (the std), which is not copied.
    pub text: Cow<'static, str>,
    /// Byte offset of the start of each line, counted when a position in the file is
    /// first printed: most files read (the std's) never have one printed.
    line_starts: OnceLock<Vec<usize>>,
}

impl SourceFile {
    pub fn new(path: impl Into<String>, text: impl Into<Cow<'static, str>>) -> SourceFile {
        SourceFile { path: path.into(), text: text.into(), line_starts: OnceLock::new() }
    }

    fn line_starts(&self) -> &[usize] {
        self.line_starts.get_or_init(|| {
            // As MTASC's lexer: `\r\n`, `\n` and a lone `\r` (old Mac files) each end a line.
            let bytes = self.text.as_bytes();
            let mut line_starts = vec![0];
            for (i, &b) in bytes.iter().enumerate() {
                if b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n')) {
                    line_starts.push(i + 1);
                }
            }
            line_starts
        })
    }

    /// 1-based line and 0-based byte column of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let line_starts = self.line_starts();
        let line = match line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        (line + 1, offset - line_starts[line])
    }
}

/// Every source file the compiler has read, so that positions can be printed.
#[derive(Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn add(&mut self, file: SourceFile) -> FileId {
        self.files.push(file);
        FileId(self.files.len() as u32 - 1)
    }

    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    /// MTASC's position text: `file:3: characters 4-9`, `file:3: character 4`, or
    /// `file:3: lines 3-7` when the range spans lines.
    pub fn describe(&self, pos: Pos, style: PosStyle) -> String {
        if pos.is_unknown() {
            return "(unknown)".to_string();
        }
        let file = self.get(pos.file);
        let (l1, c1) = file.line_col(pos.min as usize);
        let (l2, c2) = file.line_col(pos.max as usize);
        describe_at(&file.path, style, (l1, c1), (l2, c2))
    }

    /// A position as MTASC prints it for a warning raised while its file is being parsed,
    /// before the file's line ends are recorded: line 1, offsets from the file's start.
    fn describe_unlined(&self, pos: Pos, style: PosStyle) -> String {
        if pos.is_unknown() {
            return "(unknown)".to_string();
        }
        describe_at(&self.get(pos.file).path, style, (1, pos.min as usize), (1, pos.max as usize))
    }

    /// The whole line MTASC writes to stderr for a diagnostic. Warnings carry no phase
    /// word: MTASC prints `file:1: characters 0-5 : Warning import not used`, and
    /// `Warning : package a/b not found` when there is no position.
    pub fn render(&self, d: &Diagnostic, style: PosStyle) -> String {
        match (d.pos, d.warning) {
            (Some(p), true) if d.phase == Phase::Parse => format!("{} : Warning {}", self.describe_unlined(p, style), d.message),
            (Some(p), true) => format!("{} : Warning {}", self.describe(p, style), d.message),
            (None, true) => format!("Warning : {}", d.message),
            (Some(p), false) => format!("{} : {}{}", self.describe(p, style), d.phase.word(), d.message),
            (None, false) => format!("{}{}", d.phase.word(), d.message),
        }
    }
}

/// `file:3: characters 4-9`, `file:3: character 4`, or `file:3: lines 3-7`, from the
/// (line, column) of each end.
fn describe_at(path: &str, style: PosStyle, (l1, c1): (usize, usize), (l2, c2): (usize, usize)) -> String {
    let head = match style {
        PosStyle::Java => format!("{path}:{l1}:"),
        PosStyle::Msvc => format!("{path}({l1}):"),
    };
    if l1 != l2 {
        format!("{head} lines {l1}-{l2}")
    } else if c1 == c2 {
        format!("{head} character {c1}")
    } else {
        format!("{head} characters {c1}-{c2}")
    }
}

impl fmt::Display for Phase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.word().trim_end())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_print_like_mtasc() {
        let mut map = SourceMap::default();
        let id = map.add(SourceFile::new("A.as", "class A {\n  var x = ;\n}\n"));
        let at = |a, b| Pos::new(id, a, b);
        assert_eq!(map.describe(at(18, 19), PosStyle::Java), "A.as:2: characters 8-9");
        assert_eq!(map.describe(at(18, 18), PosStyle::Java), "A.as:2: character 8");
        assert_eq!(map.describe(at(0, 21), PosStyle::Java), "A.as:1: lines 1-2");
        assert_eq!(map.describe(at(18, 19), PosStyle::Msvc), "A.as(2): characters 8-9");
        assert_eq!(map.describe(Pos::unknown(id).union(at(0, 1)), PosStyle::Java), "(unknown)");
        let d = Diagnostic::error(Phase::Parse, at(18, 19), "Unexpected ;");
        assert_eq!(map.render(&d, PosStyle::Java), "A.as:2: characters 8-9 : parse error Unexpected ;");
        let w = Diagnostic::warning(Phase::Type, at(18, 19), "import not used");
        assert_eq!(map.render(&w, PosStyle::Java), "A.as:2: characters 8-9 : Warning import not used");
        // Raised while parsing: MTASC has no line ends of the file yet.
        let w = Diagnostic::warning(Phase::Parse, at(18, 19), "unsupported #include");
        assert_eq!(map.render(&w, PosStyle::Java), "A.as:1: characters 18-19 : Warning unsupported #include");
        let w = Diagnostic { warning: true, ..Diagnostic::plain("package a/b not found") };
        assert_eq!(map.render(&w, PosStyle::Java), "Warning : package a/b not found");
    }

    #[test]
    fn a_lone_cr_ends_a_line_as_in_mtasc() {
        let mut map = SourceMap::default();
        let id = map.add(SourceFile::new("A.as", "a\rb\r\nc\nd\n\re"));
        let line_of = |offset: usize| map.describe(Pos::new(id, offset, offset), PosStyle::Java);
        assert_eq!(line_of(2), "A.as:2: character 0");
        assert_eq!(line_of(5), "A.as:3: character 0");
        assert_eq!(line_of(7), "A.as:4: character 0");
        assert_eq!(line_of(10), "A.as:6: character 0");
    }
}
