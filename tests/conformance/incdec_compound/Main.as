// ++ and -- (prefix and postfix) on locals, fields, array elements and members; every
// compound assignment operator; compound assignment on fields and elements.
class Main
{
	static var hits:Number = 0;

	static function main(mc:MovieClip):Void
	{
		var i:Number = 5;
		trace(i++);
		trace(i);
		trace(++i);
		trace(i--);
		trace(--i);
		trace(i);

		var o:Object = {n: 1};
		trace(o.n++);
		trace(o.n);
		trace(++o.n);
		trace(o.n--);
		trace(o.n);

		var arr:Array = [10, 20];
		var k:Number = 1;
		trace(arr[k]++);
		trace(arr[k]);
		trace(--arr[0]);
		trace(arr);

		var b:Box = new Box();
		trace(b.bump());
		trace(b.bump());
		trace(b.bumpAfter());
		trace(b.count);
		b.count--;
		trace(b.count);

		hits++;
		Main.hits++;
		trace(hits);

		var x:Number = 10;
		x += 5;
		trace(x);
		x -= 3;
		trace(x);
		x *= 2;
		trace(x);
		x /= 4;
		trace(x);
		x %= 4;
		trace(x);
		x <<= 3;
		trace(x);
		x >>= 1;
		trace(x);
		x |= 3;
		trace(x);
		x &= 6;
		trace(x);
		x ^= 7;
		trace(x);
		var neg:Number = -8;
		neg >>>= 28;
		trace(neg);

		var s:String = "a";
		s += "b";
		s += 1;
		trace(s);

		o.n += 10;
		trace(o.n);
		arr[k] *= 2;
		trace(arr[k]);
		o["n"] -= 1;
		trace(o.n);

		var y:Number = 3;
		var z:Number = y++ + ++y;
		trace(z);
		trace(y);
		var w:Number = 1;
		w += w++;
		trace(w);
	}
}
