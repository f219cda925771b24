class BigSquare extends Square
{
	function BigSquare()
	{
		super(100);
	}

	function label():String
	{
		return "big " + super.label();
	}
}
