class Counter
{
	static var instances:Number = 0;
	private var sum:Number;

	function Counter(start:Number)
	{
		sum = start;
		instances++;
	}

	function add(n:Number):Void
	{
		sum += n;
	}

	function total():Number
	{
		return sum;
	}
}
