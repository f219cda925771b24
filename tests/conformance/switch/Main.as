// switch: fall-through from one case into the next, break, default last, string cases,
// an expression as subject, a switch inside a loop.
class Main
{
	static function classify(n:Number):String
	{
		var out:String = "";
		switch (n)
		{
			case 1:
				out += "one;";
			case 2:
				out += "two;";
				break;
			case 3:
				out += "three;";
				break;
			default:
				out += "default;";
		}
		return out;
	}

	static function colour(name:String):Number
	{
		switch (name)
		{
			case "red":
				return 0xFF0000;
			case "green":
				return 0x00FF00;
			case "blue":
				return 0x0000FF;
		}
		return -1;
	}

	static function main(mc:MovieClip):Void
	{
		trace(classify(1));
		trace(classify(2));
		trace(classify(3));
		trace(classify(9));
		trace(colour("green"));
		trace(colour("pink"));

		var x:Number = 7;
		switch (x % 3)
		{
			case 0:
				trace("divisible");
				break;
			case 1:
				trace("remainder one");
				break;
			default:
				trace("remainder two");
		}

		var log:String = "";
		for (var i:Number = 0; i < 5; i++)
		{
			switch (i)
			{
				case 0:
				case 1:
					log += "low";
					break;
				case 4:
					log += "top";
					break;
				default:
					log += "mid";
			}
			log += ",";
		}
		trace(log);
	}
}
