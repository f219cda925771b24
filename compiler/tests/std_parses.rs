//! Every intrinsic class file in `std/` and `std8/` parses, and declares the class its path
//! names (`flash/geom/Point.as` declares `flash.geom.Point`), so that the class path finds
//! each class where the typer will look for it.

use std::fs;
use std::path::{Path, PathBuf};

use as2c::error::{FileId, SourceFile, SourceMap};
use as2c::parser::parse_module;

const STD_DIRS: [&str; 2] = ["std", "std8"];

fn library_root(dir: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(dir)
}

/// Every `.as` file under `dir`, sorted so that failures are listed in a stable order.
fn as_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(next) = pending.pop() {
        let entries = fs::read_dir(&next).unwrap_or_else(|e| panic!("cannot list {}: {e}", next.display()));
        for entry in entries {
            let path = entry.expect("directory entry").path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|ext| ext == "as") {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

/// `flash/geom/Point.as` → `flash.geom.Point`.
fn class_name_for(root: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(root).expect("file under its root").with_extension("");
    let parts: Vec<String> = relative.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
    parts.join(".")
}

/// What is wrong with one file, or `None` when it parses and is named after its path.
fn check_file(root: &Path, file: &Path) -> Option<String> {
    let shown = file.strip_prefix(root.parent().unwrap_or(root)).unwrap_or(file).display().to_string();
    let text = match fs::read_to_string(file) {
        Ok(text) => text,
        Err(e) => return Some(format!("{shown}: cannot read: {e}")),
    };
    let mut sources = SourceMap::default();
    let id: FileId = sources.add(SourceFile::new(shown.clone(), text.clone()));
    let module = match parse_module(id, &text) {
        Ok(module) => module,
        Err(diagnostic) => return Some(sources.render(&diagnostic, Default::default())),
    };
    let declared = module.class.path.dotted();
    let expected = class_name_for(root, file);
    if declared != expected {
        return Some(format!("{shown}: declares {declared}, its path says {expected}"));
    }
    if !module.class.is_intrinsic && !module.class.is_interface {
        return Some(format!("{shown}: {declared} is not declared intrinsic"));
    }
    None
}

#[test]
fn every_intrinsic_file_parses_and_is_named_after_its_path() {
    let mut problems = Vec::new();
    let mut checked = 0;
    for dir in STD_DIRS {
        let root = library_root(dir);
        for file in as_files(&root) {
            checked += 1;
            problems.extend(check_file(&root, &file));
        }
    }
    assert!(problems.is_empty(), "{} of {checked} intrinsic files are wrong:\n{}", problems.len(), problems.join("\n"));
    // Guards against the test passing because it found nothing to check.
    assert!(checked >= 70, "only {checked} intrinsic files found");
}

/// The classes the typer needs first, and the Flash 8 replacements of Flash 7 classes.
#[test]
fn the_core_classes_are_present() {
    let flash7 = ["TopLevel", "Object", "Function", "Array", "String", "Number", "Boolean", "Math", "MovieClip",
        "Stage", "Key", "Mouse", "Date", "Error", "TextField", "TextFormat"];
    let flash8 = ["MovieClip", "TextField", "TextFormat", "Button", "Video", "flash/external/ExternalInterface",
        "flash/geom/Point", "flash/geom/Rectangle", "flash/geom/Matrix", "flash/display/BitmapData"];
    let missing: Vec<String> = flash7
        .iter()
        .map(|name| ("std", *name))
        .chain(flash8.iter().map(|name| ("std8", *name)))
        .filter(|(dir, name)| !library_root(dir).join(format!("{name}.as")).is_file())
        .map(|(dir, name)| format!("{dir}/{name}.as"))
        .collect();
    assert!(missing.is_empty(), "missing: {}", missing.join(", "));
}

/// A std8 file replaces the std file of its class as a whole, so it must still declare
/// every member the Flash 7 file declares.
#[test]
fn flash8_replacements_keep_every_flash7_member() {
    let mut problems = Vec::new();
    let std8 = library_root("std8");
    let std7 = library_root("std");
    for file8 in as_files(&std8) {
        let relative = file8.strip_prefix(&std8).expect("under std8");
        let file7 = std7.join(relative);
        if !file7.is_file() {
            continue;
        }
        let names7 = member_names(&file7);
        let names8 = member_names(&file8);
        for name in names7.iter().filter(|n| !names8.contains(n)) {
            problems.push(format!("std8/{}: lacks {name} of the Flash 7 class", relative.display()));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

fn member_names(file: &Path) -> Vec<String> {
    let text = fs::read_to_string(file).expect("readable");
    let mut sources = SourceMap::default();
    let id = sources.add(SourceFile::new(file.display().to_string(), text.clone()));
    let module = parse_module(id, &text).unwrap_or_else(|d| panic!("{}", sources.render(&d, Default::default())));
    module
        .class
        .members
        .iter()
        .map(|m| match m {
            as2c::ast::Member::Var(v) => v.name.clone(),
            as2c::ast::Member::Function(f) => f.name.clone(),
        })
        .collect()
}
