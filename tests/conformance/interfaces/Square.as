class Square implements Shape, Scalable
{
	var side:Number;

	function Square(side:Number)
	{
		this.side = side;
	}

	function area():Number
	{
		return side * side;
	}

	function label():String
	{
		return "square";
	}

	function scale(factor:Number):Void
	{
		side *= factor;
	}
}
