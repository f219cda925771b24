// String methods: length, charAt, charCodeAt, indexOf, lastIndexOf, substr, substring, slice,
// split, case, fromCharCode, concat, and + with numbers.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var s:String = "Hello, World";
		trace(s.length);
		trace(s.charAt(4));
		trace(s.charAt(100).length);
		trace(s.charCodeAt(0));
		trace(s.charCodeAt(100));
		trace(s.indexOf("o"));
		trace(s.indexOf("o", 5));
		trace(s.lastIndexOf("o"));
		trace(s.lastIndexOf("o", 7));
		trace(s.indexOf("xyz"));
		trace(s.substr(7));
		trace(s.substr(7, 3));
		trace(s.substr(-5, 3));
		trace(s.substring(0, 5));
		trace(s.substring(5, 0));
		trace(s.substring(7));
		trace(s.substring(-2, 2));
		trace(s.slice(7));
		trace(s.slice(-5));
		trace(s.slice(0, -7));
		trace(s.toUpperCase());
		trace(s.toLowerCase());
		trace(s);

		var parts:Array = s.split(", ");
		trace(parts.length);
		trace(parts[1]);
		trace("a,b,,c".split(",").length);
		trace("a-b-c".split("-", 2));

		trace(String.fromCharCode(65, 83, 50));
		trace(s.concat("!", "?"));
		trace("abc" + 1 + 2);
		trace(1 + 2 + "abc");
		trace("x" + (1 + 2));

		var built:String = "";
		for (var i:Number = 0; i < 5; i++)
			built += s.charAt(i);
		trace(built);
		trace("b" > "a");
		trace("abc" < "abd");
		trace("Z" < "a");
		trace("10" < "9");
		trace("tab\there".length);
		trace("quote \"q\" and \\");
	}
}
