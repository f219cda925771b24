// The stage: all static. Listeners receive onResize.
intrinsic class Stage
{
	static var width:Number;
	static var height:Number;
	static var scaleMode:String;
	static var align:String;
	static var showMenu:Boolean;

	static function addListener(listener:Object):Void;
	static function removeListener(listener:Object):Boolean;

	static function onResize():Void;
}
