// Names inside with on an untyped object: every name is looked up through the scope
// chain, the with-object first, then the function's own variables (read and assigned).
// `trace` is such a name too there, so the values read inside are kept and traced after.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var o = {x: 1, label: "field"};
		var x:Number = 5;
		var y:Number = 10;
		var seen:Array = [];
		with (o)
		{
			seen.push(x);
			x = 7;
			seen.push(y);
			y = 11;
			seen.push(label);
		}
		trace(seen.join(", "));
		trace(x);
		trace(o.x);
		trace(y);
		trace(o.y);
	}
}
