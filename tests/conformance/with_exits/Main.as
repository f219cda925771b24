// break and continue leaving a with body (also nested ones) for a loop or switch outside
// it: the loop is left (or continued), the code after the with skipped.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var point:Object = {x: 5};
		var i:Number;
		for (i = 0; i < 4; i++)
		{
			with (point)
			{
				if (i == 1)
					continue;
				if (i == 2)
					break;
				trace("with " + i);
			}
			trace("after " + i);
		}
		trace("end " + i);

		var n:Number = 0;
		while (true)
		{
			n++;
			with (point)
			{
				with ({y: n})
				{
					if (n == 3)
						break;
					trace("inner " + n);
				}
			}
		}
		trace("end nested " + n);

		for (var j:Number = 0; j < 2; j++)
		{
			switch (j)
			{
				case 0:
					with (point)
					{
						trace("case 0");
						break;
					}
				default:
					trace("default " + j);
			}
			trace("after switch " + j);
		}

		var keys:Number = 0;
		for (var k:String in point)
		{
			with (point)
			{
				keys++;
				break;
			}
		}
		trace("end for-in " + keys);
	}
}
