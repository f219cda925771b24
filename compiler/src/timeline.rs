//! Frame code (`-timeline [N:]FILE.as`): the statements of a frame of the main timeline,
//! compiled as the Flash 8 IDE compiled a frame's actions. What differs from class code,
//! rule by rule, and where each rule lives:
//!
//! - `function name(...) {...}` standing as a statement declares `name` in the frame (or
//!   the function) it is in (MTASC's parser has no such statement): the parser reads it
//!   in frame code (`parser/stmt.rs`); it is defined before the first statement runs: the
//!   typer declares it first ([`function_statements`], `typer/stmt.rs`), the code
//!   generator defines it first;
//! - a `var` of the frame is a variable of the timeline, for the whole frame (no block
//!   scoping), reached by name from the frame and from functions: `typer/frame.rs`,
//!   `codegen/frame.rs`;
//! - a name that is neither declared nor known (a local, a class, a global) is looked up by
//!   name when the code runs, as the IDE wrote it: `typer/frame.rs`;
//! - types are checked as for classes (MTASC's rules), classes used are loaded from the
//!   class path and compiled as MTASC compiles them.

use std::convert::Infallible;

use crate::ast::{walk_stmts, Expr, Function, Step, Stmt, StmtKind, Visitor};

/// One `-timeline` argument as given: `FILE.as` (frame 1) or `N:FILE.as`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TimelineArg {
    /// The frame number as written (`None`: frame 1); checked when compiling, so that a
    /// bad one is one line and exit 1 like the other `-timeline` mistakes.
    pub frame: Option<String>,
    pub file: String,
}

impl TimelineArg {
    pub fn parse(text: &str) -> TimelineArg {
        match text.split_once(':') {
            Some((n, file)) if !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => {
                TimelineArg { frame: Some(n.to_string()), file: file.to_string() }
            }
            _ => TimelineArg { frame: None, file: text.to_string() },
        }
    }

    /// The frame number, counted from 1.
    pub fn frame_number(&self) -> Result<u16, String> {
        let Some(text) = &self.frame else { return Ok(1) };
        match text.parse::<u16>() {
            Ok(n) if n > 0 => Ok(n),
            _ => Err(format!("Invalid frame {text} for -timeline {text}:{} (frames count from 1)", self.file)),
        }
    }
}

/// A frame's script, read: which frame, the file as named, its text.
#[derive(Clone, Debug)]
pub struct FrameSource {
    pub frame: u16,
    pub path: String,
    pub text: String,
}

/// Reads every `-timeline` file: the first mistake as one line (MTASC's `File not found`
/// for a missing file); two scripts for one frame are refused.
pub fn read_sources(args: &[TimelineArg]) -> Result<Vec<FrameSource>, String> {
    let mut sources: Vec<FrameSource> = Vec::with_capacity(args.len());
    for arg in args {
        let frame = arg.frame_number()?;
        if let Some(earlier) = sources.iter().find(|s| s.frame == frame) {
            return Err(format!("Frame {frame} is given twice: -timeline {} and {}", earlier.path, arg.file));
        }
        let text = match std::fs::read(&arg.file) {
            Ok(bytes) => String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(format!("File not found {}", arg.file)),
            Err(e) => return Err(format!("Cannot read {}: {e}", arg.file)),
        };
        sources.push(FrameSource { frame, path: arg.file.clone(), text });
    }
    Ok(sources)
}

/// The function statements of a body, in order, those in its blocks too but not those of
/// the functions in it: what the player defines before the body runs.
pub fn function_statements(stmts: &[Stmt]) -> Vec<&Function> {
    struct Collect<'a>(Vec<&'a Function>);
    impl<'a> Visitor<'a> for Collect<'a> {
        fn stmt(&mut self, stmt: &'a Stmt) -> Result<Step, Infallible> {
            if let StmtKind::Function(f) = &stmt.kind {
                self.0.push(f);
            }
            Ok(Step::Into)
        }
        fn expr(&mut self, _: &'a Expr) -> Result<Step, Infallible> {
            Ok(Step::Over)
        }
        fn function(&mut self, _: &'a Function) -> Result<Step, Infallible> {
            Ok(Step::Over)
        }
    }
    let mut collect = Collect(Vec::new());
    let Ok(()) = walk_stmts(&mut collect, stmts);
    collect.0
}
