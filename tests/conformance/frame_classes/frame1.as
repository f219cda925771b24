// Frame code using classes from the class path (util.Pair through an import), each
// compiled as MTASC compiles it and defined before the frame's actions run.
import util.Pair;
var c:Counter = new Counter(5);
c.add(2);
trace(c.total());
trace(Counter.instances);
var d = new Counter(1);
trace(Counter.instances);
trace(c instanceof Counter);
var p:Pair = new Pair(3, 4);
trace(p.sum());
function sumOf(list:Array):Number {
	var total:Counter = new Counter(0);
	for (var k:Number = 0; k < list.length; k++) {
		total.add(list[k]);
	}
	return total.total();
}
trace(sumOf([1, 2, 3]));
trace(Counter.instances);
