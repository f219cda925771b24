// Object literals (nested), fields named by any string or by a number, dynamic fields added
// later, delete, a missing field, objects held by reference, toString and valueOf.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var o:Object = {name: "box", size: {w: 3, h: 4}};
		o["quoted key"] = 1;
		o[7] = "seven";
		trace(o.name);
		trace(o.size.w * o.size.h);
		trace(o["quoted key"]);
		trace(o[7]);
		trace(o["7"]);
		trace(o.missing);
		trace(typeof o.missing);

		o.colour = "red";
		o["weight"] = 12;
		trace(o.colour + " " + o.weight);

		delete o.colour;
		trace(o.colour);
		delete o["weight"];
		trace(o.weight);

		var alias:Object = o;
		alias.name = "crate";
		trace(o.name);

		var inner:Object = o.size;
		inner.w = 10;
		trace(o.size.w);

		var empty:Object = new Object();
		empty.x = 1;
		trace(empty.x);
		trace(empty);
		trace({});
		trace("" + {a: 1});

		var custom:Object = {v: 5};
		custom.toString = function():String {
			return "custom(" + this.v + ")";
		};
		trace(custom);
		trace("is " + custom);
		// Untyped, so that the typer lets it reach *.
		var num = {};
		num.valueOf = function():Number {
			return 42;
		};
		trace(num + 1);
		trace(num * 2);

		var counter:Object = {n: 0, inc: function():Number {
			this.n++;
			return this.n;
		}};
		counter.inc();
		counter.inc();
		trace(counter.n);

		var list:Array = [{id: 1}, {id: 2}];
		list[1].id = 20;
		trace(list[0].id + list[1].id);
	}
}
