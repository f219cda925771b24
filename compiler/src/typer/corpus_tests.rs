//! Cases met typing real AS2 libraries written for MTASC: each is a small program that
//! MTASC 1.14 accepts (or rejects, where noted) and that as2c must judge the same way.

use std::borrow::Cow;

use super::*;
use crate::error::PosStyle;

fn type_files(files: &[(&str, &str)]) -> Result<Typed, String> {
    let mut cp = ClassPath::empty();
    cp.add_files("", files.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(8);
    let root = crate::classpath::class_name(files[0].0);
    let mut sources = SourceMap::default();
    let opts = TyperOptions { version: 8, ..TyperOptions::default() };
    type_program(&cp, &[root], &opts, &mut sources).map_err(|f| sources.render(&f.error, PosStyle::Java))
}

fn assert_types(files: &[(&str, &str)]) {
    if let Err(e) = type_files(files) {
        panic!("false error: {e}");
    }
}

#[test]
fn register_class_takes_any_object_as_the_class() {
    // MTASC's Object.registerClass(name:String, theClass:Object): libraries pass class
    // objects kept in Object-typed variables.
    assert_types(&[(
        "Linker.as",
        "class Linker {\n\
         \tstatic function link(id:String, cls:Object):Boolean {\n\
         \t\treturn Object.registerClass(id, cls);\n\
         \t}\n\
         }\n",
    )]);
}
