class Counter
{
	static var created:Number = 0;
	static var PREFIX:String = "#";

	var id:Number;

	function Counter()
	{
		created++;
		id = created;
	}

	function label():String
	{
		return PREFIX + id;
	}

	static function reset():Void
	{
		created = 0;
	}

	static function twice(n:Number):Number
	{
		return n * 2;
	}

	static function quad(n:Number):Number
	{
		return twice(twice(n));
	}
}
