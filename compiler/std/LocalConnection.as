// Calls between movies on one machine. Dynamic: the receiving side's methods are fields.
dynamic intrinsic class LocalConnection
{
	function LocalConnection();

	function close():Void;
	function connect(connectionName:String):Boolean;
	function domain():String;
	// send(connectionName, methodName, args...): the arguments are passed on, unchecked.
	function send(connectionName:String, methodName:String):Boolean;

	// Defined by the receiver to accept or refuse a sending domain.
	function allowDomain(sendingDomain:String):Boolean;
	function allowInsecureDomain(sendingDomain:String):Boolean;
	function onStatus(infoObject:Object):Void;
}
