interface Scalable
{
	function scale(factor:Number):Void;
}
