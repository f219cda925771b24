// The player's global functions and values, seen by the typer as statics of TopLevel:
// the names MTASC 1.14 knows, with its types, and no others (a timeline function such as
// gotoAndPlay or stop is a MovieClip method, reached in a MovieClip subclass).
//
// public static  : a property of _global; compiles to _global.name.
// private static : not a _global property; the compiler gives each its own action
//                  (trace, getTimer, print, FSCommand2, ...) or reads it as a plain
//                  variable (arguments).
// _root, _global and _level0, _level1, ... are names of the language, typed before any lookup.
intrinsic class TopLevel
{
	static var _quality:String;
	static var _focusrect:Boolean;
	static var _soundbuftime:Number;
	static var newline:String;

	static var Infinity:Number;
	static var NaN:Number;

	static function escape(value:String):String;
	static function unescape(value:String):String;
	static function parseInt(value:String, radix:Number):Number;
	static function parseFloat(value:String):Number;
	static function updateAfterEvent():Void;
	static function isNaN(value:Object):Boolean;
	static function isFinite(value:Object):Boolean;

	// setInterval(functionReference, interval, args...) or
	// setInterval(objectReference, "methodName", interval, args...): left unchecked.
	static function setInterval():Number;
	static function clearInterval(id:Number):Void;
	// setTimeout takes the same forms as setInterval.
	static function setTimeout():Number;
	static function clearTimeout(id:Number):Void;

	static function MMExecute(expression:String);

	private static function FSCommand2(command:Object, parameters:Object);
	// The player's version string, as in /:$version ("WIN 8,0,22,0").
	private static function getVersion():String;
	private static function trace(value):Void;
	private static function eval(expression:String);
	private static function getURL(url:String, target:String, method:String):Void;
	private static function getTimer():Number;
	private static function random(value:Number):Number;
	private static function int(value:Object):Number;
	private static function string(value:Object):String;
	private static function chr(code:Number):String;
	private static function ord(character:String):Number;
	private static function delete(reference):Boolean;
	private static function loadMovie(url:String, target:MovieClip, method:String):Void;
	private static function loadVariables(url:String, target:MovieClip, method:String):Void;
	private static function typeof(value):String;
	private static function instanceof(value:Object, theClass:Object):Boolean;
	private static function targetPath(target:Object):String;
	private static var arguments:FunctionArguments;
	private static function throw(value):Void;
	private static function fscommand(command, parameters):Void;
	// print(target, "bmovie" | "bframe" | "bmax"): the bounding box as a literal.
	private static function print(target, boundingBox:String):Void;
	private static function stopAllSounds():Void;
}
