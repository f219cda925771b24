// Makes any object an event source: initialize(o) gives o addListener, removeListener,
// broadcastMessage and a _listeners Array.
intrinsic class AsBroadcaster
{
	static function initialize(obj:Object):Void;

	static function addListener(listener:Object):Boolean;
	static function removeListener(listener:Object):Boolean;
	// broadcastMessage(eventName, args...): the arguments are passed on, unchecked.
	static function broadcastMessage(eventName:String):Void;
}
