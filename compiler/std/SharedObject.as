// Locally stored (or server-side) persistent data. Dynamic: remote handlers are fields.
dynamic intrinsic class SharedObject
{
	var data:Object;

	static function getLocal(name:String, localPath:String):SharedObject;
	static function getRemote(name:String, remotePath:String, persistence:Object):SharedObject;

	function clear():Void;
	function close():Void;
	function connect(myConnection:NetConnection):Boolean;
	// Returns true, false or "pending".
	function flush(minDiskSpace:Number):Object;
	function getSize():Number;
	function send(handlerName:String):Void;
	function setFps(updatesPerSecond:Number):Boolean;

	function onStatus(infoObject:Object):Void;
	function onSync(objArray:Array):Void;
}
