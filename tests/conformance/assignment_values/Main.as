// An assignment's value when the store runs a setter that itself assigns in a chain; compound
// assignment and ++ on an element whose index has a side effect (evaluated for the store and
// again for the old value, as MTASC's genSwf.ml writes them: OpAssignOp, EUnop); recursion
// with locals; arguments; a closure over a copy of this; a key computed by a closure call.
class Main
{
	var _p:Number;
	var v:Number;
	static var hits:Number = 0;

	function Main()
	{
		_p = 0;
		v = 7;
	}

	function get prop():Number
	{
		return _p;
	}

	function set prop(n:Number):Void
	{
		var a:Number;
		var b:Number;
		a = b = n * 2;
		_p = a + b;
	}

	static function fact(n:Number):Number
	{
		var r:Number = n;
		if (n <= 1)
			return 1;
		return r * fact(n - 1);
	}

	static function count():Number
	{
		return arguments.length;
	}

	function maker():Function
	{
		var self:Main = this;
		return function(k:Number):Number { Main.hits++; return self.v + k; };
	}

	static function main(mc:MovieClip):Void
	{
		var m:Main = new Main();
		trace(m.prop = 3);
		trace(m.prop);
		var arr:Array = [1, 2, 3, 4];
		var i:Number = 0;
		arr[i++] += 10;
		trace(arr + " " + i);
		arr[i++]++;
		trace(arr + " " + i);
		trace(fact(5));
		trace(count(1, 2, 3));
		var f:Function = m.maker();
		trace(f(1) + " " + hits);
		var s:String = "x";
		s += m.prop;
		trace(s);
		var o:Object = {};
		var idx:Number = 0;
		var bump:Function = function():Number { idx++; return idx; };
		o[bump()] = "a";
		trace(idx + " " + o[1]);
	}
}
