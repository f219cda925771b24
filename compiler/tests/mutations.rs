//! The whole compiler on programs broken the way people break them while typing: the
//! book's examples and the conformance programs, each with small random edits under a
//! fixed seed. Every run must end, without a panic, in either a SWF or one error whose
//! first line is in MTASC's format. For edits whose verdict follows from MTASC's rules
//! (its lexer runs only as far as its parser has read; an expression statement must do
//! something), the exact line is asserted.

mod common;
use common::Rng;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use as2c::options::Options;


/// What people type by mistake: a stray or missing bracket, quote, operator or word.
const FRAGMENTS: &[&str] = &[
    "(", ")", "{", "}", "[", "]", ";", ",", ".", ":", "?", "=", "+", "-", "++", "!", "'", "\"", "/*", "//",
    "\n", "#", "@", "\\", "var", "function", "new", "typeof", "throw", "x", "0x", "1e", "_x", "this.", " ",
];

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// (class path directory, root file, the root's text, the directory's other files).
struct Program {
    name: String,
    root: String,
    text: String,
    others: Vec<(String, String)>,
}

fn programs() -> Vec<Program> {
    let mut out = Vec::new();
    let mut examples: Vec<PathBuf> = fs::read_dir(repo().join("as2")).unwrap().map(|e| e.unwrap().path()).collect();
    examples.sort();
    for path in examples.into_iter().filter(|p| p.extension().is_some_and(|e| e == "as")) {
        let root = path.file_name().unwrap().to_string_lossy().into_owned();
        out.push(Program { name: format!("as2/{root}"), text: fs::read_to_string(&path).unwrap(), root, others: Vec::new() });
    }
    // The class programs (frame code alone, frameN.as, is compiled with -timeline: not here).
    let mut dirs: Vec<PathBuf> =
        fs::read_dir(repo().join("tests/conformance")).unwrap().map(|e| e.unwrap().path()).filter(|p| p.join("Main.as").is_file()).collect();
    dirs.sort();
    for dir in dirs {
        let mut others = Vec::new();
        for entry in fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let file = path.file_name().unwrap().to_string_lossy().into_owned();
            if file.ends_with(".as") && file != "Main.as" {
                others.push((file, fs::read_to_string(&path).unwrap()));
            }
        }
        others.sort();
        out.push(Program {
            name: format!("conformance/{}", dir.file_name().unwrap().to_string_lossy()),
            root: "Main.as".into(),
            text: fs::read_to_string(dir.join("Main.as")).unwrap(),
            others,
        });
    }
    out
}

fn mutate(rng: &mut Rng, text: &str) -> String {
    common::mutate(rng, text, FRAGMENTS, 3)
}

/// The outcome of one compile: `None` for a SWF written, else the error's first line.
fn compile(dir: &Path, program: &Program, text: &str) -> Option<String> {
    for (file, other) in &program.others {
        fs::write(dir.join(file), other).unwrap();
    }
    fs::write(dir.join(&program.root), text).unwrap();
    let out = dir.join("out.swf");
    let args: Vec<String> = ["-header", "100:100:24", "-main", "-version", "8", "-cp"]
        .iter()
        .map(|s| s.to_string())
        .chain([dir.to_string_lossy().into_owned(), "-out".into(), out.to_string_lossy().into_owned(), program.root.clone()])
        .collect();
    let opts = Options::parse(&args).expect("a good command line");
    match as2c::compile(&opts) {
        Ok(_) => None,
        Err(e) => Some(e.message.lines().next().unwrap_or("").to_string()),
    }
}

/// `file:12: characters 3-9 : parse error ...` (or `character 3`, `lines 3-9`), or
/// `(unknown) : parse error ...`, or one of MTASC's messages that have no position.
fn is_mtasc_line(line: &str) -> bool {
    const PHASES: [&str; 3] = ["syntax error ", "parse error ", "type error "];
    const PLAIN: [&str; 2] = ["Main entry point not found", "Duplicate main entry point"];
    if PLAIN.iter().any(|p| line.starts_with(p)) {
        return true;
    }
    let Some((place, message)) = line.split_once(" : ") else { return false };
    if !PHASES.iter().any(|p| message.starts_with(p) && message.len() > p.len()) {
        return false;
    }
    if place == "(unknown)" {
        return true;
    }
    let Some((head, range)) = place.rsplit_once(": ") else { return false };
    let Some((_, line_no)) = head.rsplit_once(':') else { return false };
    let numbers = |s: &str| s.split('-').all(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
    line_no.bytes().all(|b| b.is_ascii_digit())
        && [("character ", false), ("characters ", true), ("lines ", true)]
            .iter()
            .any(|(word, dash)| range.strip_prefix(word).is_some_and(|r| numbers(r) && r.contains('-') == *dash))
}

/// Compiles on a worker thread so that a hang fails the test instead of stalling it.
fn compile_in_time(dir: PathBuf, program: &Program, text: String) -> Option<String> {
    let (tx, rx) = mpsc::channel();
    let program = Program { name: program.name.clone(), root: program.root.clone(), text: String::new(), others: program.others.clone() };
    let name = program.name.clone();
    std::thread::spawn(move || {
        let _ = tx.send(compile(&dir, &program, &text));
    });
    match rx.recv_timeout(Duration::from_secs(20)) {
        Ok(result) => result,
        Err(mpsc::RecvTimeoutError::Timeout) => panic!("{name}: the compile did not end"),
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("{name}: the compiler panicked"),
    }
}

/// A fresh folder, removed when dropped.
fn temp_dir(tag: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("as2c-mutations-{tag}-")).tempdir().unwrap()
}

#[test]
fn the_format_check_knows_mtascs_lines() {
    assert!(is_mtasc_line("/a/Main.as:131: characters 4-11 : parse error Unexpected finally"));
    assert!(is_mtasc_line("Main.as:3: character 0 : syntax error Invalid character '@'"));
    assert!(is_mtasc_line("Main.as:3: lines 3-9 : type error Cannot implements a class"));
    assert!(is_mtasc_line("(unknown) : parse error Invalid Expression"));
    assert!(!is_mtasc_line("Main.as:3: characters 4 : parse error x"));
    assert!(!is_mtasc_line("Main.as: characters 4-5 : parse error x"));
    assert!(!is_mtasc_line("thread 'main' panicked at src/parser.rs:10:5"));
    assert!(!is_mtasc_line("Main.as:3: characters 4-5 : error x"));
}

#[test]
fn random_edits_end_in_a_swf_or_an_error_in_mtascs_format() {
    let temp = temp_dir("random");
    let dir = temp.path();
    let programs = programs();
    assert!(programs.len() > 30, "the examples and conformance programs are found");
    let mut rng = Rng(0x5DEE_CE66_D1CE_4E5B);
    let started = Instant::now();
    let (mut compiled, mut refused) = (0, 0);
    for _ in 0..2000 {
        let program = &programs[rng.below(programs.len())];
        let text = mutate(&mut rng, &program.text);
        match compile_in_time(dir.to_path_buf(), program, text.clone()) {
            None => compiled += 1,
            Some(line) => {
                assert!(is_mtasc_line(&line), "{}: not MTASC's format: {line:?}\n--- mutant ---\n{text}", program.name);
                refused += 1;
            }
        }
    }
    eprintln!("{compiled} compiled, {refused} refused, in {:?}", started.elapsed());
    assert!(refused > compiled, "most random edits break a program ({compiled} compiled, {refused} refused)");
}

/// MTASC's line (from 1) and byte column of an offset.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    (text[..at].matches('\n').count() + 1, at - line_start)
}

/// Just inside the `{` of each method body: `function` opening its line (after any
/// modifiers), a `{` before any `;`.
fn method_body_starts(text: &str) -> Vec<usize> {
    let mut starts = Vec::new();
    let mut at = 0;
    while let Some(i) = text[at..].find("function ") {
        let head = at + i;
        at = head + 1;
        let line_start = text[..head].rfind('\n').map_or(0, |i| i + 1);
        if !text[line_start..head].split_whitespace().all(|w| matches!(w, "static" | "public" | "private")) {
            continue;
        }
        let Some(open) = text[head..].find('{') else { break };
        if !text[head..head + open].contains(';') && !text[head..head + open].contains("//") {
            starts.push(head + open + 1);
        }
    }
    starts
}

#[test]
fn edits_with_a_verdict_derived_from_mtascs_rules() {
    let temp = temp_dir("derived");
    let dir = temp.path();
    let programs = programs();
    let mut rng = Rng(0x0123_4567_89AB_CDEF);
    let mut checked = 0;
    for program in &programs {
        let path = dir.join(&program.root).to_string_lossy().into_owned();
        let text = &program.text;
        let starts = method_body_starts(text);
        if starts.is_empty() {
            continue;
        }
        let body = starts[rng.below(starts.len())];
        // An expression statement that does nothing, first in a method body.
        for statement in ["new Object()", "x", "1 + 2", "!f()"] {
            let mutant = format!("{} {statement};{}", &text[..body], &text[body..]);
            let (line, a) = line_col(&mutant, body + 1);
            let expected = format!("{path}:{line}: characters {a}-{} : parse error Invalid Expression", a + statement.len());
            assert_eq!(compile_in_time(dir.to_path_buf(), program, mutant.clone()), Some(expected), "{}", program.name);
            checked += 1;
        }
        // A parse error earlier in the file than an unterminated string and a bad
        // character: MTASC's lexer never reaches them.
        let mutant = format!("{} var = ;{}\n\"unterminated @", &text[..body], &text[body..]);
        let (line, a) = line_col(&mutant, body + 5);
        let expected = format!("{path}:{line}: characters {a}-{} : parse error Unexpected =", a + 1);
        assert_eq!(compile_in_time(dir.to_path_buf(), program, mutant), Some(expected), "{}", program.name);
        // The same bad character with nothing wrong before it is the first error.
        let mutant = format!("{text}\n@");
        let (line, a) = line_col(&mutant, mutant.len() - 1);
        assert_eq!(
            compile_in_time(dir.to_path_buf(), program, mutant),
            Some(format!("{path}:{line}: character {a} : syntax error Invalid character '@'")),
            "{}",
            program.name
        );
        checked += 2;
    }
    assert!(checked > 100, "{checked} derived verdicts checked");
}
