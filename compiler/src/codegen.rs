//! Code generation: typed classes to AVM1 action blocks, laid out as MTASC does.

pub mod asm;

use crate::error::{Diagnostic, SourceMap};
use crate::options::{Options, TraceMode};
use crate::swfgen::ClassBlock;
use crate::tast::TypedProgram;

/// The options code generation depends on.
#[derive(Clone, Debug)]
pub struct CodegenOptions {
    pub version: u8,
    pub trace: TraceMode,
    pub main: bool,
    pub group: bool,
    /// `-exclude` entries: `a.b.C` or `a.b.*`.
    pub excluded: Vec<String>,
}

impl CodegenOptions {
    pub fn from_options(opts: &Options, version: u8) -> CodegenOptions {
        CodegenOptions { version, trace: opts.trace.clone(), main: opts.main, group: opts.group, excluded: Vec::new() }
    }
}

/// The action blocks of a program: one per class (or one with `-group`), and the main call.
#[derive(Debug, Default)]
pub struct Generated {
    pub classes: Vec<ClassBlock>,
    pub main: Option<Vec<u8>>,
}

pub fn generate(program: &TypedProgram, _sources: &SourceMap, opts: &CodegenOptions) -> Result<Generated, Diagnostic> {
    if !program.classes.is_empty() {
        return Err(Diagnostic::plain("class code generation is not part of this build yet"));
    }
    if opts.main {
        return Err(Diagnostic::plain("Main entry point not found"));
    }
    Ok(Generated::default())
}
