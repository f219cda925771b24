// == against ===, between the player's types; the values (not just truth) of && and ||;
// short-circuiting; ! and ?: .
class Main
{
	static function side(v):Object
	{
		trace("side " + v);
		return v;
	}

	static function main(mc:MovieClip):Void
	{
		var one = 1;
		var oneText = "1";
		trace(one == oneText);
		trace(one === oneText);
		trace(one !== oneText);
		trace(null == undefined);
		trace(null === undefined);
		trace(null == 0);
		trace(undefined == 0);
		trace(true == 1);
		trace(true === 1);
		trace("1.0" == one);
		trace("abc" == "abc");
		trace("abc" === "abc");
		trace("abc" == "ABC");
		var a1:Array = [1];
		var a2:Array = [1];
		var a3:Array = a1;
		trace(a1 == a2);
		trace(a1 == a3);
		trace(a1 === a3);
		var o:Object = {};
		trace(o == o);
		trace(o != {});

		trace(0 || "a");
		trace("b" && "c");
		trace(null || 5);
		trace(1 && 0);
		trace("" || "x");
		trace(undefined && 1);
		trace("0" || "y");
		trace(false || null);
		trace(!"");
		trace(!0);
		trace(!"a");
		trace(!null);

		var n:Number = 0;
		trace(n < 0 ? "neg" : n == 0 ? "zero" : "pos");
		trace(5 > 3 ? "yes" : "no");

		trace(false && side(1));
		trace(true || side(2));
		trace(true && side(3));
		trace(false || side(4));
	}
}
