// Frame code (as2c -timeline), as the Flash 8 IDE compiled a frame's actions: function
// statements defined before the first statement runs, a timeline var a property of the
// timeline for the whole frame, a function's own var apart from it, names declared nowhere
// looked up when the code runs.
trace(twice(21));
function twice(n:Number):Number {
	return n * 2;
}
var count:Number = 1;
function bump():Void {
	count++;
}
function shadow():Number {
	var count:Number = 100;
	return count;
}
bump();
trace(count);
trace(shadow());
trace(count);
trace(this.count);
trace(_root.count);
trace(neverDeclared === undefined);
neverDeclared = "set";
trace(this.neverDeclared);
trace(pick());
function pick():String {
	return "first";
}
function pick():String {
	return "second";
}
for (var i:Number = 0; i < 3; i++) {
}
for (var i:Number = 10; i < 12; i++) {
}
trace(i);
var made:Function = function ():Number {
	return count * 10;
};
count = 4;
trace(made());
trace(typeof twice);
var o:Object = {a: "with a"};
with (o) {
	trace(a);
}
if (true) {
	function inBlock():String {
		return "in block";
	}
}
trace(inBlock());
function outer():String {
	return inner();
	function inner():String {
		return "inner";
	}
}
trace(outer());
this.createEmptyMovieClip("clip", 1);
clip._x = 15;
trace(clip._x);
trace(Math.max(3, 7));
