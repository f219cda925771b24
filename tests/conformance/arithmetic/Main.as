// Arithmetic: division, %, bitwise operators (>>> on negatives), int(), parseInt with radix,
// parseFloat, NaN comparisons, Math rounding of negatives, a few Math functions.
class Main
{
	static function main(mc:MovieClip):Void
	{
		trace(7 / 2);
		trace(-7 / 2);
		trace(6 / 3);
		trace(7 % 3);
		trace(-7 % 3);
		trace(7 % -3);
		trace(5.5 % 2);
		trace(2 + 3 * 4);
		trace((2 + 3) * 4);
		trace(10 - 2 - 3);
		trace(2 * 3 / 4);

		trace(5 & 3);
		trace(5 | 3);
		trace(5 ^ 3);
		trace(~5);
		trace(1 << 4);
		trace(1 << 31);
		trace(-16 >> 2);
		trace(-16 >>> 28);
		// SWF 8 movies get the result of >>> as a signed 32-bit integer: -1, not 4294967295
		// (SWF 6 and 7 get 4294967295: expected.swf6.txt, expected.swf7.txt).
		trace(-1 >>> 0);
		trace(0xFF & 0x0F);
		trace(0xFF00 >> 8);

		trace(int(3.7));
		trace(int(-3.7));
		trace(parseInt("ff", 16));
		trace(parseInt("101", 2));
		trace(parseInt("42px"));
		trace(parseInt("0x1A"));
		trace(parseInt("z"));
		trace(parseFloat("3.25e2"));
		trace(parseFloat(".5"));
		trace(parseFloat("1.5abc"));

		var nan:Number = 0 / 0;
		trace(isNaN(nan));
		// From Flash Player 7 on, NaN == NaN is true (ECMA-262 says false; Flash 6 agreed with it).
		trace(nan == nan);
		trace(nan != nan);
		trace(nan < 1);
		trace(nan > 1);
		trace(isNaN(parseInt("q")));
		trace(isFinite(1 / 0));
		trace(isFinite(42));

		trace(Math.floor(-2.5));
		trace(Math.ceil(-2.5));
		trace(Math.round(-2.5));
		trace(Math.round(2.5));
		trace(Math.round(-2.6));
		trace(Math.floor(2.9));
		trace(Math.abs(-5));
		trace(Math.max(3, 7));
		trace(Math.min(3, 7));
		trace(Math.pow(2, 10));
		trace(Math.sqrt(16));
		trace(Math.atan2(1, 1) * 4);
		trace(Math.cos(0));
		trace(Math.sin(0));

		// Untyped values: the typer lets strings reach the numeric operators.
		var five = "5";
		var two = "2";
		trace(five * two);
		trace(five - 2);
		trace(five + 2);
		trace(-five);
	}
}
