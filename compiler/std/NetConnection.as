// A connection for streaming (null for local FLV files). Dynamic: server-called methods are fields.
dynamic intrinsic class NetConnection
{
	var isConnected:Boolean;
	var uri:String;

	function NetConnection();

	// call(remoteMethod, resultObject, args...): the arguments are passed on, unchecked.
	function call(remoteMethod:String, resultObject:Object):Void;
	// addHeader(name, mustUnderstand, object): MTASC's std leaves it untyped.
	function addHeader();
	function close():Void;
	function connect(targetURI:String):Boolean;

	function onResult(result:Object):Void;
	function onStatus(infoObject:Object):Void;
}
