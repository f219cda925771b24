// Conversions with String(), Number(), Boolean() and by + : booleans, undefined, null,
// numbers, arrays, strings that are and are not numbers (SWF 7+ rules; SWF 6: expected.swf6.txt).
class Main
{
	static function main(mc:MovieClip):Void
	{
		var nothing;
		trace(String(true));
		trace(String(false));
		trace(String(undefined));
		trace(String(null));
		trace(String(12.5));
		trace(String([1, 2, 3]));
		trace("a" + undefined);
		trace("a" + null);
		trace("a" + true);
		trace("n=" + nothing);

		trace(Number("12") + 1);
		trace(Number("3.5e1"));
		trace(Number("abc"));
		trace(Number("12px"));
		trace(Number(true));
		trace(Number(false));
		trace(Number(undefined));
		trace(Number("0x10"));

		trace(Boolean(0));
		trace(Boolean(1));
		trace(Boolean(-2));
		trace(Boolean(NaN));
		trace(Boolean(""));
		trace(Boolean("a"));
		trace(Boolean("0"));
		trace(Boolean("false"));
		trace(Boolean(undefined));
		trace(Boolean(null));
		trace(Boolean({}));

		var n:Number = 42;
		trace(n.toString() + "!");
		var t:Boolean = true;
		trace(t.toString());
		trace(int("7") + int("8"));
		trace(parseInt("7") + 8);
	}
}
