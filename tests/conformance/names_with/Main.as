// Names inside with, as MTASC resolves them. On an object of a known class only that
// class's fields are looked up on the object; every other name keeps its meaning (a
// local, a member), even when the object has a property of that name. On an untyped
// object every name is looked up through the scope chain, the object first (`trace`
// too, so the values read there are kept and traced after the with).
class Main
{
	var tag:String = "member tag";

	static function main(mc:MovieClip):Void
	{
		(new Main()).run();
	}

	function run():Void
	{
		var p:Pair = new Pair(3, 4);
		p["w"] = "object w";
		p["z"] = "object z";
		p["tag"] = "object tag";
		var w:String = "local w";
		var z:String = "local z";
		var log:Array = [];
		with (p)
		{
			trace(x + y);
			trace(w);
			trace(tag);
			x = 30;
		}
		trace(p.x);
		var loose = p;
		with (loose)
		{
			log.push(x);
			log.push(z);
			log.push(tag);
			z = "assigned";
		}
		trace(log.join(", "));
		trace(z + ", " + p["z"]);
	}
}
