// A `var` without a value, as MTASC compiles it: after an earlier local of the same name
// has ended with its block it is a new local (undefined), while one reached again in a
// loop keeps the value of the last pass, in a register and in a variable alike.
class Main
{
	static function main(mc:MovieClip):Void
	{
		if (true) {
			var x:Number = 5;
		}
		if (true) {
			var x;
			trace("renewed " + x);
		}
		for (var i:Number = 0; i < 3; i++) {
			var y;
			trace("loop " + y);
			y = i;
		}
		for (var j:Number = 0; j < 2; j++) {
			var z;
			trace("shared " + z);
			z = j;
			var read:Function = function() { return z; };
		}
		if (true) {
			var n:Number = 1;
		}
		if (true) {
			var n:Number;
			n += 1;
			trace("renewed number " + n);
		}
	}
}
