// Closures: two closures over one captured local, independent instances, a loop variable
// shared by every closure made in the loop, late assignment seen, a closure writing a local.
class Main
{
	static function makeCounter():Object
	{
		var count:Number = 0;
		var inc:Function = function():Number {
			count++;
			return count;
		};
		var peek:Function = function():Number {
			return count;
		};
		return {inc: inc, peek: peek};
	}

	static function makeAdder(base:Number):Function
	{
		return function(n:Number):Number {
			return base + n;
		};
	}

	static function main(mc:MovieClip):Void
	{
		var c1:Object = makeCounter();
		var c2:Object = makeCounter();
		trace(c1.inc());
		trace(c1.inc());
		trace(c1.peek());
		trace(c2.peek());
		trace(c2.inc());
		trace(c1.peek());

		var fs:Array = [];
		for (var i:Number = 0; i < 3; i++)
		{
			fs.push(function():Number {
				return i;
			});
		}
		trace(fs[0]());
		trace(fs[2]());

		var msg:String = "before";
		var show:Function = function():String {
			return msg;
		};
		msg = "after";
		trace(show());

		var total:Number = 0;
		var add:Function = function(n:Number):Void {
			total += n;
		};
		add(5);
		add(7);
		trace(total);

		var add10:Function = makeAdder(10);
		var add1:Function = makeAdder(1);
		trace(add10(5));
		trace(add1(5));

		var nested:Function = function():Function {
			var inner:Number = 40;
			return function():Number {
				return inner + total;
			};
		};
		var f:Function = nested();
		trace(f());
	}
}
