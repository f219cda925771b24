intrinsic class String
{
	var length:Number;

	function String(value:Object);

	function charAt(index:Number):String;
	function charCodeAt(index:Number):Number;
	function concat(value:Object):String;
	function indexOf(value:String, startIndex:Number):Number;
	function lastIndexOf(value:String, startIndex:Number):Number;
	function slice(start:Number, end:Number):String;
	function split(delimiter:String, limit:Number):Array;
	function substr(start:Number, length:Number):String;
	function substring(start:Number, end:Number):String;
	function toLowerCase():String;
	function toUpperCase():String;
	function toString():String;
	function valueOf():String;

	// fromCharCode(c1, c2, ...): further codes are left unchecked.
	static function fromCharCode(code:Number):String;
}
