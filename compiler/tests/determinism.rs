//! The same sources give byte-identical SWFs however many threads compile them, and from
//! one run to the next: every example of the book and every conformance program, compiled
//! by the command-line tool with one thread, then twice with four (`AS2C_THREADS`), and frame
//! code with the classes it uses.
//! (The generated 300-class corpus: `generated_corpus.rs`.)

use std::path::{Path, PathBuf};
use std::process::Command;

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// What is compiled: `-main` and a class file of the class path, or frame code.
enum Sources<'a> {
    Main(&'a str),
    Timeline(&'a Path),
}

impl Sources<'_> {
    fn args(&self) -> Vec<std::ffi::OsString> {
        match self {
            Sources::Main(main) => vec!["-main".into(), main.into()],
            Sources::Timeline(frame) => vec!["-timeline".into(), frame.into()],
        }
    }

    fn name(&self) -> String {
        match self {
            Sources::Main(main) => main.to_string(),
            Sources::Timeline(frame) => frame.file_name().unwrap_or_default().to_string_lossy().into_owned(),
        }
    }
}

/// The SWF as2c writes for `sources` (on the class path `dir`) with `threads` threads.
fn compile(dir: &Path, sources: &Sources, version: &str, threads: usize, out: &Path) -> Vec<u8> {
    let main = sources.name();
    let output = Command::new(env!("CARGO_BIN_EXE_as2c"))
        .env("AS2C_THREADS", threads.to_string())
        .args(["-header", "550:400:24", "-version", version, "-cp"])
        .arg(dir)
        .arg("-out")
        .arg(out)
        .args(sources.args())
        .output()
        .expect("as2c runs");
    assert!(output.status.success(), "{main} in {}: {}", dir.display(), String::from_utf8_lossy(&output.stderr));
    std::fs::read(out).expect("the SWF was written")
}

fn assert_same_bytes_whatever_the_threads(dir: &Path, sources: &Sources, version: &str) {
    let main = sources.name();
    let temp = tempfile::Builder::new().prefix(&format!("as2c-determinism-{version}-{main}-")).tempdir().unwrap();
    let out = temp.path().join("out.swf");
    let one = compile(dir, sources, version, 1, &out);
    for run in 1..=2 {
        let four = compile(dir, sources, version, 4, &out);
        let first_difference = one.iter().zip(&four).position(|(a, b)| a != b);
        assert!(
            one == four,
            "{}/{main} at SWF {version}, run {run} with 4 threads: {} bytes against {} with 1, first difference at byte {first_difference:?}",
            dir.display(),
            four.len(),
            one.len()
        );
    }
}

#[test]
fn every_example_gives_the_same_bytes_with_one_thread_or_four() {
    let as2 = repository().join("as2");
    let mut examples: Vec<String> = std::fs::read_dir(&as2)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".as") && name != "IkProbe.as")
        .collect();
    examples.sort();
    assert!(examples.len() >= 12, "the book's examples are in as2/: {examples:?}");
    for example in &examples {
        assert_same_bytes_whatever_the_threads(&as2, &Sources::Main(example), "8");
    }
}

#[test]
fn every_conformance_program_gives_the_same_bytes_with_one_thread_or_four() {
    let conformance = repository().join("tests/conformance");
    let mut programs: Vec<PathBuf> = std::fs::read_dir(&conformance)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|dir| dir.join("Main.as").is_file())
        .collect();
    programs.sort();
    assert!(programs.len() >= 10, "conformance programs in {}", conformance.display());
    for program in &programs {
        for version in ["6", "7", "8"] {
            // A program SWF 6 cannot run is refused there (its `refused.swf6.txt`).
            if !program.join(format!("refused.swf{version}.txt")).exists() {
                assert_same_bytes_whatever_the_threads(program, &Sources::Main("Main.as"), version);
            }
        }
    }
}

#[test]
fn frame_code_using_classes_gives_the_same_bytes_with_one_thread_or_four() {
    let dir = repository().join("tests/conformance/frame_classes");
    let frame = dir.join("frame1.as");
    for version in ["6", "8"] {
        assert_same_bytes_whatever_the_threads(&dir, &Sources::Timeline(&frame), version);
    }
}
