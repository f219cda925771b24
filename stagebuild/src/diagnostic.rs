//! Error messages that point at a place in a stage file.
//!
//! Every problem found in a stage file becomes a [`Diagnostic`] printed as
//! `file:line:column: field.path: message`, the form editors and terminals
//! turn into a clickable location.

use std::fmt;
use std::ops::Range;

/// One problem in a stage file, located by line and column (both from 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub file: String,
    pub line: usize,
    pub column: usize,
    /// Dotted path of the field at fault, e.g. `instance[1].scale`; empty for
    /// syntax errors, which belong to no field.
    pub field: String,
    pub message: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}: ", self.file, self.line, self.column)?;
        if !self.field.is_empty() {
            write!(f, "{}: ", self.field)?;
        }
        write!(f, "{}", self.message)
    }
}

/// All problems found in one file, in source order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (index, diagnostic) in self.0.iter().enumerate() {
            if index > 0 {
                writeln!(f)?;
            }
            write!(f, "{diagnostic}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

/// Turns byte offsets of a source text into line and column numbers.
pub struct SourceMap<'a> {
    file: &'a str,
    text: &'a str,
}

impl<'a> SourceMap<'a> {
    pub fn new(file: &'a str, text: &'a str) -> Self {
        SourceMap { file, text }
    }

    /// Line and column (both counted from 1, columns in characters) of a byte offset.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = floor_char_boundary(self.text, offset.min(self.text.len()));
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |newline| newline + 1);
        let column = before[line_start..].chars().count() + 1;
        (line, column)
    }

    pub fn diagnostic(
        &self,
        span: &Range<usize>,
        field: &str,
        message: impl Into<String>,
    ) -> Diagnostic {
        let (line, column) = self.line_column(span.start);
        Diagnostic {
            file: self.file.to_string(),
            line,
            column,
            field: field.to_string(),
            message: message.into(),
        }
    }
}

fn floor_char_boundary(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns_from_one() {
        let map = SourceMap::new("a.toml", "ab\ncd\n\nxyz");
        assert_eq!(map.line_column(0), (1, 1));
        assert_eq!(map.line_column(1), (1, 2));
        assert_eq!(map.line_column(3), (2, 1));
        assert_eq!(map.line_column(6), (3, 1));
        assert_eq!(map.line_column(9), (4, 3));
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        let map = SourceMap::new("a.toml", "é = 1");
        assert_eq!(map.line_column(3), (1, 3));
    }

    #[test]
    fn display_names_file_line_column_and_field() {
        let map = SourceMap::new("fla_equivalents/ch14_03.toml", "a\nb\n");
        let diagnostic = map.diagnostic(&(2..3), "instance[1].scale", "expected a number");
        assert_eq!(
            diagnostic.to_string(),
            "fla_equivalents/ch14_03.toml:2:1: instance[1].scale: expected a number"
        );
    }

    #[test]
    fn display_leaves_out_an_empty_field() {
        let map = SourceMap::new("x.toml", "a");
        assert_eq!(
            map.diagnostic(&(0..1), "", "duplicate key").to_string(),
            "x.toml:1:1: duplicate key"
        );
    }
}
