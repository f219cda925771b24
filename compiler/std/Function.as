// A function object. Dynamic: functions carry properties (prototype, statics of a class).
dynamic intrinsic class Function
{
	var prototype:Object;

	// apply(thisObject, argumentsArray); call(thisObject, args...): results are untyped.
	function apply(thisObject:Object, argArray:Array);
	function call(thisObject:Object);
}
