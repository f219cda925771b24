class Point2
{
	var x:Number;

	function Point2(x:Number)
	{
		this.x = x;
	}
}
