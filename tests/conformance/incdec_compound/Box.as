class Box
{
	var count:Number;

	function Box()
	{
		count = 0;
	}

	function bump():Number
	{
		return ++count;
	}

	function bumpAfter():Number
	{
		return this.count++;
	}
}
