class Rect implements Shape
{
	var w:Number;
	var h:Number;

	function Rect(w:Number, h:Number)
	{
		this.w = w;
		this.h = h;
	}

	function area():Number
	{
		return w * h;
	}

	function label():String
	{
		return "rect";
	}
}
