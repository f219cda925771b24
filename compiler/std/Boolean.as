intrinsic class Boolean
{
	function Boolean(value:Object);

	function toString():String;
	function valueOf():Boolean;
}
