class Dog extends Animal
{
	var tricks:Number;

	function Dog(name:String, tricks:Number)
	{
		super(name);
		this.tricks = tricks;
		trace("Dog(" + name + ", " + tricks + ")");
	}

	function sound():String
	{
		return "woof";
	}

	function describe():String
	{
		return super.describe() + " and knows " + tricks + " tricks";
	}
}
