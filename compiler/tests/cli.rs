//! The `as2c` binary as a user runs it: exit codes, messages, output files, determinism,
//! and updating an existing SWF.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use swf::avm1::read::Reader;
use swf::avm1::types::{Action, Value};
use swf::Tag;

/// A fresh folder, removed when dropped.
struct TempDir(tempfile::TempDir);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        TempDir(tempfile::Builder::new().prefix(&format!("as2c-cli-{tag}-")).tempdir().unwrap())
    }
    fn write(&self, relative: &str, text: &str) -> PathBuf {
        let path = self.join(relative);
        fs::create_dir_all(path.parent().unwrap()).unwrap();
        fs::write(&path, text).unwrap();
        path
    }
    fn join(&self, relative: &str) -> PathBuf {
        self.0.path().join(relative)
    }
    fn s(&self, relative: &str) -> String {
        self.join(relative).to_string_lossy().into_owned()
    }
}

fn as2c(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_as2c")).args(args).output().expect("as2c runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

const MAIN: &str = "class Main {\n    static function main(mc:MovieClip):Void {\n        var n:Number = 3;\n        trace(\"n=\" + n);\n    }\n}\n";
const BROKEN: &str = "class Main {\n    static function main(mc:MovieClip):Void {\n        var n:Number = ;\n    }\n}\n";
const ILL_TYPED: &str = "class Main {\n    static function main(mc:MovieClip):Void {\n        var n:Number = \"text\";\n    }\n}\n";

struct Parsed {
    version: u8,
    frames: u16,
    width_twips: i32,
    /// Tag kinds in order, class sprites as `Class(<export name>)`.
    tags: Vec<String>,
    /// Every string pushed or pooled by the action blocks.
    strings: Vec<String>,
}

fn parse(path: &Path) -> Parsed {
    let bytes = fs::read(path).unwrap();
    assert_eq!(&bytes[..3], b"CWS", "zlib-compressed SWF");
    let buf = swf::decompress_swf(&bytes[..]).unwrap();
    let swf = swf::parse_swf(&buf).unwrap();
    let mut tags = Vec::new();
    let mut strings = Vec::new();
    for tag in &swf.tags {
        tags.push(match tag {
            Tag::ExportAssets(e) => format!("Class({})", e[0].name.to_string_lossy(swf::UTF_8)),
            Tag::DefineSprite(_) => "Sprite".into(),
            Tag::DoInitAction { action_data, .. } => {
                strings.extend(action_strings(action_data));
                "Init".into()
            }
            Tag::DoAction(data) => {
                strings.extend(action_strings(data));
                "DoAction".into()
            }
            Tag::ShowFrame => "ShowFrame".into(),
            Tag::FileAttributes(_) => "FileAttributes".into(),
            Tag::SetBackgroundColor(_) => "Background".into(),
            Tag::DefineShape(_) => "Shape".into(),
            Tag::PlaceObject(_) => "Place".into(),
            other => format!("{other:?}"),
        });
    }
    let header = swf.header.swf_header();
    Parsed { version: header.version, frames: header.num_frames, width_twips: header.stage_size.x_max.get(), tags, strings }
}

fn action_strings(bytes: &[u8]) -> Vec<String> {
    let mut out = Vec::new();
    let mut reader = Reader::new(bytes, 8);
    while let Ok(action) = reader.read_action() {
        match action {
            Action::ConstantPool(p) => out.extend(p.strings.iter().map(|s| s.to_string_lossy(swf::UTF_8))),
            Action::Push(p) => out.extend(p.values.iter().filter_map(|v| match v {
                Value::Str(s) => Some(s.to_string_lossy(swf::UTF_8)),
                _ => None,
            })),
            Action::End => break,
            _ => {}
        }
    }
    out
}

#[test]
fn header_makes_a_new_swf_with_the_main_call() {
    let dir = TempDir::new("new");
    dir.write("src/Main.as", MAIN);
    let out = dir.s("out.swf");
    let run = as2c(&["-header", "550:400:24", "-main", "-version", "8", "-cp", &dir.s("src"), "-out", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let swf = parse(Path::new(&out));
    assert_eq!(swf.version, 8);
    assert_eq!(swf.frames, 1);
    assert_eq!(swf.width_twips, 550 * 20);
    assert_eq!(swf.tags, ["FileAttributes", "Background", "Sprite", "Class(__Packages.Main)", "Init", "DoAction", "ShowFrame"]);
    assert!(swf.strings.contains(&"n=".to_string()));
    assert!(swf.strings.contains(&"MTASC_MAIN".to_string()));
}

#[test]
fn default_version_is_7_without_file_attributes() {
    let dir = TempDir::new("v7");
    dir.write("Main.as", MAIN);
    let out = dir.s("out.swf");
    let run = as2c(&["-header", "100:100:12", "-cp", &dir.s(""), "-swf", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let swf = parse(Path::new(&out));
    assert_eq!(swf.version, 7);
    assert_eq!(swf.tags, ["Background", "Sprite", "Class(__Packages.Main)", "Init", "ShowFrame"]);
}

#[test]
fn syntax_error_exits_1_in_mtasc_format_and_writes_nothing() {
    let dir = TempDir::new("syntax");
    dir.write("Main.as", BROKEN);
    let out = dir.join("out.swf");
    let run = as2c(&["-header", "100:100:12", "-cp", &dir.s(""), "-out", &out.to_string_lossy(), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    let message = stderr(&run);
    assert!(message.contains("Main.as:3: characters"), "{message}");
    assert!(message.contains(" : parse error "), "{message}");
    assert!(!out.exists(), "no output on error");
}

#[test]
fn type_error_leaves_an_existing_output_untouched() {
    let dir = TempDir::new("untouched");
    dir.write("Main.as", ILL_TYPED);
    let out = dir.join("out.swf");
    fs::write(&out, b"previous contents").unwrap();
    let run = as2c(&["-header", "100:100:12", "-cp", &dir.s(""), "-out", &out.to_string_lossy(), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(stderr(&run).contains("type error"), "{}", stderr(&run));
    assert_eq!(fs::read(&out).unwrap(), b"previous contents");
}

/// The compiler runs on the main thread, whose stack may grow past the default 8 MiB
/// (stack.rs): a debug build needs 8 to 16 MiB to type and generate this sum's 2 500
/// nested additions.
#[test]
fn a_long_expression_compiles_on_the_main_threads_grown_stack() {
    let dir = TempDir::new("long");
    let sum = " + 1".repeat(2500);
    dir.write("Main.as", &format!("class Main {{\n    static function main(mc:MovieClip):Void {{\n        var n:Number = 1{sum};\n        trace(n);\n    }}\n}}\n"));
    let out = dir.join("out.swf");
    let run = as2c(&["-header", "100:100:12", "-main", "-cp", &dir.s(""), "-swf", &out.to_string_lossy(), "Main.as"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(out.exists());
}

#[test]
fn msvc_style_positions() {
    let dir = TempDir::new("msvc");
    dir.write("Main.as", BROKEN);
    let run = as2c(&["-msvc", "-header", "100:100:12", "-cp", &dir.s(""), "-out", &dir.s("o.swf"), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(stderr(&run).contains("Main.as(3): characters"), "{}", stderr(&run));
}

#[test]
fn bad_usage_exits_2() {
    for args in [
        vec!["-frame", "0", "A.as"],
        vec!["-header", "1:2", "A.as"],
        vec!["-nonsense", "A.as"],
        vec!["A.as", "-swf"],
        vec!["-keep", "-header", "10:10:12", "-swf", "x.swf", "A.as"],
        vec![],
    ] {
        let run = as2c(&args);
        assert_eq!(run.status.code(), Some(2), "{args:?}: {}", stderr(&run));
        assert!(stderr(&run).contains("Usage"), "{args:?}: usage printed");
    }
}

#[test]
fn help_prints_usage_and_succeeds() {
    let run = as2c(&["-help"]);
    assert!(run.status.success());
    let text = String::from_utf8_lossy(&run.stdout);
    for option in ["-cp", "-swf", "-out", "-header", "-main", "-version", "-trace", "-keep", "-frame", "-group", "-exclude", "-pack"] {
        assert!(text.contains(option), "{option} listed");
    }
}

#[test]
fn missing_input_swf_is_named() {
    let dir = TempDir::new("missing");
    dir.write("Main.as", MAIN);
    let missing = dir.s("nowhere/stage.swf");
    let run = as2c(&["-swf", &missing, "-cp", &dir.s(""), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(stderr(&run).contains(&missing), "{}", stderr(&run));
}

#[test]
fn corrupt_input_swf_is_reported_and_not_overwritten() {
    let dir = TempDir::new("corrupt");
    dir.write("Main.as", MAIN);
    let input = dir.join("stage.swf");
    fs::write(&input, b"FWS\x08garbage").unwrap();
    let run = as2c(&["-swf", &input.to_string_lossy(), "-cp", &dir.s(""), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(stderr(&run).to_lowercase().contains("corrupt"), "{}", stderr(&run));
    assert_eq!(fs::read(&input).unwrap(), b"FWS\x08garbage");
}

#[test]
fn without_output_the_classes_are_only_checked() {
    let dir = TempDir::new("check");
    dir.write("Main.as", MAIN);
    let run = as2c(&["-cp", &dir.s(""), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(stderr(&run).contains("no SWF written"), "{}", stderr(&run));
    let run = as2c(&["-cp", &dir.s(""), "-out", &dir.s("x.swf"), "Main.as"]);
    assert_eq!(run.status.code(), Some(1), "-out without -swf or -header");
    assert!(!dir.join("x.swf").exists());
}

#[test]
fn same_inputs_give_the_same_bytes() {
    let dir = TempDir::new("determinism");
    dir.write("Main.as", MAIN);
    dir.write("a/b/Helper.as", "class a.b.Helper {\n    static var k:Number = 2;\n    var o:Object = {x: 1, y: 2, z: 3};\n    function twice(v:Number):Number { return v * k; }\n}\n");
    let mut outputs = Vec::new();
    for i in 0..2 {
        let out = dir.s(&format!("out{i}.swf"));
        let run = as2c(&["-header", "100:100:12", "-main", "-cp", &dir.s(""), "-out", &out, "Main.as", "a/b/Helper.as"]);
        assert!(run.status.success(), "{}", stderr(&run));
        outputs.push(fs::read(&out).unwrap());
    }
    assert_eq!(outputs[0], outputs[1]);
}

/// A stage SWF as a stage builder writes it: a shape placed on frame 1, a frame script, two frames.
fn write_stage(path: &Path) {
    use swf::*;
    let header = Header {
        compression: Compression::Zlib,
        version: 8,
        stage_size: Rectangle { x_min: Twips::ZERO, y_min: Twips::ZERO, x_max: Twips::new(4000), y_max: Twips::new(3000) },
        frame_rate: Fixed8::from_f64(12.0),
        num_frames: 2,
    };
    let shape = Shape {
        version: 1,
        id: 1,
        shape_bounds: Rectangle::default(),
        edge_bounds: Rectangle::default(),
        flags: ShapeFlag::empty(),
        styles: ShapeStyles { fill_styles: vec![], line_styles: vec![] },
        shape: vec![],
    };
    let place = PlaceObject {
        version: 2,
        action: PlaceObjectAction::Place(1),
        depth: 1,
        matrix: Some(Matrix::IDENTITY),
        color_transform: None,
        ratio: None,
        name: Some(SwfStr::from_utf8_str("seg0")),
        clip_depth: None,
        class_name: None,
        filters: None,
        background_color: None,
        blend_mode: None,
        clip_actions: None,
        has_image: false,
        is_bitmap_cached: None,
        is_visible: None,
        amf_data: None,
    };
    let script: &[u8] = &[0x07, 0x00];
    let tags = vec![
        Tag::FileAttributes(FileAttributes::empty()),
        Tag::SetBackgroundColor(Color { r: 0x33, g: 0x66, b: 0x99, a: 255 }),
        Tag::DefineShape(Box::new(shape)),
        Tag::PlaceObject(Box::new(place)),
        Tag::DoAction(script),
        Tag::ShowFrame,
        Tag::ShowFrame,
    ];
    let mut bytes = Vec::new();
    write_swf(&header, &tags, &mut bytes).unwrap();
    fs::write(path, bytes).unwrap();
}

#[test]
fn updating_a_stage_keeps_its_tags_and_replaces_old_classes() {
    let dir = TempDir::new("update");
    dir.write("Main.as", MAIN);
    dir.write("Other.as", "class Other {\n}\n");
    let stage = dir.join("stage.swf");
    write_stage(&stage);
    let first = dir.s("first.swf");
    let run = as2c(&["-swf", &stage.to_string_lossy(), "-out", &first, "-main", "-cp", &dir.s(""), "Main.as", "Other.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let swf = parse(Path::new(&first));
    assert_eq!(swf.version, 8, "the stage's version is kept");
    assert_eq!(swf.width_twips, 4000, "and its size");
    assert_eq!(
        swf.tags,
        [
            "FileAttributes", "Background", "Shape", "Place",
            "Sprite", "Class(__Packages.Main)", "Init", "Sprite", "Class(__Packages.Other)", "Init",
            "DoAction", "DoAction", "ShowFrame", "ShowFrame"
        ]
    );

    // A second run on its own output: old classes and old main call replaced, not doubled.
    let second = dir.s("second.swf");
    let run = as2c(&["-swf", &first, "-out", &second, "-main", "-cp", &dir.s(""), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert_eq!(
        parse(Path::new(&second)).tags,
        ["FileAttributes", "Background", "Shape", "Place", "Sprite", "Class(__Packages.Main)", "Init", "DoAction", "DoAction", "ShowFrame", "ShowFrame"]
    );

    // With -keep the class not compiled this time stays.
    let kept = dir.s("kept.swf");
    let run = as2c(&["-swf", &first, "-out", &kept, "-keep", "-cp", &dir.s(""), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let tags = parse(Path::new(&kept)).tags;
    assert!(tags.contains(&"Class(__Packages.Other)".to_string()), "{tags:?}");
    assert_eq!(tags.iter().filter(|t| *t == "Class(__Packages.Main)").count(), 1, "{tags:?}");
}

#[test]
fn swf_without_out_is_updated_in_place() {
    let dir = TempDir::new("inplace");
    dir.write("Main.as", MAIN);
    let stage = dir.join("stage.swf");
    write_stage(&stage);
    let run = as2c(&["-swf", &stage.to_string_lossy(), "-cp", &dir.s(""), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(parse(&stage).tags.contains(&"Class(__Packages.Main)".to_string()));
}

#[test]
fn frame_option_and_missing_frame() {
    let dir = TempDir::new("frame");
    dir.write("Main.as", MAIN);
    let stage = dir.join("stage.swf");
    write_stage(&stage);
    let out = dir.s("out.swf");
    let run = as2c(&["-swf", &stage.to_string_lossy(), "-out", &out, "-frame", "2", "-cp", &dir.s(""), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let tags = parse(Path::new(&out)).tags;
    assert_eq!(&tags[tags.len() - 4..], ["Sprite", "Class(__Packages.Main)", "Init", "ShowFrame"]);
    let run = as2c(&["-swf", &stage.to_string_lossy(), "-out", &dir.s("bad.swf"), "-frame", "3", "-cp", &dir.s(""), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert!(stderr(&run).contains("Frame 3 not found in SWF"), "{}", stderr(&run));
    assert!(!dir.join("bad.swf").exists());
}

#[test]
fn header_makes_a_new_swf_even_when_the_swf_file_exists() {
    // MTASC's rule: -header means "create", the -swf file is not read.
    let dir = TempDir::new("override");
    dir.write("Main.as", MAIN);
    let stage = dir.join("stage.swf");
    write_stage(&stage);
    let out = dir.s("out.swf");
    let run = as2c(&["-swf", &stage.to_string_lossy(), "-out", &out, "-header", "550:400:24", "-version", "8", "-cp", &dir.s(""), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let swf = parse(Path::new(&out));
    assert_eq!(swf.width_twips, 11000);
    assert!(!swf.tags.contains(&"Shape".to_string()) && !swf.tags.contains(&"Place".to_string()), "stage not read");
}

#[test]
fn group_and_exclude() {
    let dir = TempDir::new("group");
    dir.write("Main.as", "class Main {\n    static function main(mc:MovieClip):Void { var h:lib.Helper = new lib.Helper(); }\n}\n");
    dir.write("lib/Helper.as", "class lib.Helper {\n}\n");
    let out = dir.s("grouped.swf");
    let run = as2c(&["-header", "100:100:12", "-group", "-cp", &dir.s(""), "-out", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert_eq!(parse(Path::new(&out)).tags, ["Background", "Sprite", "Class(__Packages.MTASC)", "Init", "ShowFrame"]);

    dir.write("exclude.txt", "lib.Helper\n");
    let out = dir.s("excluded.swf");
    let run = as2c(&["-header", "100:100:12", "-exclude", &dir.s("exclude.txt"), "-cp", &dir.s(""), "-out", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let tags = parse(Path::new(&out)).tags;
    assert!(!tags.contains(&"Class(__Packages.lib.Helper)".to_string()), "{tags:?}");
    assert!(tags.contains(&"Class(__Packages.Main)".to_string()), "{tags:?}");
}

#[test]
fn trace_no_removes_traces_and_a_trace_function_is_called() {
    let dir = TempDir::new("trace");
    dir.write("Main.as", MAIN);
    let out = dir.s("notrace.swf");
    let run = as2c(&["-header", "100:100:12", "-trace", "no", "-cp", &dir.s(""), "-out", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(!parse(Path::new(&out)).strings.contains(&"n=".to_string()));

    let out = dir.s("fntrace.swf");
    let run = as2c(&["-header", "100:100:12", "-trace", "my.Log.write", "-cp", &dir.s(""), "-out", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let strings = parse(Path::new(&out)).strings;
    for expected in ["Main::main", "Log", "write", "n="] {
        assert!(strings.iter().any(|s| s == expected), "{expected} in {strings:?}");
    }
    assert!(strings.iter().any(|s| s.ends_with("Main.as")), "{strings:?}");
}

#[test]
fn verbose_prints_class_path_files_methods_and_time_as_mtasc() {
    let dir = TempDir::new("verbose");
    dir.write("Main.as", MAIN);
    let cp = dir.s("");
    let run = as2c(&["-v", "-header", "100:100:12", "-version", "8", "-cp", &cp, "-out", &dir.s("o.swf"), "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let text = String::from_utf8_lossy(&run.stdout);
    let lines: Vec<&str> = text.lines().collect();
    // The search order, MTASC's: the embedded std, the -cp directory, the current one, `/`.
    assert_eq!(lines[0], format!("Classpath : std8/;std/;{cp};;/"), "{text}");
    assert!(lines.contains(&format!("Parsed {cp}Main.as").as_str()), "{text}");
    assert!(lines.contains(&"Parsed std/Object.as"), "{text}");
    assert!(lines.contains(&"Typing Main.main"), "{text}");
    assert!(lines.last().unwrap().starts_with("Time spent : "), "{text}");
    // On an error the lines so far are printed too, as MTASC prints them as it goes.
    dir.write("Main.as", ILL_TYPED);
    let run = as2c(&["-v", "-header", "100:100:12", "-cp", &cp, "-out", &dir.s("o.swf"), "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(text.starts_with("Classpath : ") && text.contains("Typing Main.main"), "{text}");
}

#[test]
fn the_book_examples_compile() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../as2");
    let Ok(entries) = fs::read_dir(&root) else { return };
    let dir = TempDir::new("book");
    // The examples call a test probe the web part supplies; a stand-in keeps them compiling here.
    if !root.join("IkProbe.as").exists() {
        dir.write("probe/IkProbe.as", "class IkProbe {\n    static function watch(mc:MovieClip):Void {}\n}\n");
    }
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".as") && n != "IkProbe.as")
        .collect();
    names.sort();
    for name in names {
        let out = dir.s(&format!("{name}.swf"));
        let run = as2c(&["-header", "550:400:24", "-main", "-version", "8", "-cp", &root.to_string_lossy(), "-cp", &dir.s("probe"), "-out", &out, &name]);
        assert!(run.status.success(), "{name}: {}", stderr(&run));
        assert!(parse(Path::new(&out)).tags.iter().any(|t| t.starts_with("Class(__Packages.")), "{name}");
    }
}

/// Opcodes of an action block, nested function bodies included.
fn opcodes(bytes: &[u8], out: &mut Vec<u8>) {
    let mut reader = Reader::new(bytes, 6);
    while !reader.get_ref().is_empty() {
        out.push(reader.get_ref()[0]);
        match reader.read_action().expect("decodable action") {
            Action::DefineFunction(f) => opcodes(f.actions, out),
            Action::DefineFunction2(f) => opcodes(f.actions, out),
            _ => {}
        }
    }
}

const SWF6_CLASSES: [(&str, &str); 2] = [
    ("Shape.as", "class Shape {\n    var name:String;\n    function Shape(n:String) { name = n; }\n    function describe():String { return \"shape \" + name; }\n}\n"),
    (
        "Square.as",
        "class Square extends Shape {\n    function Square() { super(\"square\"); }\n    function describe():String { return super.describe() + \"!\"; }\n    static function main(mc:MovieClip):Void {\n        var s:Shape = Shape(new Square());\n        var total:Number = 0;\n        var add:Function = function (x:Number) { total += x; };\n        for (var i:Number = 0; i < 4; i++) add(i);\n        trace(s.describe() + \" \" + total);\n    }\n}\n",
    ),
];

#[test]
fn version_6_writes_only_flash_player_6_actions() {
    let dir = TempDir::new("v6");
    for (file, text) in SWF6_CLASSES {
        dir.write(file, text);
    }
    let out = dir.s("out.swf");
    let run = as2c(&["-header", "100:100:12", "-main", "-version", "6", "-cp", &dir.s(""), "-out", &out, "Square.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let bytes = fs::read(&out).unwrap();
    let buf = swf::decompress_swf(&bytes[..]).unwrap();
    let swf = swf::parse_swf(&buf).unwrap();
    assert_eq!(swf.header.version(), 6);
    let mut all = Vec::new();
    for tag in &swf.tags {
        match tag {
            Tag::DoInitAction { action_data, .. } | Tag::DoAction(action_data) => opcodes(action_data, &mut all),
            _ => {}
        }
    }
    assert!(all.contains(&0x9B), "DefineFunction is used");
    for (opcode, name) in [(0x8E, "DefineFunction2"), (0x8F, "Try"), (0x2A, "Throw"), (0x2B, "CastOp"), (0x2C, "ImplementsOp"), (0x69, "Extends")] {
        assert!(!all.contains(&opcode), "{name} in a SWF 6 movie");
    }
}

#[test]
fn an_unknown_escape_is_refused_when_code_is_written() {
    let dir = TempDir::new("escape");
    dir.write("Main.as", "class Main {\n    static function main(mc:MovieClip):Void {\n        trace(\"C:\\temp\\q\");\n    }\n}\n");
    let out = dir.s("out.swf");
    let run = as2c(&["-header", "100:100:12", "-main", "-cp", &dir.s(""), "-out", &out, "Main.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert_eq!(stderr(&run).trim_end(), format!("{}:3: characters 14-25 : syntax error Invalid character 'q'", dir.s("Main.as")));
    assert!(!std::path::Path::new(&out).exists(), "no output on error");
    // Without an output MTASC writes no code, and so finds nothing wrong.
    let check = as2c(&["-cp", &dir.s(""), "Main.as"]);
    assert!(check.status.success(), "{}", stderr(&check));
}

#[test]
fn version_6_compiles_try_as_mtasc_does() {
    // MTASC writes Try and Throw at -version 6 (Pixlib builds so); Flash Player 7 and later run it.
    let dir = TempDir::new("v6try");
    dir.write(
        "Main.as",
        "class Main {\n    static function main(mc:MovieClip):Void {\n        try { fail(); } catch (e) { trace(e); }\n    }\n    static function fail():Void { throw 1; }\n}\n",
    );
    let out = dir.s("out.swf");
    let run = as2c(&["-header", "100:100:12", "-main", "-version", "6", "-cp", &dir.s(""), "-out", &out, "Main.as"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let buf = swf::decompress_swf(&fs::read(&out).unwrap()[..]).unwrap();
    let swf = swf::parse_swf(&buf).unwrap();
    assert_eq!(swf.header.version(), 6);
    let mut all = Vec::new();
    for tag in &swf.tags {
        if let Tag::DoInitAction { action_data, .. } | Tag::DoAction(action_data) = tag {
            opcodes(action_data, &mut all);
        }
    }
    assert!(all.contains(&0x8F) && all.contains(&0x2A), "Try and Throw written: {all:?}");
    assert!(!all.contains(&0x8E), "still no DefineFunction2 at SWF 6");
}

/// A class of `lines` statements `trace(<n>);`, each about 10 bytes of actions.
fn class_of_traces(lines: usize) -> String {
    let body: String = (0..lines).map(|n| format!("        trace({});\n", 100_000 + n)).collect();
    format!("class Big {{\n    static function main(mc:MovieClip):Void {{\n{body}    }}\n}}\n")
}

#[test]
fn a_class_of_32k_of_actions_is_refused_like_mtasc() {
    let dir = TempDir::new("limit");
    dir.write("Big.as", &class_of_traces(5000));
    let out = dir.join("out.swf");
    let run = as2c(&["-header", "100:100:12", "-main", "-cp", &dir.s(""), "-out", &out.to_string_lossy(), "Big.as"]);
    assert_eq!(run.status.code(), Some(1));
    assert_eq!(stderr(&run).lines().next(), Some("Class Big excess 32K bytecode limit, please split it"));
    assert!(!out.exists(), "no output on error");

    dir.write("Big.as", &class_of_traces(2000));
    let run = as2c(&["-header", "100:100:12", "-main", "-cp", &dir.s(""), "-out", &out.to_string_lossy(), "Big.as"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(out.exists());
}

const ENTRY: &str = "class Entry {\n    static function main(mc:MovieClip):Void {\n        trace(\"probe\");\n    }\n}\n";
const FRAME: &str = "var segLength:Number = 30;\nfunction grow(n:Number):Number { return n * 2; }\ntrace(grow(segLength));\n";

/// The page's command line: a stage, a class with main, the reader's frame code.
#[test]
fn timeline_code_goes_onto_a_stage_after_the_classes_and_the_main_call() {
    let dir = TempDir::new("timeline");
    dir.write("Entry.as", ENTRY);
    let frame = dir.write("frame1.as", FRAME);
    let stage = dir.join("stage.swf");
    write_stage(&stage);
    let out = dir.s("movie.swf");
    let args = ["-swf", &stage.to_string_lossy(), "-out", &out, "-version", "8", "-cp", &dir.s(""), "-main", "Entry.as", "-timeline", &frame.to_string_lossy()];
    let run = as2c(&args);
    assert!(run.status.success(), "{}", stderr(&run));
    assert_eq!(stderr(&run), "", "no warning");
    let swf = parse(Path::new(&out));
    assert_eq!(
        swf.tags,
        ["FileAttributes", "Background", "Shape", "Place", "Sprite", "Class(__Packages.Entry)", "Init", "DoAction", "DoAction", "ShowFrame", "ShowFrame"],
        "the stage's own frame script replaced by the frame code, after the main call"
    );
    assert!(swf.strings.iter().any(|s| s == "MTASC_MAIN"), "the main call");
    assert!(swf.strings.iter().any(|s| s == "segLength") && swf.strings.iter().any(|s| s == "grow"), "the frame code");
    // Without -version the stage's own is kept.
    let run = as2c(&["-swf", &stage.to_string_lossy(), "-out", &out, "-timeline", &frame.to_string_lossy()]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert_eq!(parse(Path::new(&out)).version, 8);
}

#[test]
fn every_timeline_mistake_is_one_line_and_exit_1() {
    let dir = TempDir::new("timeline-misuse");
    let frame = dir.write("frame1.as", FRAME);
    let class_file = dir.write("Entry.as", ENTRY);
    let stage = dir.join("stage.swf");
    write_stage(&stage);
    let (stage, frame, class_file) = (stage.to_string_lossy().into_owned(), frame.to_string_lossy().into_owned(), class_file.to_string_lossy().into_owned());
    let missing = dir.s("nowhere.as");
    let cases: [(Vec<String>, String); 5] = [
        (vec!["-timeline".into(), missing.clone()], format!("File not found {missing}")),
        (vec!["-timeline".into(), format!("0:{frame}")], format!("Invalid frame 0 for -timeline 0:{frame} (frames count from 1)")),
        (vec!["-timeline".into(), format!("3:{frame}")], "Frame 3 not found in SWF".into()),
        (
            vec!["-timeline".into(), class_file.clone()],
            format!("{class_file}:1: characters 0-5 : parse error Classes may only be defined in external ActionScript 2.0 class scripts"),
        ),
        (vec!["-timeline".into(), frame.clone(), "-timeline".into(), format!("1:{frame}")], format!("Frame 1 is given twice: -timeline {frame} and {frame}")),
    ];
    for (extra, message) in cases {
        let out = dir.s("out.swf");
        let mut args: Vec<&str> = vec!["-swf", &stage, "-out", &out];
        args.extend(extra.iter().map(String::as_str));
        let run = as2c(&args);
        assert_eq!(run.status.code(), Some(1), "{args:?}: {}", stderr(&run));
        assert_eq!(stderr(&run), format!("{message}\n"), "{args:?}");
        assert!(!dir.join("out.swf").exists(), "{args:?}: no SWF written");
    }
}

#[test]
fn timeline_code_errors_are_at_the_frame_files_lines() {
    let dir = TempDir::new("timeline-error");
    let frame = dir.write("frame1.as", "var a = 1;\n\nvar n:Number = \"a\";\n");
    let out = dir.s("out.swf");
    let run = as2c(&["-header", "100:100:24", "-out", &out, "-timeline", &frame.to_string_lossy()]);
    assert_eq!(run.status.code(), Some(1));
    assert_eq!(stderr(&run), format!("{}:3: characters 15-18 : type error String should be Number\n", frame.to_string_lossy()));
    assert!(!dir.join("out.swf").exists());
}
