interface Shape
{
	function area():Number;
	function label():String;
}
