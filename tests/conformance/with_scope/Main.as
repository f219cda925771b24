// Names inside with: the with-object is searched first, then the function's own
// variables; a local of the same name as a field is not what the name means there.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var o = {x: 1, label: "field"};
		var x:Number = 5;
		var y:Number = 10;
		with (o)
		{
			trace(x);
			x = 7;
			trace(y);
			y = 11;
			trace(label);
		}
		trace(x);
		trace(o.x);
		trace(y);
		trace(o.y);
	}
}
