// break and continue leaving try, catch and finally bodies for a loop or switch outside
// them: the loop is left (or continued) and every finally passed on the way still runs.
class Main
{
	static function breakInTry():Void
	{
		for (var i:Number = 0; i < 3; i++)
		{
			try
			{
				if (i == 1)
					break;
				trace("t" + i);
			}
			finally
			{
				trace("f" + i);
			}
		}
		trace("end break");
	}

	static function continueInTry():Void
	{
		var i:Number = 0;
		while (i < 3)
		{
			i++;
			try
			{
				if (i == 2)
					continue;
				trace("t" + i);
			}
			finally
			{
				trace("f" + i);
			}
			trace("after " + i);
		}
		trace("end continue");
	}

	static function breakInCatch():Void
	{
		var i:Number;
		for (i = 0; i < 5; i++)
		{
			try
			{
				if (i == 2)
					throw ("x" + i);
				trace("t" + i);
			}
			catch (e)
			{
				trace("caught " + e);
				break;
			}
		}
		trace("end catch " + i);
	}

	static function breakInFinally():Void
	{
		var n:Number = 0;
		do
		{
			n++;
			try
			{
				trace("t" + n);
			}
			finally
			{
				if (n == 2)
					break;
			}
			trace("after " + n);
		}
		while (n < 4);
		trace("end finally " + n);
	}

	static function switchInLoop():Void
	{
		for (var i:Number = 0; i < 3; i++)
		{
			switch (i)
			{
				case 1:
					try
					{
						trace("case 1");
						break;
					}
					finally
					{
						trace("f case 1");
					}
					trace("not reached");
				default:
					trace("case " + i);
			}
			trace("after switch " + i);
		}
		trace("end switch");
	}

	static function nested():Void
	{
		for (var i:Number = 0; i < 3; i++)
		{
			for (var j:Number = 0; j < 3; j++)
			{
				try
				{
					try
					{
						if (j == 1)
							continue;
						if (i == 1)
							break;
						trace("in " + i + j);
					}
					finally
					{
						trace("inner f " + i + j);
					}
				}
				finally
				{
					trace("outer f " + i + j);
				}
			}
			trace("row " + i);
		}
		trace("end nested");
	}

	static function forInBreak():Void
	{
		var o:Object = {a: 1, b: 2, c: 3};
		var count:Number = 0;
		for (var k:String in o)
		{
			try
			{
				count++;
				if (count == 2)
					break;
			}
			finally
			{
				trace("f " + count);
			}
		}
		trace("end for-in " + count);
	}

	static function returned():Number
	{
		var i:Number;
		for (i = 0; i < 3; i++)
		{
			try
			{
				if (i == 1)
					break;
			}
			finally
			{
				trace("rf " + i);
			}
		}
		return i * 10;
	}

	static function main(mc:MovieClip):Void
	{
		breakInTry();
		continueInTry();
		breakInCatch();
		breakInFinally();
		switchInLoop();
		nested();
		forInBreak();
		trace("returned " + returned());
		for (var i:Number = 0; i < 3; i++)
		{
			try
			{
				if (i == 1)
					break;
				trace("top t" + i);
			}
			finally
			{
				trace("top f" + i);
			}
		}
		trace("done");
	}
}
