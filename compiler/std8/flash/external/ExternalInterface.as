// Calls between the movie and its container (JavaScript in a browser).
intrinsic class flash.external.ExternalInterface
{
	static var available:Boolean;

	// Makes instance.method callable from the container under methodName.
	static function addCallback(methodName:String, instance:Object, method:Function):Boolean;
	// call(methodName, args...): arguments after the name are passed on, unchecked.
	static function call(methodName:String):Object;
}
