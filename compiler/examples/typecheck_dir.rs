//! Types every class found under a directory, each class on its own as MTASC would when
//! given that one file, and prints MTASC's first error for each class that fails.
//!
//! ```text
//! cargo run --example typecheck_dir -- [-version N] [-strict] [-mx] [-cp extra_dir]... DIR
//! ```
//!
//! DIR is the first class path entry; every `.as` file under it (sorted) is a root. The
//! last line counts the classes and how many typed clean.

use std::fs;
use std::path::{Path, PathBuf};

use as2c::classpath::ClassPath;
use as2c::error::{PosStyle, SourceMap};
use as2c::typer::{type_program, TyperOptions};

struct Args {
    dir: String,
    class_paths: Vec<String>,
    opts: TyperOptions,
}

fn parse_args() -> Result<Args, String> {
    let mut opts = TyperOptions { version: 8, ..TyperOptions::default() };
    let mut class_paths = Vec::new();
    let mut dir = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "-version" => {
                let v = args.next().ok_or("-version needs a number")?;
                opts.version = v.parse().map_err(|_| format!("bad version {v}"))?;
            }
            "-strict" => opts.strict = true,
            "-infer" => opts.infer = true,
            "-mx" => opts.components = true,
            "-cp" => class_paths.push(args.next().ok_or("-cp needs a directory")?),
            _ if dir.is_none() => dir = Some(arg),
            _ => return Err(format!("unexpected argument {arg}")),
        }
    }
    let dir = dir.ok_or("usage: typecheck_dir [-version N] [-strict] [-cp dir]... DIR")?;
    Ok(Args { dir, class_paths, opts })
}

/// Every `.as` file under `dir`, sorted so that the report is the same every run.
fn as_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else { return };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            as_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "as") {
            out.push(path);
        }
    }
}

/// MTASC's first error for the class, or `None` when it types clean.
fn check_one(cp: &ClassPath, file: &str, opts: &TyperOptions) -> Option<String> {
    let root = cp.class_of_file(file);
    let mut sources = SourceMap::default();
    match type_program(cp, &[root], opts, &mut sources) {
        Ok(_) => None,
        Err(failure) => Some(sources.render(&failure.error, PosStyle::Java)),
    }
}

fn main() {
    let args = match parse_args() {
        Ok(a) => a,
        Err(message) => {
            eprintln!("{message}");
            std::process::exit(2);
        }
    };
    // MTASC searches a later -cp first: the corpus directory is given last.
    let mut cp_args = args.class_paths.clone();
    cp_args.push(args.dir.clone());
    let cp = ClassPath::new(&cp_args, args.opts.version);
    let mut files = Vec::new();
    as_files(Path::new(&args.dir), &mut files);
    let mut clean = 0;
    for path in &files {
        let file = path.to_string_lossy();
        match check_one(&cp, &file, &args.opts) {
            None => clean += 1,
            Some(error) => println!("{error}"),
        }
    }
    println!("{} classes, {} typed clean, {} with errors", files.len(), clean, files.len() - clean);
}
