class Temperature
{
	private var c:Number;
	private var reads:Number;

	function Temperature(c:Number)
	{
		this.c = c;
		reads = 0;
	}

	function get celsius():Number
	{
		return c;
	}

	function set celsius(value:Number):Void
	{
		trace("set celsius " + value);
		c = value;
	}

	function get fahrenheit():Number
	{
		return c * 9 / 5 + 32;
	}

	function set fahrenheit(value:Number):Void
	{
		c = (value - 32) * 5 / 9;
	}

	// A getter with a side effect: each read counts.
	function get ticket():Number
	{
		reads++;
		return reads;
	}
}
