//! Where classes come from: the intrinsic class files embedded in the compiler (`std8/`
//! for SWF 8 and later, then `std/`), then the `-cp` directories.
//!
//! MTASC 1.14 builds its class path as: every `-cp` argument (a later `-cp` is searched
//! before an earlier one; within one argument, `;`-separated entries in order), the
//! current directory, the root `/` (so that absolute file names work), and its installed
//! `std8/` and `std/`, and it searches `std8/` and `std/` first of all: a class of the
//! user's named like an intrinsic one (a `Color.as` of one's own) is never read. The
//! embedded std comes first here too.

use std::borrow::Cow;
use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

use crate::ast::TypePath;
use crate::error::Diagnostic;

mod embedded {
    include!(concat!(env!("OUT_DIR"), "/embedded_std.rs"));
}

/// One place classes are looked up in.
enum Entry {
    /// A directory prefix, `""` (current directory) or ending in `/`.
    Dir(String),
    /// Files held in memory (the embedded std, or sources given by a test), by path
    /// inside the set; `label` prefixes the path when it is printed.
    Files { label: String, files: BTreeMap<String, Cow<'static, str>> },
}

pub struct ClassPath {
    entries: Vec<Entry>,
}

impl ClassPath {
    /// The class path for `-cp` arguments as given on the command line, in order, and
    /// the target SWF version.
    pub fn new(cp_args: &[String], version: u8) -> ClassPath {
        let mut cp = ClassPath::empty();
        cp.add_embedded_std(version);
        cp.entries.extend(ClassPath::user_only(cp_args).entries);
        cp
    }

    /// The user's directories, the current directory and `/`, without any std.
    pub fn user_only(cp_args: &[String]) -> ClassPath {
        let mut entries = Vec::new();
        for arg in cp_args.iter().rev() {
            for dir in arg.split(';').filter(|d| !d.is_empty()) {
                entries.push(Entry::Dir(normalize_dir(dir)));
            }
        }
        entries.push(Entry::Dir(String::new()));
        entries.push(Entry::Dir("/".to_string()));
        ClassPath { entries }
    }

    /// An empty class path (tests add in-memory files to it).
    pub fn empty() -> ClassPath {
        ClassPath { entries: Vec::new() }
    }

    /// Appends the embedded `std8/` (SWF 8 and later) and `std/`.
    pub fn add_embedded_std(&mut self, version: u8) {
        if version >= 8 {
            self.add_files("std8/", embedded::STD8.iter().map(|(p, t)| (p.to_string(), Cow::Borrowed(*t))));
        }
        self.add_files("std/", embedded::STD.iter().map(|(p, t)| (p.to_string(), Cow::Borrowed(*t))));
    }

    /// Appends a directory to search after the entries already there.
    pub fn add_dir(&mut self, dir: &str) {
        self.entries.push(Entry::Dir(normalize_dir(dir)));
    }

    /// Appends a set of in-memory files (`a/b/C.as` → text), printed as `label` + path.
    pub fn add_files<I>(&mut self, label: &str, files: I)
    where
        I: IntoIterator<Item = (String, Cow<'static, str>)>,
    {
        self.entries.push(Entry::Files { label: label.to_string(), files: files.into_iter().collect() });
    }

    /// The entries in search order, as `-v` prints them (MTASC's `Classpath :` line):
    /// directories as prefixes (`""` the current one), the embedded std by its label.
    pub fn describe(&self) -> String {
        let names: Vec<&str> = self
            .entries
            .iter()
            .map(|e| match e {
                Entry::Dir(dir) => dir.as_str(),
                Entry::Files { label, .. } => label.as_str(),
            })
            .collect();
        names.join(";")
    }

    /// Finds `a/b/C.as` for `a.b.C` in each entry in order: (path to print, text; the
    /// embedded std's borrowed, not copied).
    pub fn find(&self, path: &TypePath) -> Option<(String, Cow<'static, str>)> {
        let relative = relative_file(path);
        self.entries.iter().find_map(|entry| entry_lookup(entry, &relative))
    }

    /// The class a file named on the command line stands for. A file under one of the
    /// `-cp` directories is named relative to it (`as2/a/B.as` with `-cp as2` is `a.B`);
    /// any other file is named as MTASC 1.14 does: its directories are the package and
    /// its base name without extension the class (`src/Main.as` is `src.Main`; MTASC then
    /// accepts the class the file declares, as the typer does for roots).
    pub fn class_of_file(&self, file: &str) -> TypePath {
        let file = strip_dot_slash(&file.replace('\\', "/")).to_string();
        for entry in &self.entries {
            if let Entry::Dir(dir) = entry {
                let dir = strip_dot_slash(dir);
                if dir.is_empty() || dir == "/" {
                    continue;
                }
                if let Some(rest) = file.strip_prefix(dir) {
                    return class_name(rest);
                }
            }
        }
        class_name(&file)
    }

    /// MTASC's `-pack a/b`: every `.as` file of the first class path entry holding the
    /// package directory, as classes, sorted by name. The second value is MTASC's warning
    /// when no entry has the package.
    pub fn package_classes(&self, package: &str) -> (Vec<TypePath>, Option<Diagnostic>) {
        let package_dir = normalize_dir(&package.replace('\\', "/"));
        for entry in &self.entries {
            let files = entry_list_package(entry, &package_dir);
            if !files.is_empty() {
                let classes = files.iter().map(|f| class_name(&format!("{package_dir}{f}"))).collect();
                return (classes, None);
            }
        }
        let warning = Diagnostic { warning: true, ..Diagnostic::plain(format!("package {package} not found")) };
        (Vec::new(), Some(warning))
    }
}

/// MTASC's `-exclude file`: the classes listed one a line (`a.b.C`), not to be generated.
/// The classes `-exclude` names, checked but not generated: full class names, or `a.b.*`
/// for every class of a package and its subpackages.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Excludes(BTreeSet<String>);

impl Excludes {
    /// MTASC's `exclude_file`: each argument is a file listing classes one a line or, when
    /// no such file can be read, the class names themselves, `;`-separated.
    pub fn read(args: &[String]) -> Excludes {
        let lists = args.iter().map(|arg| fs::read_to_string(arg).unwrap_or_else(|_| arg.replace(';', "\n")));
        Excludes(lists.flat_map(|text| parse_exclude_list(&text)).collect())
    }

    pub fn of<'a>(entries: impl IntoIterator<Item = &'a str>) -> Excludes {
        Excludes(entries.into_iter().map(str::to_string).collect())
    }

    pub fn extend(&mut self, other: Excludes) {
        self.0.extend(other.0);
    }

    pub fn contains(&self, path: &TypePath) -> bool {
        self.0.contains(&path.dotted())
            || (1..=path.package.len()).any(|n| self.0.contains(&format!("{}.*", path.package[..n].join("."))))
    }
}

/// The non-empty lines of an exclude list, trimmed (a `\r` of Windows line ends included).
fn parse_exclude_list(text: &str) -> BTreeSet<String> {
    text.lines().map(str::trim).filter(|l| !l.is_empty()).map(str::to_string).collect()
}

/// `a.b.C` → `a/b/C.as`
fn relative_file(path: &TypePath) -> String {
    let mut s = String::new();
    for p in &path.package {
        s.push_str(p);
        s.push('/');
    }
    s.push_str(&path.name);
    s.push_str(".as");
    s
}

fn entry_lookup(entry: &Entry, relative: &str) -> Option<(String, Cow<'static, str>)> {
    match entry {
        Entry::Dir(dir) => {
            let full = format!("{dir}{relative}");
            if !Path::new(&full).is_file() {
                return None;
            }
            fs::read(&full).ok().map(|bytes| (full, Cow::Owned(decode_source(bytes))))
        }
        Entry::Files { label, files } => files.get(relative).map(|t| (format!("{label}{relative}"), t.clone())),
    }
}

/// Sources are UTF-8; invalid bytes (old Latin-1 files) are replaced rather than
/// refused. A byte-order mark stays: the lexer skips it, and MTASC counts its three
/// bytes in the positions of the first line.
fn decode_source(bytes: Vec<u8>) -> String {
    match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => String::from_utf8_lossy(e.as_bytes()).into_owned(),
    }
}

/// The `.as` file names directly inside `package_dir` (ending in `/`) of one entry, sorted.
fn entry_list_package(entry: &Entry, package_dir: &str) -> Vec<String> {
    let mut names: Vec<String> = match entry {
        Entry::Dir(dir) => match fs::read_dir(format!("{dir}{package_dir}")) {
            Ok(rd) => rd
                .flatten()
                .filter(|e| e.path().is_file())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect(),
            Err(_) => Vec::new(),
        },
        Entry::Files { files, .. } => files
            .keys()
            .filter_map(|k| k.strip_prefix(package_dir))
            .filter(|rest| !rest.contains('/'))
            .map(str::to_string)
            .collect(),
    };
    names.retain(|n| n.to_ascii_lowercase().ends_with(".as"));
    names.sort();
    names
}

/// A class path directory as a prefix: `as2` → `as2/`.
fn normalize_dir(dir: &str) -> String {
    if dir.is_empty() {
        "./".to_string()
    } else if dir.ends_with('/') || dir.ends_with('\\') {
        dir.to_string()
    } else {
        format!("{dir}/")
    }
}

fn strip_dot_slash(mut s: &str) -> &str {
    while let Some(rest) = s.strip_prefix("./") {
        s = rest;
    }
    s
}

/// MTASC's `class_name`: the directories of a file name are the package (a leading `.`
/// dropped), its base name without the last extension is the class.
pub fn class_name(file: &str) -> TypePath {
    let parts: Vec<&str> = file.split(['/', '\\']).collect();
    let (base, dirs) = parts.split_last().expect("split yields at least one part");
    let mut package: Vec<String> = dirs.iter().filter(|d| !d.is_empty()).map(|d| d.to_string()).collect();
    if package.first().map(String::as_str) == Some(".") {
        package.remove(0);
    }
    let name = match base.rfind('.') {
        Some(i) if i > 0 => &base[..i],
        _ => base,
    };
    TypePath { package, name: name.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(p: &[&str], n: &str) -> TypePath {
        TypePath { package: p.iter().map(|s| s.to_string()).collect(), name: n.to_string() }
    }

    #[test]
    fn class_name_follows_mtasc() {
        assert_eq!(class_name("Ch14_01.as"), path(&[], "Ch14_01"));
        assert_eq!(class_name("./Ch14_01.as"), path(&[], "Ch14_01"));
        assert_eq!(class_name("src/flash/geom/Point.as"), path(&["src", "flash", "geom"], "Point"));
        assert_eq!(class_name("a\\B.as"), path(&["a"], "B"));
        assert_eq!(class_name("Main"), path(&[], "Main"));
    }

    #[test]
    fn files_under_a_class_path_dir_are_named_relative_to_it() {
        let cp = ClassPath::user_only(&["as2".to_string()]);
        assert_eq!(cp.class_of_file("as2/Ch14_01.as"), path(&[], "Ch14_01"));
        assert_eq!(cp.class_of_file("./as2/ik/Segment.as"), path(&["ik"], "Segment"));
        assert_eq!(cp.class_of_file("Ch14_01.as"), path(&[], "Ch14_01"));
        assert_eq!(cp.class_of_file("other/X.as"), path(&["other"], "X"));
    }

    #[test]
    fn later_cp_arguments_are_searched_first_and_semicolons_split() {
        let cp = ClassPath::user_only(&["a;b".to_string(), "c".to_string()]);
        assert_eq!(cp.describe(), "c/;a/;b/;;/");
    }

    #[test]
    fn find_searches_entries_in_order() {
        let mut cp = ClassPath::empty();
        cp.add_files("first/", vec![("a/B.as".to_string(), Cow::Borrowed("class a.B {}"))]);
        cp.add_files("second/", vec![
            ("a/B.as".to_string(), Cow::Borrowed("shadowed")),
            ("C.as".to_string(), Cow::Borrowed("class C {}")),
        ]);
        assert_eq!(cp.find(&path(&["a"], "B")), Some(("first/a/B.as".to_string(), Cow::Borrowed("class a.B {}"))));
        assert_eq!(cp.find(&path(&[], "C")), Some(("second/C.as".to_string(), Cow::Borrowed("class C {}"))));
        assert_eq!(cp.find(&path(&[], "D")), None);
    }

    #[test]
    fn find_reads_directories() {
        let temp = tempfile::Builder::new().prefix("as2c-cp-test-").tempdir().unwrap();
        let dir = temp.path();
        fs::create_dir_all(dir.join("pk")).unwrap();
        fs::write(dir.join("pk/K.as"), "\u{feff}class pk.K {}").unwrap();
        fs::write(dir.join("pk/L.as"), "class pk.L {}").unwrap();
        fs::write(dir.join("pk/notes.txt"), "x").unwrap();
        let d = dir.to_string_lossy().into_owned();
        let cp = ClassPath::user_only(std::slice::from_ref(&d));
        let (shown, text) = cp.find(&path(&["pk"], "K")).unwrap();
        assert_eq!(shown, format!("{d}/pk/K.as"));
        assert_eq!(text, "\u{feff}class pk.K {}");
        let (classes, warning) = cp.package_classes("pk");
        assert_eq!(classes, vec![path(&["pk"], "K"), path(&["pk"], "L")]);
        assert!(warning.is_none());
        let (none, warning) = cp.package_classes("nothere");
        assert!(none.is_empty());
        assert_eq!(warning.unwrap().message, "package nothere not found");
    }

    #[test]
    fn exclude_lists_are_trimmed_lines() {
        let set = parse_exclude_list("a.B\r\n\n  C  \n");
        assert_eq!(set.into_iter().collect::<Vec<_>>(), vec!["C".to_string(), "a.B".to_string()]);
    }

    #[test]
    fn an_exclude_argument_that_is_no_file_lists_the_classes_itself() {
        let excludes = Excludes::read(&["/nonexistent/dir/x.B; C".to_string()]);
        assert_eq!(excludes, Excludes::of(["/nonexistent/dir/x.B", "C"]));
    }

    #[test]
    fn exclude_entries_may_name_whole_packages() {
        let tp = |dotted: &str| {
            let mut parts: Vec<String> = dotted.split('.').map(str::to_string).collect();
            let name = parts.pop().unwrap();
            TypePath { package: parts, name }
        };
        assert!(Excludes::of(["a.B"]).contains(&tp("a.B")));
        assert!(Excludes::of(["a.*"]).contains(&tp("a.b.C")));
        assert!(Excludes::of(["a.b.*"]).contains(&tp("a.b.C")));
        assert!(!Excludes::of(["a.b.*"]).contains(&tp("a.C")));
        assert!(!Excludes::of(["B"]).contains(&tp("a.B")));
    }

    #[test]
    fn embedded_std_is_sorted() {
        for table in [embedded::STD, embedded::STD8] {
            let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
            let mut sorted = names.clone();
            sorted.sort();
            assert_eq!(names, sorted);
        }
    }
}
