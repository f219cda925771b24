// The root of every class. Dynamic: any field may be read or written.
// No constructor is declared: every class inherits Object's statics, and a static named
// Object would shadow the class name inside them.
dynamic intrinsic class Object
{
	// Every class object has a prototype; declared here so that Foo.prototype types.
	static var prototype:Object;

	var __proto__;
	var constructor:Function;

	function addProperty(name:String, getter:Function, setter:Function):Boolean;
	function hasOwnProperty(name:String):Boolean;
	function isPropertyEnumerable(name:String):Boolean;
	function isPrototypeOf(theClass:Object):Boolean;
	function watch(name:String, callback:Function, userData:Object):Boolean;
	function unwatch(name:String):Boolean;
	function toString():String;
	function valueOf():Object;

	// Called with the missing name when an undefined property is read.
	function __resolve(name:String);

	static function registerClass(name:String, theClass:Object):Boolean;
}
