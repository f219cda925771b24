// Dynamic: elements are fields named by their index. Elements are untyped.
dynamic intrinsic class Array
{
	// Flags for sort() and sortOn().
	static var CASEINSENSITIVE:Number;
	static var DESCENDING:Number;
	static var UNIQUESORT:Number;
	static var RETURNINDEXEDARRAY:Number;
	static var NUMERIC:Number;

	var length:Number;

	// new Array(), new Array(length), new Array(element0, element1, ...)
	function Array(value);

	function concat(value:Object):Array;
	function join(delimiter:String):String;
	function pop();
	function push(value:Object):Number;
	function reverse():Void;
	function shift();
	function slice(startIndex:Number, endIndex:Number):Array;
	function sort(compareFunction:Object, options:Number):Array;
	function sortOn(fieldName:Object, options:Object):Array;
	function splice(startIndex:Number, deleteCount:Number, value:Object):Array;
	function toString():String;
	function unshift(value:Object):Number;
}
