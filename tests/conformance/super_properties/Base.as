class Base
{
	private var v:Number;

	function Base()
	{
		v = 1;
	}

	function get value():Number
	{
		trace("Base.get " + v);
		return v;
	}

	function set value(n:Number):Void
	{
		trace("Base.set " + n);
		v = n;
	}

	function describe():String
	{
		return "Base(" + v + ")";
	}
}
