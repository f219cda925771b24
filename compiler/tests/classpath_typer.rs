//! The class path and the typer together, on real directories.

use std::fs;

use as2c::ast::TypePath;
use as2c::classpath::ClassPath;
use as2c::error::{PosStyle, SourceMap};
use as2c::typer::{type_program, TyperOptions};

/// A fresh directory under the system temp dir, removed when dropped.
struct TempDir(tempfile::TempDir);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        TempDir(tempfile::Builder::new().prefix(&format!("as2c-{tag}-")).tempdir().unwrap())
    }

    fn write(&self, relative: &str, text: &str) {
        let path = self.0.path().join(relative);
        fs::create_dir_all(path.parent().unwrap()).unwrap();
        fs::write(path, text).unwrap();
    }

    fn path(&self) -> String {
        self.0.path().to_string_lossy().into_owned()
    }
}

fn opts() -> TyperOptions {
    TyperOptions { version: 8, main: true, ..TyperOptions::default() }
}

#[test]
fn a_file_under_a_cp_dir_loads_its_package_from_the_same_dir() {
    let dir = TempDir::new("cp-ok");
    dir.write("Main.as", "import ik.Segment;\nclass Main {\n    static function main(mc:MovieClip):Void {\n        var s:Segment = new Segment(mc);\n    }\n}\n");
    dir.write("ik/Segment.as", "class ik.Segment {\n    var clip:MovieClip;\n    function Segment(mc:MovieClip) { clip = mc; }\n}\n");
    let cp = ClassPath::new(&[dir.path()], 8);
    let root = cp.class_of_file(&format!("{}/Main.as", dir.path()));
    assert_eq!(root, TypePath::simple("Main"));
    let mut sources = SourceMap::default();
    let typed = type_program(&cp, &[root], &opts(), &mut sources).map_err(|f| sources.render(&f.error, PosStyle::Java));
    let typed = typed.unwrap();
    let names: Vec<String> = typed.program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["Main".to_string(), "ik.Segment".to_string()]);
    assert_eq!(typed.program.main_class, Some(TypePath::simple("Main")));
}

#[test]
fn errors_name_the_file_as_found_on_the_class_path() {
    let dir = TempDir::new("cp-err");
    dir.write("Main.as", "class Main {\n    var s:ik.Segment;\n}\n");
    dir.write("ik/Segment.as", "class ik.Segment {\n    function f():Void { return 1; }\n}\n");
    let cp = ClassPath::new(&[dir.path()], 8);
    let mut sources = SourceMap::default();
    let failure = type_program(&cp, &[TypePath::simple("Main")], &TyperOptions::default(), &mut sources).unwrap_err();
    let line = sources.render(&failure.error, PosStyle::Java);
    let col = "    function f():Void { return ".len();
    assert_eq!(line, format!("{}/ik/Segment.as:2: characters {}-{} : type error Number should be Void", dir.path(), col, col + 1));
}

#[test]
fn a_missing_root_is_reported_without_position() {
    let cp = ClassPath::new(&[], 8);
    let mut sources = SourceMap::default();
    let failure = type_program(&cp, &[TypePath::simple("Nowhere")], &TyperOptions::default(), &mut sources).unwrap_err();
    assert_eq!(sources.render(&failure.error, PosStyle::Java), "class not found : Nowhere");
}

#[test]
fn pack_lists_a_package_of_the_embedded_std8() {
    let cp = ClassPath::new(&[], 8);
    let (classes, warning) = cp.package_classes("flash/geom");
    assert!(warning.is_none());
    let names: Vec<String> = classes.iter().map(|c| c.dotted()).collect();
    assert!(names.contains(&"flash.geom.Point".to_string()), "{names:?}");
    assert!(names.contains(&"flash.geom.Rectangle".to_string()), "{names:?}");
    let (none, warning) = ClassPath::new(&[], 7).package_classes("flash/geom");
    assert!(none.is_empty());
    assert_eq!(
        SourceMap::default().render(&warning.unwrap(), PosStyle::Java),
        "Warning : package flash/geom not found"
    );
}

#[test]
fn the_embedded_std_is_searched_before_the_users_classes() {
    // MTASC looks in its std first: a user's Stage.as is never read (MTASC 1.14 prints
    // this same line for these two files).
    let dir = TempDir::new("cp-shadow");
    dir.write("Stage.as", "intrinsic class Stage {\n    static var depth:Number;\n}\n");
    dir.write("Main.as", "class Main {\n    var d:Number = Stage.depth;\n}\n");
    let cp = ClassPath::new(&[dir.path()], 8);
    let mut sources = SourceMap::default();
    let failure = type_program(&cp, &[TypePath::simple("Main")], &TyperOptions::default(), &mut sources).err().expect("Stage.depth is unknown");
    let line = sources.render(&failure.error, PosStyle::Java);
    assert!(line.ends_with("Main.as:2: characters 19-30 : type error Stage has no static field depth"), "{line}");
}

#[test]
fn command_line_with_files_packs_and_excludes() {
    use as2c::typer::{type_command_line, CommandLine};
    let dir = TempDir::new("cmdline");
    dir.write("src/Main.as", "class Main {\n    static function main():Void { var s = new shapes.Square(); }\n}\n");
    dir.write("src/shapes/Square.as", "class shapes.Square {\n}\n");
    dir.write("src/shapes/Circle.as", "class shapes.Circle {\n}\n");
    dir.write("exclude.txt", "shapes.Circle\r\n");
    let cps = [format!("{}/src", dir.path())];
    let files = [format!("{}/src/Main.as", dir.path())];
    let packs = ["shapes".to_string(), "nothing".to_string()];
    let excludes = [format!("{}/exclude.txt", dir.path())];
    let line = CommandLine { class_paths: &cps, files: &files, packs: &packs, exclude_files: &excludes, frames: &[] };
    let mut sources = SourceMap::default();
    let typed = type_command_line(&line, &opts(), &mut sources).unwrap();
    let names: Vec<String> = typed.program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["Main".to_string(), "shapes.Square".to_string()]);
    let warnings: Vec<String> = typed.warnings.iter().map(|w| sources.render(w, PosStyle::Java)).collect();
    assert_eq!(warnings, vec!["Warning : package nothing not found".to_string()]);
    // As MTASC, an argument that is no readable file lists the classes itself.
    let inline = ["shapes.Square;nothing.Here".to_string()];
    let line = CommandLine { exclude_files: &inline, ..line };
    let typed = type_command_line(&line, &opts(), &mut SourceMap::default()).unwrap();
    let names: Vec<String> = typed.program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["Main".to_string(), "shapes.Circle".to_string()]);
}

/// The conformance programs are valid AS2: each must pass the typer as MTASC would run it
/// (`-main -version 8 -cp tests/conformance/<name> Main.as`).
#[test]
fn every_conformance_program_passes_the_typer() {
    use as2c::typer::{type_command_line, CommandLine};
    let root = format!("{}/../tests/conformance", env!("CARGO_MANIFEST_DIR"));
    let mut dirs: Vec<String> = fs::read_dir(&root)
        .unwrap()
        .flatten()
        .filter(|e| e.path().join("Main.as").is_file())
        .map(|e| e.path().to_string_lossy().into_owned())
        .collect();
    dirs.sort();
    assert!(!dirs.is_empty());
    let mut failures = Vec::new();
    for dir in dirs {
        let cps = [dir.clone()];
        let files = ["Main.as".to_string()];
        let line = CommandLine { class_paths: &cps, files: &files, ..CommandLine::default() };
        let mut sources = SourceMap::default();
        match type_command_line(&line, &opts(), &mut sources) {
            Err(f) => failures.push(sources.render(&f.error, PosStyle::Java)),
            Ok(t) => t.warnings.iter().for_each(|w| eprintln!("{}", sources.render(w, PosStyle::Java))),
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
