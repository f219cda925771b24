// Interfaces: calls through an interface type, instanceof an interface (also through a subclass).
class Main
{
	static function main(mc:MovieClip):Void
	{
		var shapes:Array = [new Square(3), new Rect(2, 5), new BigSquare()];
		for (var i:Number = 0; i < shapes.length; i++)
		{
			var s:Shape = shapes[i];
			trace(s.label() + " " + s.area());
		}
		var sq:Square = shapes[0];
		sq.scale(2);
		trace(sq.area());
		var sc:Scalable = sq;
		sc.scale(0.5);
		trace(sq.side);
		trace(shapes[0] instanceof Shape);
		trace(shapes[0] instanceof Scalable);
		trace(shapes[1] instanceof Scalable);
		trace(shapes[1] instanceof Square);
		trace(shapes[2] instanceof Shape);
		trace(shapes[2] instanceof Square);
	}
}
