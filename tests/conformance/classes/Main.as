// Constructors, inheritance, super(), super.method() two levels deep, overriding, toString.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var a:Animal = new Animal("generic");
		trace(a.describe());
		var d:Dog = new Dog("Rex", 3);
		trace(d.describe());
		var p:Puppy = new Puppy("Bit");
		trace(p.describe());
		trace(p.name);
		trace(p.tricks);
		trace(d);
		trace("as string: " + d);
		trace(d instanceof Animal);
		trace(a instanceof Dog);
		trace(p instanceof Dog);
		var asAnimal:Animal = p;
		trace(asAnimal.sound());
		trace((new Main()).hello());
	}

	function hello():String
	{
		return "plain object: " + this;
	}
}
