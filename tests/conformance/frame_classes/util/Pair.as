class util.Pair
{
	var left:Number;
	var right:Number;

	function Pair(left:Number, right:Number)
	{
		this.left = left;
		this.right = right;
	}

	function sum():Number
	{
		return left + right;
	}
}
