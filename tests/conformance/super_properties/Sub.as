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

	// The old value; the getter is read once for it and once for the increment.
	function step():Number
	{
		return super.value++;
	}

	function down():Void
	{
		super.value--;
	}
}
