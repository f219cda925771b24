//! Every intrinsic class file in `std/` and `std8/` parses, and declares the class its path
//! names (`flash/geom/Point.as` declares `flash.geom.Point`), so that the class path finds
//! each class where the typer will look for it. Then the typer loads every class of each
//! library (so every type a declaration names must exist) and types calls of the API
//! written as the player's documentation writes them.

use std::fs;
use std::path::{Path, PathBuf};

use as2c::ast::TypePath;
use as2c::classpath::ClassPath;
use as2c::error::{FileId, PosStyle, SourceFile, SourceMap};
use as2c::parser::parse_module;
use as2c::typer::{type_program, TyperOptions};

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

/// Every class name the library of `version` offers: std8's and std's for 8, std's for 7.
fn library_classes(version: u8) -> Vec<String> {
    let dirs: &[&str] = if version >= 8 { &["std8", "std"] } else { &["std"] };
    let mut names: Vec<String> = Vec::new();
    for dir in dirs {
        let root = library_root(dir);
        for file in as_files(&root) {
            let name = class_name_for(&root, &file);
            if !names.contains(&name) {
                names.push(name);
            }
        }
    }
    names.sort();
    names
}

/// A program with one field typed by each library class, so that the typer loads every
/// class and resolves every type its declarations name; plus calls of the API as the
/// player's documentation writes them.
fn program_using(classes: &[String], calls: &str) -> String {
    let mut text = String::from("class Main\n{\n");
    for (i, name) in classes.iter().filter(|n| n.as_str() != "TopLevel").enumerate() {
        text.push_str(&format!("\tvar field{i}:{name};\n"));
    }
    text.push_str("\tstatic function main(mc:MovieClip):Void\n\t{\n");
    text.push_str(calls);
    text.push_str("\t}\n}\n");
    text
}

const FLASH7_CALLS: &str = r#"
		var t:Number = getTimer();
		trace("t " + t + random(10) + int(2.5) + parseInt("ff", 16) + parseFloat("1.5"));
		var id:Number = setInterval(function() {}, 100);
		clearInterval(id);
		trace(isNaN(NaN) + " " + isFinite(Infinity) + escape("a b") + unescape("%20"));
		var c:MovieClip = mc.createEmptyMovieClip("c", mc.getNextHighestDepth());
		c.lineStyle(1, 0xFF0000, 100);
		c.beginFill(0x00FF00, 50);
		c.moveTo(0, 0);
		c.curveTo(5, 5, 10, 0);
		c.lineTo(0, 0);
		c.endFill();
		c.onEnterFrame = function() {};
		c.onPress = function() {};
		var hit:Boolean = c.hitTest(_root._xmouse, _root._ymouse, true) || c.hitTest(mc);
		var b:Object = c.getBounds(_root);
		var p:Object = {x: 1, y: 2};
		c.localToGlobal(p);
		c._x = Stage.width / 2;
		c._rotation = Math.atan2(1, 2) * 180 / Math.PI;
		if (Key.isDown(Key.LEFT) || Key.getCode() == Key.SPACE) c.stop();
		Key.addListener({onKeyDown: function() {}});
		Mouse.addListener({onMouseMove: function() {}});
		Stage.addListener({onResize: function() {}});
		Stage.scaleMode = "noScale";
		var os:String = System.capabilities.os;
		System.security.allowDomain("*");
		var when:Date = new Date(2006, 0, 1);
		var year:Number = when.getFullYear();
		var e:Error = new Error("x");
		var s:String = String.fromCharCode(65, 66).toUpperCase().substr(0, 1);
		var a:Array = [3, 1, 2];
		a.sort(Array.NUMERIC);
		a.push(4, 5);
		var f:TextFormat = new TextFormat("_sans", 12, 0x000000, true);
		var col:Color = new Color(c);
		col.setRGB(0xFF0000);
		var snd:Sound = new Sound(c);
		snd.setVolume(50);
		var lv:LoadVars = new LoadVars();
		lv.anything = 1;
		var x:XML = new XML("<a b='1'/>");
		var first:XMLNode = x.firstChild;
		var so:SharedObject = SharedObject.getLocal("k");
		so.data.n = 1;
		var mcl:MovieClipLoader = new MovieClipLoader();
		mcl.addListener({onLoadInit: function(target:MovieClip) {}});
		var m:ContextMenu = new ContextMenu();
		m.customItems.push(new ContextMenuItem("About", function() {}));
		c.menu = m;
		var broadcaster:Object = {};
		AsBroadcaster.initialize(broadcaster);
		Selection.setFocus(null);
		var o:Object = {};
		o.addProperty("v", function() { return 1; }, null);
		o.watch("v", function(name, oldValue, newValue) { return newValue; });
		var named:Boolean = o.hasOwnProperty("v");
		var n:Number = 255;
		var hex:String = n.toString(16);
		var m2:Number = Number.MAX_VALUE + Math.max(1, 2);
"#;

const FLASH8_CALLS: &str = r#"
		var tf:TextField = mc.createTextField("t", 1, 0, 0, 100, 20);
		tf.text = "hi";
		tf.antiAliasType = "advanced";
		var fmt:TextFormat = new TextFormat();
		fmt.letterSpacing = 2;
		tf.setTextFormat(fmt);
		var pt:flash.geom.Point = new flash.geom.Point(1, 2);
		var len:Number = pt.length + flash.geom.Point.distance(pt, new flash.geom.Point(0, 0));
		var r:flash.geom.Rectangle = new flash.geom.Rectangle(0, 0, 10, 10);
		var inside:Boolean = r.containsPoint(pt);
		var mat:flash.geom.Matrix = new flash.geom.Matrix();
		mat.createGradientBox(10, 10, 0, 0, 0);
		mc.beginGradientFill("linear", [0, 0xFFFFFF], [100, 100], [0, 255], mat);
		mc.filters = [new flash.filters.BlurFilter(4, 4, 2), new flash.filters.GlowFilter(0xFF0000)];
		mc.blendMode = "add";
		mc.cacheAsBitmap = true;
		var bmp:flash.display.BitmapData = new flash.display.BitmapData(10, 10, true, 0);
		bmp.fillRect(r, 0xFF00FF00);
		mc.attachBitmap(bmp, 2);
		mc.transform.colorTransform = new flash.geom.ColorTransform(1, 1, 1, 0.5);
		var here:Object = mc.getRect(mc);
		var right:Number = here.xMax;
		if (flash.external.ExternalInterface.available)
		{
			flash.external.ExternalInterface.addCallback("step", null, function() {});
			var answer:Object = flash.external.ExternalInterface.call("report", 1, "two", [3]);
		}
		var box:String = System.security.sandboxType;
"#;

/// Types `program_using(...)` in a directory of its own: `tag` keeps tests running at the
/// same time out of each other's way.
fn type_library_program(tag: &str, version: u8, calls: &str) -> Result<(), String> {
    let temp = tempfile::Builder::new().prefix(&format!("as2c-std-api-{tag}-{version}-")).tempdir().map_err(|e| e.to_string())?;
    let dir = temp.path();
    let program = program_using(&library_classes(version), calls);
    fs::write(dir.join("Main.as"), &program).map_err(|e| e.to_string())?;
    let cp = ClassPath::new(&[dir.to_string_lossy().into_owned()], version);
    let opts = TyperOptions { version, main: true, ..TyperOptions::default() };
    let mut sources = SourceMap::default();
    let result = type_program(&cp, &[TypePath::simple("Main")], &opts, &mut sources)
        .map(|_| ())
        .map_err(|f| format!("{}\n--- program ---\n{program}", sources.render(&f.error, PosStyle::Java)));
    result
}

#[test]
fn every_flash7_class_loads_and_its_api_types_as_documented() {
    type_library_program("flash7", 7, FLASH7_CALLS).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn every_flash8_class_loads_and_its_api_types_as_documented() {
    let calls = format!("{FLASH7_CALLS}{FLASH8_CALLS}");
    type_library_program("flash8", 8, &calls).unwrap_or_else(|e| panic!("{e}"));
}

/// The typer must really look at the library: a call the player does not have is refused.
#[test]
fn a_method_the_player_lacks_is_refused() {
    let err = type_library_program("refused", 8, "\t\tMath.cube(2);\n").expect_err("Math.cube is not in the player");
    assert!(err.contains("cube"), "{err}");
}
