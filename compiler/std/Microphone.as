// An audio capture device, from Microphone.get().
intrinsic class Microphone
{
	static var names:Array;

	var activityLevel:Number;
	var gain:Number;
	var index:Number;
	var muted:Boolean;
	var name:String;
	var rate:Number;
	var silenceLevel:Number;
	var silenceTimeOut:Number;
	var useEchoSuppression:Boolean;

	static function get(index:Number):Microphone;

	function setGain(gain:Number):Void;
	function setRate(rate:Number):Void;
	function setSilenceLevel(silenceLevel:Number, timeOut:Number):Void;
	function setUseEchoSuppression(useEchoSuppression:Boolean):Void;

	function onActivity(activity:Boolean):Void;
	function onStatus(infoObject:Object):Void;
}
