// The order in which operands with side effects are evaluated, as MTASC writes the code
// (genSwf.ml): t(label, value) traces its label and returns its value.
// - a binary operator: the left operand, then the right (generate_binop);
// - an assignment: the target's object and key, then the value (OpAssign);
// - a compound assignment or ++/--: the target's object and key are evaluated again to read
//   the old value (OpAssignOp, EUnop), and a third time for the value of a postfix update;
// - a call or `new`: the arguments last to first, then the function and its object
//   (generate_call pushes them so); an array literal last to first, an object literal in order.
class Main
{
	static var o:Object;

	static function t(label:String, value)
	{
		trace(label);
		return value;
	}

	static function three(a, b, c):Void
	{
		trace(a + " " + b + " " + c);
	}

	static function main(mc:MovieClip):Void
	{
		trace(t("f", 10) - t("g", 3));
		trace(t("a", 1) < t("b", 2));
		trace(t("a", 1) > t("b", 2));
		trace(t("a", 1) <= t("b", 2));
		trace(t("a", 2) >= t("b", 2));
		trace(t("a", 2) + t("b", 3) * t("c", 4));
		trace(t("a", 0) || t("b", 5));
		trace(t("c", true) ? t("a", 1) : t("b", 2));

		var i:Number = 0;
		var a:Array = [0, 0, 0];
		a[i++] = i;
		trace(a + " " + i);
		var b:Array = [9, 9, 9];
		i = 0;
		b[i] = i++;
		trace(b + " " + i);
		i = 1;
		trace(i + (i = 5));
		i = 0;
		trace(i++ + i);

		o = {x: 4, m: function(v) { trace("m " + v); }};
		t("object", o).x = t("value", 6);
		trace(o.x);
		three(t("a", 1), t("b", 2), t("c", 3));
		t("object", o).m(t("argument", 1));
		trace(new Array(t("a", 1), t("b", 2)));
		trace([t("a", 1), t("b", 2)]);
		var p:Object = {first: t("a", 1), second: t("b", 2)};
		trace(p.first + " " + p.second);

		t("object", o).x += t("value", 1);
		trace(o.x);
		t("object", o).x++;
		trace(o.x);
		trace(t("object", o).x--);
		trace(o.x);
	}
}
