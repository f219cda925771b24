// typeof of every kind of value, and instanceof with classes, built-ins and primitives.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var unset;
		trace(typeof 1);
		trace(typeof 1.5);
		trace(typeof NaN);
		trace(typeof "text");
		trace(typeof "");
		trace(typeof true);
		trace(typeof undefined);
		trace(typeof unset);
		trace(typeof null);
		trace(typeof {a: 1});
		trace(typeof [1, 2]);
		trace(typeof new Point2(1));
		trace(typeof function() {});
		trace(typeof Main.main);
		trace(typeof Point2);
		trace(typeof Math);
		trace(typeof new Date());
		trace(typeof mc);
		trace(typeof mc._x);
		trace(typeof mc._name);
		trace(typeof mc._visible);
		trace(typeof mc.noSuchField);
		trace(typeof new String("boxed"));
		trace(typeof String("plain"));
		trace(typeof (1 + "1"));
		trace(typeof (1 < 2));

		var p:Point2 = new Point2(3);
		trace(p instanceof Point2);
		trace(p instanceof Object);
		trace(p instanceof Array);
		trace([] instanceof Array);
		trace([] instanceof Object);
		trace({} instanceof Array);
		trace(mc instanceof MovieClip);
		trace(mc instanceof Object);
		trace("s" instanceof String);
		trace((new String("s")) instanceof String);
		trace(5 instanceof Number);
		trace((new Date()) instanceof Date);
		trace((new Error("e")) instanceof Error);
		trace(Point2 instanceof Function);
		trace(null instanceof Object);
	}
}
