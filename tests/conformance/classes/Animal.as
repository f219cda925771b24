class Animal
{
	var name:String;

	function Animal(name:String)
	{
		this.name = name;
		trace("Animal(" + name + ")");
	}

	function sound():String
	{
		return "...";
	}

	function describe():String
	{
		return name + " says " + sound();
	}

	function toString():String
	{
		return "[Animal " + name + "]";
	}
}
