class Sub extends Base
{
	function Sub()
	{
		super();
	}

	// Overrides both accessors, each reaching the superclass's through super.
	function get value():Number
	{
		var b:Number = super.value;
		trace("Sub.get " + b);
		return b * 10;
	}

	function set value(n:Number):Void
	{
		trace("Sub.set " + n);
		super.value = n + 1;
	}

	// From a plain method: Base's getter alone.
	function peek():Number
	{
		return super.value;
	}

	function describe():String
	{
		return "Sub/" + super.describe();
	}

	function bump():Void
	{
		super.value += 5;
	}

	// As MTASC compiles it: the getter is read once for the old value and once for the
	// increment, and the value is what the setter returns (read back through this, so
	// Sub's getter: 110), not the old value.
	function step():Number
	{
		return super.value++;
	}

	function down():Void
	{
		super.value--;
	}
}
