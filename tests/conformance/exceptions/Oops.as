// A thrown value that is not an Error.
class Oops
{
	var code:Number;

	function Oops(code:Number)
	{
		this.code = code;
	}
}
