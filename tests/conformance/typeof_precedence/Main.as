// Operator precedence as MTASC parses it: typeof takes a whole ?: after it (but stops at
// binary operators), a prefix ! or - takes an instanceof after it, delete stops at ||.
class Main {
	static function main(mc:MovieClip):Void {
		var a = 5;
		var s:String = "x";
		var o:Object = {k: 1};
		trace(typeof a == "number" ? 1 : 2);
		trace(typeof a == "number");
		trace(typeof a + "!");
		trace(typeof s == "string" ? "yes" : "no");
		trace((typeof s == "string") ? "yes" : "no");
		trace(!a instanceof Number);
		trace((!a) instanceof Number);
		trace(-a + 1);
		trace(delete o.k || "kept");
		trace(o.k);
	}
}
