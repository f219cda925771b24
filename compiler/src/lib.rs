//! as2c: an ActionScript 2 compiler with MTASC's command line.
//!
//! The pipeline, one module a phase, data flowing one way:
//!
//! ```text
//! AS2 text --lexer--> tokens --parser--> syntax tree (ast)
//!          --typer--> typed tree (tast) --codegen--> AVM1 actions
//!          --swfgen--> SWF tags --> bytes
//! ```

pub mod error;
pub mod lexer;
pub mod ast;
pub mod parser;
pub mod classpath;
pub mod typer;
pub mod tast;
pub mod codegen;
pub mod swfgen;
pub mod options;
pub mod stack;
pub mod parallel;
pub mod allocator;
pub mod timeline;

use std::path::PathBuf;
use std::time::Instant;

use classpath::{ClassPath, Excludes};
use error::{PosStyle, SourceMap};
use options::Options;
use typer::{CommandLine, Failure, Typed, TyperOptions};

/// What a successful run produced, for `main` to print.
#[derive(Debug, Default)]
pub struct CompileOutput {
    /// Warnings, already rendered in MTASC's format.
    pub warnings: Vec<String>,
    /// Lines `-v` prints to stdout.
    pub verbose: Vec<String>,
    /// The SWF written, if any (`None` when neither `-swf` nor `-out` was given).
    pub written: Option<PathBuf>,
}

/// A failed run: the warnings seen before, and the error, rendered in MTASC's format.
#[derive(Debug)]
pub struct CompileError {
    pub warnings: Vec<String>,
    pub message: String,
    /// `-v` lines printed before the error.
    pub verbose: Vec<String>,
}

impl CompileOutput {
    /// A failure after typing: the warnings and `-v` lines so far, then `message`.
    fn failed(&self, message: String) -> CompileError {
        CompileError { warnings: self.warnings.clone(), message, verbose: self.verbose.clone() }
    }
}

impl CompileError {
    fn plain(message: impl Into<String>) -> CompileError {
        CompileError { warnings: Vec::new(), message: message.into(), verbose: Vec::new() }
    }
}

/// What a successful compile built and no longer needs (syntax and typed trees, sources,
/// actions, the SWF's bytes). Dropping it frees them; a process that ends right after its
/// compile can skip that with `std::mem::forget` (5 % of a one-class compile's
/// instructions, the std's trees most of it).
#[derive(Default)]
pub struct Built(Vec<Box<dyn std::any::Any + Send>>);

impl Built {
    fn keep(&mut self, part: impl std::any::Any + Send) {
        self.0.push(Box::new(part));
    }
}

/// Runs the whole pipeline: class path, typer (which parses), code generator, SWF writer.
/// The output file is written only when everything succeeded.
pub fn compile(opts: &Options) -> Result<CompileOutput, CompileError> {
    compile_keeping(opts).0
}

/// [`compile`], handing back what it built instead of freeing it.
pub fn compile_keeping(opts: &Options) -> (Result<CompileOutput, CompileError>, Built) {
    let mut built = Built::default();
    let result = stack::deep(|| compile_here(opts, &mut built));
    (result, built)
}

fn compile_here(opts: &Options, built: &mut Built) -> Result<CompileOutput, CompileError> {
    let started = Instant::now();
    let style = if opts.msvc { PosStyle::Msvc } else { PosStyle::Java };
    let output_path = opts.output_path().cloned();
    let input = read_input_swf(opts)?;
    let version = swfgen::effective_version(opts.version, input.as_deref()).map_err(|e| CompileError::plain(e.to_string()))?;

    let frames = timeline::read_sources(&opts.timelines).map_err(CompileError::plain)?;

    let mut sources = SourceMap::default();
    let excluded = Excludes::read(&opts.excludes);
    let checked = typecheck(opts, version, &excluded, &mut sources, &frames);
    let render = |d: &error::Diagnostic| sources.render(d, style);
    let mut verbose = Vec::new();
    if opts.verbose {
        verbose.push(format!("Classpath : {}", ClassPath::new(&opts.class_paths, version).describe()));
    }
    let (program, typed_frames, warnings) = match checked {
        Ok(typed) => {
            built.keep(typed.class_table);
            verbose.extend(typed.verbose);
            (typed.program, typed.frames, typed.warnings.iter().map(render).collect::<Vec<_>>())
        }
        Err(failure) => {
            verbose.extend(failure.verbose);
            let warnings = failure.warnings.iter().map(render).collect();
            return Err(CompileError { warnings, message: render(&failure.error), verbose });
        }
    };
    let mut output = CompileOutput { warnings, verbose, ..CompileOutput::default() };

    if let Some(path) = output_path {
        let codegen_options = codegen::CodegenOptions::from_options(opts, version);
        let generated = codegen::generate(&program, &sources, &codegen_options)
            .map_err(|e| output.failed(render(&e)))?;
        let scripts = codegen::frame::generate_frames(&typed_frames, &sources, &codegen_options)
            .map_err(|e| output.failed(render(&e)))?;
        let plan = swfgen::SwfPlan {
            classes: &generated.classes,
            main: generated.main.as_deref(),
            header: opts.header.as_ref(),
            input: input.as_deref(),
            version: Some(version),
            frame: opts.frame,
            keep: opts.keep,
            scripts: &scripts,
        };
        let bytes = swfgen::build(&plan).map_err(|e| output.failed(e.to_string()))?;
        swfgen::write_atomically(&path, &bytes).map_err(|e| output.failed(format!("Cannot write {}: {e}", path.display())))?;
        output.written = Some(path);
        built.keep(generated);
        built.keep(scripts);
        built.keep(bytes);
    }
    if opts.verbose {
        output.verbose.push(format!("Time spent : {}", started.elapsed().as_secs_f64()));
    }
    built.keep(program);
    built.keep(typed_frames);
    built.keep(sources);
    Ok(output)
}

/// The `-swf` file's bytes when it is to be updated. With `-header` MTASC makes a new
/// SWF and never reads the `-swf` file (it only names the output then), so neither do we.
fn read_input_swf(opts: &Options) -> Result<Option<Vec<u8>>, CompileError> {
    if opts.header.is_some() {
        return Ok(None);
    }
    let Some(path) = &opts.swf else {
        if opts.out.is_some() {
            return Err(CompileError::plain("-out needs an input SWF (-swf <file>) or -header to create one"));
        }
        return Ok(None);
    };
    match std::fs::read(path) {
        Ok(bytes) => Ok(Some(bytes)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(CompileError::plain(format!(
            "Input SWF not found: {} (give -header w:h:fps to create a new SWF)",
            path.display()
        ))),
        Err(e) => Err(CompileError::plain(format!("Cannot read input SWF {}: {e}", path.display()))),
    }
}

/// The front half of the pipeline: class path and typer (which parses the classes and the
/// frame scripts).
fn typecheck(opts: &Options, version: u8, excluded: &Excludes, sources: &mut SourceMap, frames: &[timeline::FrameSource]) -> Result<Typed, Failure> {
    let line = CommandLine { class_paths: &opts.class_paths, files: &opts.files, packs: &opts.packs, exclude_files: &[], frames };
    let typer_options = TyperOptions {
        strict: opts.strict,
        infer: opts.infer,
        main: opts.main,
        wimp: opts.wimp,
        components: opts.mx,
        version,
        verbose: opts.verbose,
        excluded: excluded.clone(),
    };
    typer::type_command_line(&line, &typer_options, sources)
}
