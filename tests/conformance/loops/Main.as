// while, do...while, for with break and continue, nested loops, several variables in a for.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var i:Number = 0;
		var s:String = "";
		while (i < 5)
		{
			i++;
			if (i == 2)
				continue;
			if (i == 4)
				break;
			s += i;
		}
		trace(s);
		trace(i);

		var n:Number = 10;
		do
		{
			trace("do " + n);
			n++;
		} while (n < 5);
		trace(n);

		var acc:Number = 0;
		for (var k:Number = 0; k < 100; k++)
		{
			if (k % 2 == 0)
				continue;
			if (k > 7)
				break;
			if (k == 5)
				continue;
			acc += k;
		}
		trace(acc);
		trace(k);

		var pairs:String = "";
		for (var a:Number = 0; a < 3; a++)
		{
			for (var b:Number = 0; b < 3; b++)
			{
				if (b == a)
					break;
				pairs += a + "" + b + ",";
			}
		}
		trace(pairs);

		var x:Number = 0;
		var evens:Number = 0;
		do
		{
			x++;
			if (x % 2 == 1)
				continue;
			evens += x;
		} while (x < 6);
		trace(evens);

		for (var lo:Number = 0, hi:Number = 10; lo < hi; lo += 3, hi -= 3)
		{
			trace(lo + ":" + hi);
		}

		var count:Number = 0;
		while (true)
		{
			count++;
			if (count >= 3)
				break;
		}
		trace(count);

		var j:Number = 3;
		while (j--)
		{
			trace("j " + j);
		}
	}
}
