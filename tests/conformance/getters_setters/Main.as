// Getters and setters: reads, writes, a computed property, compound assignment through both.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var t:Temperature = new Temperature(100);
		trace(t.celsius);
		trace(t.fahrenheit);
		t.celsius = 0;
		trace(t.fahrenheit);
		t.fahrenheit = 212;
		trace(t.celsius);
		t.celsius += 5;
		trace(t.celsius);
		t.fahrenheit = -40;
		trace(t.celsius);
		trace(t.ticket);
		trace(t.ticket);
		trace(t.ticket + t.ticket);
	}
}
