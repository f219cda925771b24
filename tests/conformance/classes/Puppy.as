class Puppy extends Dog
{
	function Puppy(name:String)
	{
		super(name, 0);
	}

	function sound():String
	{
		return "yip " + super.sound();
	}
}
