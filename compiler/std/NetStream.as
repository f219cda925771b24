// A stream of video and audio over a NetConnection. Dynamic: stream-called methods are fields.
dynamic intrinsic class NetStream
{
	var bufferLength:Number;
	var bufferTime:Number;
	var bytesLoaded:Number;
	var bytesTotal:Number;
	var currentFps:Number;
	var time:Number;

	function NetStream(connection:NetConnection);

	function attachAudio(source:Microphone):Void;
	function attachVideo(source:Camera, snapshotMilliseconds:Number):Void;
	function close():Void;
	function pause(flag:Boolean):Void;
	// play(name, start, length, reset): name is a String (or false to stop publishing).
	function play(name:Object, start:Number, len:Number, reset:Object):Void;
	function publish(name:Object, howToPublish:String):Void;
	function receiveAudio(flag:Boolean):Void;
	function receiveVideo(flag:Object):Void;
	function seek(offset:Number):Void;
	// send(handlerName, args...): the arguments are passed on, unchecked.
	function send(handlerName:String):Void;
	function setBufferTime(bufferTime:Number):Void;

	function onMetaData(infoObject:Object):Void;
	function onStatus(infoObject:Object):Void;
}
