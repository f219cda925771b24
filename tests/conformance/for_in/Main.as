// for...in over an object literal, after adding and deleting keys, over an array (indices),
// with an existing variable as the target, over an empty object. The player enumerates
// keys in an order of its own, so keys are sorted before printing.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var o:Object = {banana: 2, apple: 1, cherry: 3};
		var keys:Array = [];
		var sum:Number = 0;
		for (var k in o)
		{
			keys.push(k);
			sum += o[k];
		}
		keys.sort();
		trace(keys.join(","));
		trace(sum);

		o.date = 4;
		delete o.banana;
		var keys2:Array = [];
		for (var k2 in o)
			keys2.push(k2 + "=" + o[k2]);
		keys2.sort();
		trace(keys2.join(","));

		var arr:Array = ["x", "y", "z"];
		var idx:Array = [];
		for (var i in arr)
			idx.push(i);
		idx.sort();
		trace(idx.join(","));
		trace(typeof idx[0]);

		var key:String;
		var count:Number = 0;
		for (key in {p: 1, q: 2})
			count++;
		trace(count);

		var none:Number = 0;
		for (var e in {})
			none++;
		trace(none);

		var found:String = "none";
		for (var f in {only: true})
		{
			found = f;
			break;
		}
		trace(found);
	}
}
