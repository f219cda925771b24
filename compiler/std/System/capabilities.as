// What the player and its host can do.
intrinsic class System.capabilities
{
	static var avHardwareDisable:Boolean;
	static var hasAccessibility:Boolean;
	static var hasAudio:Boolean;
	static var hasAudioEncoder:Boolean;
	static var hasEmbeddedVideo:Boolean;
	static var hasIME:Boolean;
	static var hasMP3:Boolean;
	static var hasPrinting:Boolean;
	static var hasScreenBroadcast:Boolean;
	static var hasScreenPlayback:Boolean;
	static var hasStreamingAudio:Boolean;
	static var hasStreamingVideo:Boolean;
	static var hasVideoEncoder:Boolean;
	static var isDebugger:Boolean;
	static var language:String;
	static var localFileReadDisable:Boolean;
	static var manufacturer:String;
	static var os:String;
	static var pixelAspectRatio:Number;
	static var playerType:String;
	static var screenColor:String;
	static var screenDPI:Number;
	static var screenResolutionX:Number;
	static var screenResolutionY:Number;
	static var serverString:String;
	static var version:String;
}
