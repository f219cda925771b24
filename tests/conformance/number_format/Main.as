// How the player writes numbers: 15 significant digits, exponents from 1e15 up and below
// 1e-5, special values, toString with a radix.
class Main
{
	static function main(mc:MovieClip):Void
	{
		trace(1 / 3);
		trace(2 / 3);
		trace(100 / 3);
		trace(0.1 + 0.2);
		trace(0.1 * 3);
		trace(Math.PI);
		trace(1e21);
		trace(1e15);
		trace(123456789012345);
		trace(Math.pow(2, 53));
		trace(4294967295);
		trace(-2147483648);
		trace(0.5);
		trace(-0.25);
		trace(0.0001);
		trace(1e-7);
		trace(1.5e-10);
		trace(3.0);
		trace(1 / 0);
		trace(-1 / 0);
		trace(0 / 0);
		trace(Number.POSITIVE_INFINITY);
		trace(Number.NEGATIVE_INFINITY);
		trace(Number.NaN);
		var n:Number = 255;
		trace(n.toString(16));
		trace(n.toString(2));
		trace(n.toString());
		var m:Number = 8;
		trace(m.toString(8));
		trace("x=" + 0.1);
		trace("big=" + 1e21);
		trace(String(7 / 2));
	}
}
