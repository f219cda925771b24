//! A generated library of about 300 classes written the way real MTASC-era AS2 libraries
//! are (packages, imports, interfaces, inheritance chains, statics, getters and setters,
//! closures, the common Flash 7/8 intrinsic API), typed with zero errors and zero
//! warnings; a copy with one planted mistake must fail at that mistake.

use std::fmt::Write as _;
use std::fs;

use as2c::ast::TypePath;
use as2c::classpath::ClassPath;
use as2c::error::{PosStyle, SourceMap};
use as2c::typer::{type_program, TyperOptions};

/// Packages of shapes; each has a base class and a family of items.
const PACKAGES: usize = 8;
/// Items per package; every third item extends the previous one.
const ITEMS: usize = 28;
/// Movie clip subclasses using the drawing and display API.
const VIEWS: usize = 60;
/// Interfaces; every second one extends the one before.
const INTERFACES: usize = 12;

/// A fresh folder, removed when dropped.
struct TempDir(tempfile::TempDir);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        TempDir(tempfile::Builder::new().prefix(&format!("as2c-gen-{tag}-")).tempdir().unwrap())
    }

    fn path(&self) -> String {
        self.0.path().to_string_lossy().into_owned()
    }
}

/// One generated class: its dotted name and its source.
struct GenClass {
    name: String,
    text: String,
}

impl GenClass {
    fn new(name: String, text: String) -> GenClass {
        GenClass { name, text }
    }

    fn relative_file(&self) -> String {
        format!("{}.as", self.name.replace('.', "/"))
    }
}

fn interface_name(i: usize) -> String {
    format!("gen.api.IShape{i}")
}

/// `IShape{i}` declares `area{i}` and `label{i}`; odd ones extend the previous interface.
fn interface(i: usize) -> GenClass {
    let name = interface_name(i);
    let extends = if i % 2 == 1 { format!(" extends {}", interface_name(i - 1)) } else { String::new() };
    let text = format!(
        "interface {name}{extends} {{\n\
         \tfunction area{i}():Number;\n\
         \tfunction label{i}(prefix:String, depth:Number):String;\n\
         }}\n"
    );
    GenClass::new(name, text)
}

/// Every method an item must define to implement `IShape{i}` (and what it extends).
fn interface_methods(i: usize) -> Vec<usize> {
    if i % 2 == 1 { vec![i - 1, i] } else { vec![i] }
}

fn base_name(p: usize) -> String {
    format!("gen.p{p}.Base{p}")
}

fn item_name(p: usize, j: usize) -> String {
    format!("gen.p{p}.Item{p}_{j}")
}

/// The package base class: statics with initializers, a registry, getters and setters,
/// an event broadcaster mixed in with `AsBroadcaster`, closures over locals.
fn base(p: usize) -> GenClass {
    let name = base_name(p);
    let short = format!("Base{p}");
    let text = format!(
        r#"import gen.util.MathUtil;
import gen.util.Registry;

class {name} {{
	public static var COUNT:Number = 0;
	public static var DEFAULT_COLOR:Number = 0x336699;
	private static var registry:Object = {{}};
	static var __init = AsBroadcaster.initialize({short}.prototype);

	public var addListener:Function;
	public var removeListener:Function;
	public var broadcastMessage:Function;

	private var _x:Number;
	private var _y:Number;
	private var _color:Number;
	private var _tags:Array;
	private var _onChange:Function;

	function {short}(x:Number, y:Number) {{
		_x = (x == undefined) ? 0 : x;
		_y = (y == undefined) ? 0 : y;
		_color = DEFAULT_COLOR;
		_tags = new Array();
		COUNT++;
		{short}.registry["b" + COUNT] = this;
		Registry.put("{name}", this);
	}}

	public function get x():Number {{ return _x; }}
	public function set x(v:Number):Void {{ _x = v; changed("x"); }}
	public function get y():Number {{ return _y; }}
	public function set y(v:Number):Void {{ _y = v; changed("y"); }}
	public function get color():Number {{ return _color; }}
	public function set color(c:Number):Void {{ _color = c & 0xFFFFFF; }}
	public static function get total():Number {{ return COUNT; }}

	public function distanceTo(other:{short}):Number {{
		return MathUtil.distance(_x, _y, other.x, other.y);
	}}

	public function addTag(tag:String):Number {{
		_tags.push(tag);
		_tags.sort();
		return _tags.length;
	}}

	public function tags():String {{
		return _tags.join(",");
	}}

	public function onChange(handler:Function):Void {{
		_onChange = handler;
	}}

	private function changed(prop:String):Void {{
		var self:{short} = this;
		var fire = function(value) {{
			self.broadcastMessage("onShapeChanged", self, prop, value);
		}};
		fire(this[prop]);
		if (_onChange != null) {{
			_onChange.call(this, prop);
		}}
	}}

	public function describe():String {{
		return "[{short} x=" + _x + " y=" + _y + "]";
	}}

	public function toString():String {{
		return describe();
	}}

	public static function lookup(key:String):{short} {{
		return {short}(registry[key]);
	}}
}}
"#
    );
    GenClass::new(name, text)
}

/// An item: extends the package base or the previous item, implements an interface, uses
/// classes of another package through an import or a wildcard import, overrides with
/// `super` calls, switch, for-in, try/catch, casts and typeof/instanceof.
fn item(p: usize, j: usize) -> GenClass {
    let name = item_name(p, j);
    let short = format!("Item{p}_{j}");
    let chained = j % 3 == 2;
    let parent = if chained { item_name(p, j - 1) } else { base_name(p) };
    let parent_short = parent.rsplit('.').next().unwrap().to_string();
    let iface = (p * ITEMS + j) % INTERFACES;
    let other = (p + 1) % PACKAGES;
    let mut text = String::new();
    writeln!(text, "import {parent};").unwrap();
    writeln!(text, "import {};", interface_name(iface)).unwrap();
    if j.is_multiple_of(2) {
        writeln!(text, "import gen.p{other}.*;").unwrap();
    } else {
        writeln!(text, "import gen.p{other}.Base{other};").unwrap();
    }
    writeln!(text, "import gen.util.StringUtil;").unwrap();
    writeln!(text).unwrap();
    let iface_short = interface_name(iface).rsplit('.').next().unwrap().to_string();
    writeln!(text, "class {name} extends {parent_short} implements {iface_short} {{").unwrap();
    writeln!(text, "\tstatic var KIND:String = \"{short}\";").unwrap();
    writeln!(text, "\tstatic var instances:Array = new Array();").unwrap();
    writeln!(text, "\tprivate var size{j}:Number;").unwrap();
    writeln!(text, "\tprivate var peer:Base{other};").unwrap();
    writeln!(
        text,
        "\n\tfunction {short}(x:Number, y:Number, size:Number) {{\n\
         \t\tsuper(x, y{});\n\
         \t\tsize{j} = size;\n\
         \t\tpeer = new Base{other}(y, x);\n\
         \t\tinstances.push(this);\n\
         \t}}",
        if chained { ", size" } else { "" }
    )
    .unwrap();
    for k in interface_methods(iface) {
        writeln!(
            text,
            "\n\tpublic function area{k}():Number {{\n\
             \t\tvar s:Number = size{j} * {};\n\
             \t\treturn Math.round(s * s * Math.PI * 100) / 100;\n\
             \t}}\n\
             \n\tpublic function label{k}(prefix:String, depth:Number):String {{\n\
             \t\tvar out:String = prefix;\n\
             \t\tfor (var i:Number = 0; i < depth; i++) {{\n\
             \t\t\tout += \"-\";\n\
             \t\t}}\n\
             \t\treturn StringUtil.trim(out + KIND.toUpperCase());\n\
             \t}}",
            k + 1
        )
        .unwrap();
    }
    writeln!(
        text,
        "\n\tpublic function describe():String {{\n\
         \t\treturn super.describe() + \" {short}(\" + size{j} + \")\";\n\
         \t}}\n\
         \n\tpublic function classify(value):String {{\n\
         \t\tswitch (typeof(value)) {{\n\
         \t\t\tcase \"number\": return \"n\" + value;\n\
         \t\t\tcase \"string\": return \"s\" + String(value).length;\n\
         \t\t\tcase \"movieclip\": return \"m\" + MovieClip(value)._name;\n\
         \t\t\tdefault:\n\
         \t\t\t\tif (value instanceof Array) return \"a\" + value.length;\n\
         \t\t\t\treturn \"o\";\n\
         \t\t}}\n\
         \t}}\n\
         \n\tpublic function sumFields(o:Object):Number {{\n\
         \t\tvar total:Number = 0;\n\
         \t\tfor (var k:String in o) {{\n\
         \t\t\tif (typeof(o[k]) == \"number\") total += o[k];\n\
         \t\t}}\n\
         \t\treturn total;\n\
         \t}}\n\
         \n\tpublic function safeParse(s:String):Number {{\n\
         \t\ttry {{\n\
         \t\t\tif (s == null) throw new Error(\"null input\");\n\
         \t\t\treturn parseInt(s, 10);\n\
         \t\t}} catch (e:Error) {{\n\
         \t\t\ttrace(e.message);\n\
         \t\t\treturn NaN;\n\
         \t\t}} finally {{\n\
         \t\t\tsize{j} = isNaN(size{j}) ? 0 : size{j};\n\
         \t\t}}\n\
         \t}}\n\
         \n\tpublic static function make(n:Number):Array {{\n\
         \t\tvar list:Array = [];\n\
         \t\twhile (list.length < n) {{\n\
         \t\t\tlist.push(new {short}(list.length, n, n * 2));\n\
         \t\t}}\n\
         \t\treturn list;\n\
         \t}}\n\
         }}"
    )
    .unwrap();
    GenClass::new(name, text)
}

/// A movie clip subclass drawing itself and reacting to the mouse, keys and frames.
fn view(v: usize) -> GenClass {
    let name = format!("gen.view.View{v}");
    let short = format!("View{v}");
    let text = format!(
        r#"import flash.filters.BlurFilter;
import flash.filters.DropShadowFilter;
import flash.geom.Point;
import flash.geom.Rectangle;
import flash.geom.ColorTransform;
import flash.display.BitmapData;
import gen.util.Delegate;

class {name} extends MovieClip {{
	static var SYMBOL:String = "__Packages.{name}";
	static var linked:Boolean = Object.registerClass(SYMBOL, {short});

	private var label:TextField;
	private var speed:Number = {speed};
	private var dragging:Boolean = false;
	private var keyListener:Object;
	private var bitmap:BitmapData;
	private var intervalId:Number;

	function {short}() {{
		draw(40 + {v}, 0x{color:06X});
		label = createTextField("label", getNextHighestDepth(), 0, 0, 100, 20);
		var fmt:TextFormat = new TextFormat();
		fmt.font = "_sans";
		fmt.size = 11;
		fmt.bold = true;
		label.setNewTextFormat(fmt);
		label.text = "{short}";
		label.selectable = false;
		label.autoSize = "left";
		filters = [new BlurFilter(2, 2, 1), new DropShadowFilter(4, 45, 0, 0.5, 4, 4, 1, 1)];
		keyListener = new Object();
		keyListener.onKeyDown = Delegate.create(this, onKey);
		Key.addListener(keyListener);
		onEnterFrame = step;
		onPress = function() {{ this.startDrag(false); this.dragging = true; }};
		onRelease = onReleaseOutside = function() {{ this.stopDrag(); this.dragging = false; }};
		intervalId = setInterval(this, "tick", 1000 / 24);
	}}

	private function draw(size:Number, rgb:Number):Void {{
		clear();
		lineStyle(1, 0x000000, 100);
		beginFill(rgb, 80);
		moveTo(0, 0);
		lineTo(size, 0);
		curveTo(size * 1.2, size / 2, size, size);
		lineTo(0, size);
		lineTo(0, 0);
		endFill();
	}}

	private function step():Void {{
		if (dragging) return;
		_x += speed * Math.cos(_rotation * Math.PI / 180);
		_y += speed * Math.sin(_rotation * Math.PI / 180);
		if (_x > Stage.width || _x < 0) speed = -speed;
		var p:Point = new Point(_xmouse, _ymouse);
		localToGlobal(p);
		if (hitTest(p.x, p.y, true)) _alpha = 50; else _alpha = 100;
	}}

	private function onKey():Void {{
		var code:Number = Key.getCode();
		if (code == Key.LEFT) _rotation -= 5;
		else if (code == Key.RIGHT) _rotation += 5;
		else if (Key.isDown(Key.SPACE)) snapshot();
	}}

	public function tick():Void {{
		updateAfterEvent();
	}}

	public function snapshot():BitmapData {{
		var bounds:Object = getBounds(this);
		var w:Number = Math.ceil(bounds.xMax - bounds.xMin);
		var h:Number = Math.ceil(bounds.yMax - bounds.yMin);
		bitmap = new BitmapData(w, h, true, 0x00FFFFFF);
		bitmap.draw(this);
		var holder:MovieClip = _parent.createEmptyMovieClip("shot{v}", _parent.getNextHighestDepth());
		holder.attachBitmap(bitmap, 1, "auto", true);
		holder.transform.colorTransform = new ColorTransform(1, 1, 1, 0.5, 0, 0, 0, 0);
		var r:Rectangle = new Rectangle(0, 0, w, h);
		return bitmap;
	}}

	public function tint(rgb:Number):Void {{
		var c:Color = new Color(this);
		c.setRGB(rgb);
	}}

	public function destroy():Void {{
		clearInterval(intervalId);
		Key.removeListener(keyListener);
		delete onEnterFrame;
		if (bitmap != undefined) bitmap.dispose();
		removeMovieClip();
	}}

	public static function create(parent:MovieClip, depth:Number):{short} {{
		return {short}(parent.attachMovie(SYMBOL, "view" + depth, depth, {{_x: depth * 10, _y: 20}}));
	}}
}}
"#,
        speed = 1 + v % 5,
        color = (v * 0x10305) & 0xFFFFFF,
    );
    GenClass::new(name, text)
}

/// Hand-shaped utility classes as real libraries have them.
fn utilities() -> Vec<GenClass> {
    let mut list = Vec::new();
    list.push(GenClass::new(
        "gen.util.MathUtil".into(),
        r#"class gen.util.MathUtil {
	public static var EPSILON:Number = 0.000001;
	public static function distance(x1:Number, y1:Number, x2:Number, y2:Number):Number {
		var dx:Number = x2 - x1, dy:Number = y2 - y1;
		return Math.sqrt(dx * dx + dy * dy);
	}
	public static function clamp(v:Number, lo:Number, hi:Number):Number {
		return Math.max(lo, Math.min(hi, v));
	}
	public static function randomRange(lo:Number, hi:Number):Number {
		return lo + Math.random() * (hi - lo);
	}
	public static function toDegrees(rad:Number):Number { return rad * 180 / Math.PI; }
	public static function lawOfCosines(a:Number, b:Number, c:Number):Number {
		return Math.acos((b * b + c * c - a * a) / (2 * b * c));
	}
	public static function sign(v:Number):Number { return v < 0 ? -1 : (v > 0 ? 1 : 0); }
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.util.StringUtil".into(),
        r#"class gen.util.StringUtil {
	public static function trim(s:String):String {
		var start:Number = 0;
		var end:Number = s.length;
		while (start < end && s.charAt(start) == " ") start++;
		while (end > start && s.charAt(end - 1) == " ") end--;
		return s.substring(start, end);
	}
	public static function replace(s:String, what:String, by:String):String {
		return s.split(what).join(by);
	}
	public static function pad(n:Number, width:Number):String {
		var s:String = String(n);
		while (s.length < width) s = "0" + s;
		return s;
	}
	public static function startsWith(s:String, prefix:String):Boolean {
		return s.indexOf(prefix) == 0;
	}
	public static function format(template:String):String {
		var out:String = template;
		for (var i:Number = 1; i < arguments.length; i++) {
			out = replace(out, "{" + (i - 1) + "}", String(arguments[i]));
		}
		return out;
	}
	public static function code(s:String):Number {
		return s.charCodeAt(0) + String.fromCharCode(65).length;
	}
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.util.Delegate".into(),
        r#"class gen.util.Delegate {
	public static function create(target:Object, handler:Function):Function {
		var extra:Array = arguments.slice(2);
		var f = function() {
			var self:Function = arguments.callee;
			var all:Array = arguments.concat(self.extra);
			return self.handler.apply(self.target, all);
		};
		f.target = target;
		f.handler = handler;
		f.extra = extra;
		return f;
	}
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.util.Registry".into(),
        r#"class gen.util.Registry {
	private static var items:Object = new Object();
	private static var count:Number = 0;
	public static function put(key:String, value:Object):Void {
		if (items[key] == undefined) count++;
		items[key] = value;
	}
	public static function get(key:String):Object {
		return items[key];
	}
	public static function has(key:String):Boolean {
		return items[key] !== undefined;
	}
	public static function keys():Array {
		var out:Array = new Array();
		for (var k in items) out.push(k);
		return out;
	}
	public static function get size():Number { return count; }
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.util.Tween".into(),
        r#"import gen.util.Delegate;

class gen.util.Tween {
	private var target:Object;
	private var prop:String;
	private var from:Number;
	private var to:Number;
	private var frames:Number;
	private var frame:Number;
	private var ease:Function;
	private var beacon:MovieClip;
	public var onComplete:Function;

	function Tween(target:Object, prop:String, from:Number, to:Number, frames:Number, ease:Function) {
		this.target = target;
		this.prop = prop;
		this.from = from;
		this.to = to;
		this.frames = frames;
		this.frame = 0;
		this.ease = (ease != undefined) ? ease : Tween.linear;
		var depth:Number = _root.getNextHighestDepth();
		beacon = _root.createEmptyMovieClip("__tween" + depth, depth);
		beacon.onEnterFrame = Delegate.create(this, update);
	}
	public static function linear(t:Number, b:Number, c:Number, d:Number):Number {
		return c * t / d + b;
	}
	public static function easeOutQuad(t:Number, b:Number, c:Number, d:Number):Number {
		return -c * (t /= d) * (t - 2) + b;
	}
	private function update():Void {
		frame++;
		target[prop] = ease(frame, from, to - from, frames);
		if (frame >= frames) {
			beacon.removeMovieClip();
			if (onComplete) onComplete(this);
		}
	}
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.net.Loader".into(),
        r#"import gen.util.Delegate;

class gen.net.Loader {
	private var xml:XML;
	private var vars:LoadVars;
	private var so:SharedObject;
	private var lc:LocalConnection;
	public var items:Array;

	function Loader() {
		items = [];
		xml = new XML();
		xml.ignoreWhite = true;
		var self:Loader = this;
		xml.onLoad = function(ok:Boolean) {
			if (ok) self.parse(this.firstChild);
		};
		vars = new LoadVars();
		vars.onLoad = Delegate.create(this, onVars);
		so = SharedObject.getLocal("gen_prefs", "/");
		if (so.data.visits == undefined) so.data.visits = 0;
		so.data.visits++;
		so.flush();
		lc = new LocalConnection();
	}
	public function load(url:String):Void {
		xml.load(url);
		vars.sendAndLoad(url + "?mode=vars", vars, "POST");
	}
	public function parse(root:XMLNode):Number {
		for (var node:XMLNode = root.firstChild; node != null; node = node.nextSibling) {
			if (node.nodeType == 1) {
				items.push({name: node.nodeName, id: Number(node.attributes.id), text: node.firstChild.nodeValue});
			}
		}
		var doc:XML = new XML("<a b='1'><c/></a>");
		var first:XMLNode = doc.firstChild;
		first.appendChild(doc.createElement("d"));
		return items.length + first.childNodes.length;
	}
	private function onVars(success:Boolean):Void {
		if (success) trace(vars.toString() + " " + unescape(escape("a b")));
	}
	public function talk(message:String):Void {
		lc.send("gen_channel", "onMessage", message, getTimer());
	}
	public function bridge():Boolean {
		if (!flash.external.ExternalInterface.available) return false;
		flash.external.ExternalInterface.addCallback("ping", this, talk);
		return flash.external.ExternalInterface.call("pong", System.capabilities.version) != null;
	}
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.media.Player".into(),
        r#"class gen.media.Player {
	private var sound:Sound;
	private var nc:NetConnection;
	private var ns:NetStream;
	private var started:Date;
	public var volume:Number = 80;

	function Player(holder:MovieClip) {
		sound = new Sound(holder);
		sound.onSoundComplete = function() { trace("done"); };
		nc = new NetConnection();
		nc.connect(null);
		ns = new NetStream(nc);
		ns.onStatus = function(info:Object) { trace(info.code); };
		ns.setBufferTime(2);
		started = new Date();
	}
	public function play(url:String):Void {
		sound.loadSound(url, true);
		sound.setVolume(volume);
		ns.play(url + ".flv");
	}
	public function elapsed():Number {
		return (new Date()).getTime() - started.getTime();
	}
	public function stamp():String {
		var d:Date = started;
		return d.getFullYear() + "-" + (d.getMonth() + 1) + "-" + d.getDate() + " " + d.getHours() + ":" + d.getMinutes();
	}
	public function mute():Void {
		sound.setVolume(0);
		ns.pause(true);
	}
}
"#
        .into(),
    ));
    list.push(GenClass::new(
        "gen.ui.Menu".into(),
        r#"class gen.ui.Menu {
	private var menu:ContextMenu;
	private var host:MovieClip;

	function Menu(host:MovieClip) {
		this.host = host;
		menu = new ContextMenu();
		menu.hideBuiltInItems();
		menu.customItems.push(new ContextMenuItem("About", onAbout));
		host.menu = menu;
		Mouse.addListener(this);
		Stage.scaleMode = "noScale";
		Stage.align = "TL";
		Stage.addListener(this);
	}
	public function onAbout(obj:Object, item:ContextMenuItem):Void {
		getURL("http://example.invalid/", "_blank");
	}
	public function onMouseWheel(delta:Number):Void {
		host._y += delta;
	}
	public function onResize():Void {
		host._x = Stage.width / 2;
		host._y = Stage.height / 2;
	}
	public function focus(tf:TextField):Void {
		Selection.setFocus(tf);
		Selection.setSelection(0, tf.text.length);
	}
}
"#
        .into(),
    ));
    list
}

/// The entry point: builds something from every package and view.
fn main_class() -> GenClass {
    let mut text = String::new();
    writeln!(text, "import gen.util.*;\nimport gen.view.*;\nimport gen.net.Loader;\n").unwrap();
    writeln!(text, "class gen.app.Main {{").unwrap();
    writeln!(text, "\tstatic function main(root:MovieClip):Void {{").unwrap();
    writeln!(text, "\t\tvar all:Array = new Array();").unwrap();
    for p in 0..PACKAGES {
        for j in (0..ITEMS).step_by(5) {
            writeln!(text, "\t\tall = all.concat({}.make({}));", item_name(p, j), j + 1).unwrap();
        }
    }
    for v in (0..VIEWS).step_by(7) {
        writeln!(text, "\t\tvar v{v}:View{v} = View{v}.create(root, {});", v + 1).unwrap();
    }
    writeln!(
        text,
        "\t\tvar loader:Loader = new Loader();\n\
         \t\tloader.load(\"data.xml\");\n\
         \t\tvar fade:Tween = new Tween(root, \"_alpha\", 0, 100, 12, Tween.easeOutQuad);\n\
         \t\tfade.onComplete = function(t:Tween) {{ trace(t); }};\n\
         \t\t(new gen.media.Player(root)).play(\"song.mp3\");\n\
         \t\tvar menu:gen.ui.Menu = new gen.ui.Menu(root);\n\
         \t\ttrace(StringUtil.format(\"{{0}} shapes, {{1}} keys\", all.length, Registry.keys().length));\n\
         \t}}\n}}"
    )
    .unwrap();
    GenClass::new("gen.app.Main".into(), text)
}

fn corpus() -> Vec<GenClass> {
    let mut list: Vec<GenClass> = (0..INTERFACES).map(interface).collect();
    for p in 0..PACKAGES {
        list.push(base(p));
        list.extend((0..ITEMS).map(|j| item(p, j)));
    }
    list.extend((0..VIEWS).map(view));
    list.extend(utilities());
    list.push(main_class());
    list
}

fn write_corpus(dir: &TempDir, classes: &[GenClass]) {
    for c in classes {
        let path = dir.0.path().join(c.relative_file());
        fs::create_dir_all(path.parent().unwrap()).unwrap();
        fs::write(path, &c.text).unwrap();
    }
}

fn roots(classes: &[GenClass]) -> Vec<TypePath> {
    classes
        .iter()
        .map(|c| {
            let mut parts: Vec<String> = c.name.split('.').map(String::from).collect();
            let name = parts.pop().unwrap();
            TypePath { package: parts, name }
        })
        .collect()
}

fn opts() -> TyperOptions {
    TyperOptions { version: 8, main: true, ..TyperOptions::default() }
}

#[test]
fn the_generated_corpus_has_about_three_hundred_classes_in_packages() {
    let classes = corpus();
    assert!(classes.len() >= 300, "{} classes", classes.len());
    let packages: std::collections::BTreeSet<&str> = classes.iter().map(|c| c.name.rsplit_once('.').unwrap().0).collect();
    assert!(packages.len() >= 12, "{packages:?}");
}

#[test]
fn the_generated_corpus_types_with_no_error_and_no_warning() {
    let classes = corpus();
    let dir = TempDir::new("clean");
    write_corpus(&dir, &classes);
    let cp = ClassPath::new(&[dir.path()], 8);
    let mut sources = SourceMap::default();
    let typed = match type_program(&cp, &roots(&classes), &opts(), &mut sources) {
        Ok(t) => t,
        Err(f) => panic!("{}", sources.render(&f.error, PosStyle::Java)),
    };
    let warnings: Vec<String> = typed.warnings.iter().map(|w| sources.render(w, PosStyle::Java)).collect();
    assert!(warnings.is_empty(), "{warnings:#?}");
    assert_eq!(typed.program.classes.len(), classes.len(), "every generated class is generated, no intrinsic");
    assert_eq!(typed.program.main_class, Some(TypePath { package: vec!["gen".into(), "app".into()], name: "Main".into() }));
}

#[test]
fn each_generated_class_types_alone_as_a_root() {
    let classes = corpus();
    let dir = TempDir::new("alone");
    write_corpus(&dir, &classes);
    let cp = ClassPath::new(&[dir.path()], 8);
    let no_main = TyperOptions { version: 8, ..TyperOptions::default() };
    for root in roots(&classes).into_iter().step_by(9) {
        let mut sources = SourceMap::default();
        if let Err(f) = type_program(&cp, std::slice::from_ref(&root), &no_main, &mut sources) {
            panic!("{}: {}", root.dotted(), sources.render(&f.error, PosStyle::Java));
        }
    }
}

/// Types the corpus with `class`'s text changed by `edit`: the rendered error.
fn first_error_with(class: &str, edit: impl Fn(&str) -> String, tag: &str) -> (String, String) {
    let mut classes = corpus();
    let victim = classes.iter_mut().find(|c| c.name == class).unwrap();
    let edited = edit(&victim.text);
    assert_ne!(edited, victim.text, "the edit changes the class");
    victim.text = edited;
    let dir = TempDir::new(tag);
    write_corpus(&dir, &classes);
    let cp = ClassPath::new(&[dir.path()], 8);
    let mut sources = SourceMap::default();
    let failure = type_program(&cp, &roots(&classes), &opts(), &mut sources).unwrap_err();
    (sources.render(&failure.error, PosStyle::Java), dir.path())
}

#[test]
fn a_planted_type_mistake_in_an_item_is_reported_where_it_is() {
    let (line, dir) = first_error_with(&item_name(3, 7), |t| t.replace("size7 = size;", "size7 = \"big\";"), "planted-item");
    assert!(line.starts_with(&format!("{dir}/gen/p3/Item3_7.as:")), "{line}");
    assert!(line.ends_with(": type error String should be Number"), "{line}");
}

#[test]
fn a_planted_misspelt_api_call_in_a_view_is_reported() {
    let (line, dir) = first_error_with("gen.view.View12", |t| t.replace("Key.getCode()", "Key.getKode()"), "planted-view");
    assert!(line.starts_with(&format!("{dir}/gen/view/View12.as:")), "{line}");
    assert!(line.ends_with(": type error Key has no static field getKode"), "{line}");
}

#[test]
fn a_planted_missing_interface_method_is_reported() {
    let (line, _) = first_error_with(&item_name(0, 4), |t| t.replace("public function area", "public function areaX"), "planted-iface");
    assert!(line.contains("type error Missing field area"), "{line}");
    assert!(line.contains("required by gen.api.IShape"), "{line}");
}

#[test]
fn the_generated_corpus_goes_through_code_generation_one_block_a_class() {
    let classes = corpus();
    let dir = TempDir::new("codegen");
    write_corpus(&dir, &classes);
    let cp = ClassPath::new(&[dir.path()], 8);
    let generated = generate(&cp, &classes, 1);
    assert_eq!(generated.classes.len(), classes.len());
    assert!(generated.main.as_ref().is_some_and(|m| !m.is_empty()), "the -main call is generated");
}

/// The corpus typed and generated (with `-main`), on `threads` threads.
fn generate(cp: &ClassPath, classes: &[GenClass], threads: usize) -> as2c::codegen::Generated {
    let mut sources = SourceMap::default();
    let typed = type_program(cp, &roots(classes), &opts(), &mut sources).unwrap_or_else(|f| panic!("{}", sources.render(&f.error, PosStyle::Java)));
    let cg = as2c::codegen::CodegenOptions { version: 8, trace: as2c::options::TraceMode::default(), group: false, threads: as2c::parallel::Threads::Exactly(threads) };
    as2c::codegen::generate(&typed.program, &sources, &cg).unwrap_or_else(|e| panic!("{}", sources.render(&e, PosStyle::Java)))
}

#[test]
fn the_generated_corpus_gives_the_same_bytes_with_one_thread_or_several_twice_in_a_row() {
    let classes = corpus();
    let dir = TempDir::new("threads");
    write_corpus(&dir, &classes);
    let cp = ClassPath::new(&[dir.path()], 8);
    let swf_with = |threads: usize| {
        let generated = generate(&cp, &classes, threads);
        let header = as2c::swfgen::HeaderSpec { width: 100, height: 100, fps: 24.0, background: None };
        let plan = as2c::swfgen::SwfPlan { classes: &generated.classes, main: generated.main.as_deref(), header: Some(&header), input: None, version: Some(8), frame: 1, keep: false, scripts: &[] };
        as2c::swfgen::build(&plan).unwrap()
    };
    let one = swf_with(1);
    for (run, threads) in [(1, 4), (2, 4), (3, 2)] {
        let several = swf_with(threads);
        let first_difference = one.iter().zip(&several).position(|(a, b)| a != b);
        assert!(one == several, "run {run} with {threads} threads: {} bytes against {} with 1 thread, first difference at byte {first_difference:?}", several.len(), one.len());
    }
}
