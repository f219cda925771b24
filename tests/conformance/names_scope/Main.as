// Names as MTASC resolves them: a var is known from its declaration to the end of its
// block. Before a later var the name is still the static or member; once a block has
// ended, a same-named method, static, member or global function is reached again.
class Main
{
	static var level:String = "static level";
	static var count:Number = 1;
	var label:String = "member label";

	static function describe():String
	{
		return "static describe";
	}

	function isFactoryBean(name:String):Boolean
	{
		return name == "factory";
	}

	static function main(mc:MovieClip):Void
	{
		trace(level);
		var level:String = "local level";
		trace(level);
		trace(Main.level);

		count = 2;
		var count:Number = 10;
		trace(Main.count + " " + count);

		if (true)
		{
			var describe:String = "local describe";
			trace(describe);
		}
		trace(describe());

		if (true)
		{
			var getTimer:String = "local getTimer";
		}
		trace(getTimer() >= 0);

		(new Main()).run(["bean", "factory"]);
	}

	function run(names:Array):Void
	{
		trace(label);
		for (var i:Number = 0; i < names.length; i++)
		{
			var isFactoryBean:Boolean = true;
			var label:String = "loop label " + i;
		}
		trace(label);
		for (var j:Number = 0; j < names.length; j++)
		{
			trace(names[j] + " " + isFactoryBean(names[j]));
		}
		{
			var k:Number = 1;
		}
		{
			var k:String = "second k";
			trace(k);
		}
	}
}
