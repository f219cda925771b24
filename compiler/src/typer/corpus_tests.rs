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

fn type_with(files: &[(&str, &str)], opts: &TyperOptions) -> Result<Typed, String> {
    let mut cp = ClassPath::empty();
    cp.add_files("", files.iter().map(|(p, t)| (p.to_string(), Cow::Owned(t.to_string()))));
    cp.add_embedded_std(8);
    let root = crate::classpath::class_name(files[0].0);
    let mut sources = SourceMap::default();
    type_program(&cp, &[root], opts, &mut sources).map_err(|f| sources.render(&f.error, PosStyle::Java))
}

/// An mx class whose body MTASC itself rejects (eval takes a String) and whose getter and
/// setter disagree, used by an application class.
const MX_FILES: &[(&str, &str)] = &[
    (
        "App.as",
        "import mx.fx.Fade;\nclass App {\n\tstatic function main(mc:MovieClip):Void {\n\t\tvar f:Fade = new Fade(mc);\n\t\tf.easing = null;\n\t}\n}\n",
    ),
    (
        "mx/fx/Fade.as",
        "class mx.fx.Fade {\n\
         \tprivate var _e:Object;\n\
         \tfunction Fade(mc:MovieClip) {}\n\
         \tfunction set easing(e:Object):Void { if (typeof e == \"string\") e = eval(e); _e = e; }\n\
         \tfunction get easing():Function { return Function(_e); }\n\
         }\n",
    ),
];

#[test]
fn without_mx_the_mx_package_is_typed_like_any_other() {
    let err = type_with(MX_FILES, &TyperOptions { version: 8, ..TyperOptions::default() }).unwrap_err();
    // The getter disagrees with the setter declared before it (MTASC reports it there).
    assert!(err.starts_with("mx/fx/Fade.as:4: "), "{err}");
    assert!(err.ends_with(" : type error Object should be Function"), "{err}");
}

#[test]
fn with_mx_the_mx_package_gives_signatures_only_and_is_not_generated() {
    let opts = TyperOptions { version: 8, components: true, ..TyperOptions::default() };
    let typed = type_with(MX_FILES, &opts).unwrap_or_else(|e| panic!("false error: {e}"));
    let names: Vec<String> = typed.program.classes.iter().map(|c| c.path.dotted()).collect();
    assert_eq!(names, vec!["App".to_string()]);
}

#[test]
fn with_mx_an_application_still_gets_the_mx_signatures_checked() {
    let files = [
        ("App.as", "import mx.fx.Fade;\nclass App {\n\tfunction f(mc:MovieClip):Void {\n\t\tvar n:Number = (new Fade(mc)).easing;\n\t}\n}\n"),
        MX_FILES[1],
    ];
    let opts = TyperOptions { version: 8, components: true, ..TyperOptions::default() };
    let err = type_with(&files, &opts).unwrap_err();
    // The setter came first: the property keeps its type, Object.
    assert!(err.ends_with(" : type error Object should be Number"), "{err}");
    assert!(err.starts_with("App.as:4: "), "{err}");
}

#[test]
fn net_connection_subclasses_may_call_add_header() {
    // MTASC's std declares NetConnection.addHeader() untyped: a remoting connection class
    // calls it unqualified with a header name, a flag and an object.
    assert_types(&[(
        "Gateway.as",
        "class Gateway extends NetConnection {\n\
         \tfunction login(user:String, pass:String):Void {\n\
         \t\taddHeader(\"Credentials\", false, {userid: user, password: pass});\n\
         \t}\n\
         }\n",
    )]);
}
