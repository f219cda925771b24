class Pair
{
	var x:Number;
	var y:Number;

	function Pair(x:Number, y:Number)
	{
		this.x = x;
		this.y = y;
	}
}
