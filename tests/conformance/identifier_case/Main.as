// Names that differ only in case: dynamic properties, locals, a movie clip's own field, and
// string values (always compared case-sensitively). From SWF 7 on identifiers are
// case-sensitive; SWF 6 movies look them up ignoring case (expected.swf6.txt).
class Main
{
	static function main(mc:MovieClip):Void
	{
		var o:Object = {};
		o.name = "lower";
		o.Name = "upper";
		trace(o.name);
		trace(o.Name);
		var count:Number = 0;
		for (var k:String in o)
			count++;
		trace(count);

		var x:Number = 1;
		var X:Number = 2;
		trace(x);
		trace(x + X);

		mc.Score = 5;
		trace(mc.score);
		trace("abc" == "ABC");
	}
}
