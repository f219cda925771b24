//! The fla2swf program: outputs written whole or not at all, errors on stderr.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use tempfile::TempDir;

const GOOD: &str = "[stage]\nwidth = 550\nheight = 400\nframe_rate = 24\nbackground = \"#FFFFFF\"\n\n[[symbol]]\nname = \"segment\"\nkind = \"segment\"\n\n[[instance]]\nsymbol = \"segment\"\nname = \"seg0\"\nx = 275\ny = 200\ndepth = 1\n";

/// A fresh folder for one test, removed when dropped.
fn scratch(test: &str) -> TempDir {
    tempfile::Builder::new().prefix(&format!("fla2swf-{test}-")).tempdir().unwrap()
}

/// A fresh folder for one test holding `text` as stage.toml: (folder, file).
fn stage_file(test: &str, text: &str) -> (TempDir, PathBuf) {
    let folder = scratch(test);
    let input = folder.path().join("stage.toml");
    fs::write(&input, text).unwrap();
    (folder, input)
}

fn fla2swf(arguments: &[&std::ffi::OsStr]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fla2swf"))
        .args(arguments)
        .output()
        .unwrap()
}

/// `fla2swf <input> -o <swf> --manifest <json>`
fn build_with_manifest(input: &Path, swf: &Path, json: &Path) -> std::process::Output {
    fla2swf(&[
        input.as_os_str(),
        "-o".as_ref(),
        swf.as_os_str(),
        "--manifest".as_ref(),
        json.as_os_str(),
    ])
}

#[test]
fn a_good_file_gives_a_swf_and_a_manifest_and_nothing_else() {
    let (folder, input) = stage_file("good", GOOD);
    let (swf, json) = (folder.path().join("out.swf"), folder.path().join("out.json"));
    let output = build_with_manifest(&input, &swf, &json);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(output.stderr.is_empty());
    assert_eq!(&fs::read(&swf).unwrap()[..4], b"FWS\x08");
    assert!(fs::read_to_string(&json).unwrap().contains("\"seg0\""));
    let mut left: Vec<String> = fs::read_dir(folder.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    left.sort();
    assert_eq!(
        left,
        vec!["out.json", "out.swf", "stage.toml"],
        "no temporary files are left"
    );
}

#[test]
fn compress_writes_a_cws_file() {
    let (folder, input) = stage_file("compress", GOOD);
    let swf = folder.path().join("out.swf");
    let output = fla2swf(&[
        input.as_os_str(),
        "-o".as_ref(),
        swf.as_os_str(),
        "--compress".as_ref(),
    ]);
    assert!(output.status.success());
    assert_eq!(&fs::read(&swf).unwrap()[..4], b"CWS\x08");
}

#[test]
fn a_bad_file_exits_1_with_the_message_and_leaves_the_old_output_alone() {
    let (folder, input) = stage_file("bad", &GOOD.replace("x = 275", "x = \"left\""));
    let swf = folder.path().join("out.swf");
    fs::write(&swf, b"previous build").unwrap();
    let json = folder.path().join("out.json");
    let output = build_with_manifest(&input, &swf, &json);
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert_eq!(
        stderr,
        format!(
            "{}:14:5: instance[0].x: expected a number, found a string\n",
            input.display()
        )
    );
    assert_eq!(fs::read(&swf).unwrap(), b"previous build");
    assert!(!json.exists());
    assert_eq!(
        fs::read_dir(folder.path()).unwrap().count(),
        2,
        "no temporary files are left"
    );
}

#[test]
fn a_missing_input_file_exits_1() {
    let folder = scratch("missing");
    let swf = folder.path().join("out.swf");
    let output = fla2swf(&[
        folder.path().join("nope.toml").as_os_str(),
        "-o".as_ref(),
        swf.as_os_str(),
    ]);
    assert_eq!(output.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&output.stderr).contains("nope.toml: cannot read:"));
    assert!(!swf.exists());
}

#[test]
fn bad_usage_exits_2_with_the_usage() {
    let output = fla2swf(&["stage.toml".as_ref()]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(
        String::from_utf8(output.stderr).unwrap(),
        "fla2swf: missing -o <out.swf>\nusage: fla2swf <file.toml> -o <out.swf> [--manifest <out.json>] [--compress]\n"
    );
}
