// try/catch/finally: throw of an Error and of a plain value, propagation out of a called
// function, try/finally without catch, catch by type, rethrow from a catch, Error defaults.
class Main
{
	static function risky(n:Number):Number
	{
		if (n < 0)
			throw new Error("negative: " + n);
		if (n == 0)
			throw "zero";
		return n * 10;
	}

	static function attempt(n:Number):Void
	{
		try
		{
			var r:Number = risky(n);
			trace("result " + r);
		}
		catch (e)
		{
			if (e instanceof Error)
				trace("error " + e.message);
			else
				trace("thrown " + e);
		}
		finally
		{
			trace("finally " + n);
		}
	}

	static function middle():Void
	{
		try
		{
			risky(-5);
			trace("not reached");
		}
		finally
		{
			trace("middle finally");
		}
	}

	static function main(mc:MovieClip):Void
	{
		attempt(2);
		attempt(-1);
		attempt(0);

		try
		{
			middle();
		}
		catch (e)
		{
			trace("top " + e.message);
		}

		try
		{
			throw new Oops(7);
		}
		catch (o:Oops)
		{
			trace("Oops " + o.code);
		}
		catch (e)
		{
			trace("other");
		}

		try
		{
			throw new Error("plain");
		}
		catch (o:Oops)
		{
			trace("Oops");
		}
		catch (e:Error)
		{
			trace("Error " + e.message);
		}

		try
		{
			try
			{
				throw "inner";
			}
			catch (e)
			{
				trace("caught " + e);
				throw (e + "!");
			}
			finally
			{
				trace("inner finally");
			}
		}
		catch (e2)
		{
			trace("outer caught " + e2);
		}

		var err:Error = new Error();
		trace(err.message);
		trace(err.name);
		trace(new Error("boom"));
		trace("after all");
	}
}
