// The player itself. System.capabilities, System.security and System.IME are classes of
// their own (System/capabilities.as, ...), reached as System.capabilities.os etc.
intrinsic class System
{
	static var exactSettings:Boolean;
	static var useCodepage:Boolean;

	static function setClipboard(text:String):Void;
	static function showSettings(tabID:Number):Void;

	static function onStatus(infoObject:Object):Void;
}
