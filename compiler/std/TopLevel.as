// The player's global functions and values, seen by the typer as statics of TopLevel.
//
// public static  : a property of _global; a call compiles to a call of _global.name.
// private static : not a _global property; the compiler gives each its own action
//                  (trace, getTimer, gotoAndPlay, ...) or reads it as a plain variable
//                  (_root, _level0, _global, arguments).
intrinsic class TopLevel
{
	static var NaN:Number;
	static var Infinity:Number;

	static function escape(value:String):String;
	static function unescape(value:String):String;
	static function parseInt(expression:String, radix:Number):Number;
	static function parseFloat(value:String):Number;
	static function isNaN(expression:Object):Boolean;
	static function isFinite(expression:Object):Boolean;
	// setInterval(functionReference, interval, args...) or
	// setInterval(objectReference, "methodName", interval, args...): left unchecked.
	static function setInterval():Number;
	static function clearInterval(intervalID:Number):Void;
	static function updateAfterEvent():Void;
	static function ASSetPropFlags(target:Object, properties:Object, setFlags:Number, clearFlags:Number):Void;

	private static var _root:MovieClip;
	private static var _level0:MovieClip;
	private static var _global;
	private static var arguments:FunctionArguments;

	private static function trace(expression):Void;
	private static function getTimer():Number;
	// The player's version string, as in /:$version ("WIN 8,0,22,0").
	private static function getVersion():String;
	private static function random(value:Number):Number;
	private static function int(value):Number;
	private static function chr(number:Number):String;
	private static function ord(character:String):Number;
	private static function eval(expression:String);
	private static function targetPath(targetObject:Object):String;
	private static function fscommand(command:String, parameters:String):Void;
	private static function getURL(url:String, window:String, method:String):Void;
	private static function loadMovie(url:String, target:Object, method:String):Void;
	private static function loadMovieNum(url:String, level:Number, method:String):Void;
	private static function unloadMovie(target:Object):Void;
	private static function unloadMovieNum(level:Number):Void;
	private static function loadVariables(url:String, target:Object, method:String):Void;
	private static function loadVariablesNum(url:String, level:Number, method:String):Void;
	private static function gotoAndPlay(frame:Object):Void;
	private static function gotoAndStop(frame:Object):Void;
	private static function play():Void;
	private static function stop():Void;
	private static function nextFrame():Void;
	private static function prevFrame():Void;
	private static function stopAllSounds():Void;
	private static function toggleHighQuality():Void;
	private static function duplicateMovieClip(target:Object, newName:String, depth:Number):Void;
	private static function removeMovieClip(target:Object):Void;
	private static function startDrag(target:Object, lockCenter:Boolean, left:Number, top:Number, right:Number, bottom:Number):Void;
	private static function stopDrag():Void;
}
