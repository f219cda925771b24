// super.x on a superclass getter/setter: the superclass's accessors run on this, the
// subclass's overriding ones are not called again; compound and ++/-- through them.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var s:Sub = new Sub();
		trace(s.value);
		s.value = 4;
		trace(s.peek());
		trace(s.describe());
		s.bump();
		trace(s.step());
		s.down();
		trace(s.peek());
	}
}
