// Static variables with initialisers, static methods calling each other, statics read
// unqualified from instance methods, statics written from outside.
class Main
{
	static var greeting:String = "hi";
	static var calls:Number = 0;

	static function main(mc:MovieClip):Void
	{
		trace(greeting);
		trace(Main.greeting);
		trace(Counter.created);
		var a:Counter = new Counter();
		var b:Counter = new Counter();
		trace(Counter.created);
		trace(a.label());
		trace(b.label());
		trace(Counter.quad(3));
		Counter.reset();
		trace(Counter.created);
		var c:Counter = new Counter();
		trace(c.label());
		Counter.PREFIX = "No.";
		trace(c.label());
		trace(a.label());
		bump();
		bump();
		trace(calls);
	}

	static function bump():Void
	{
		calls += 1;
	}
}
