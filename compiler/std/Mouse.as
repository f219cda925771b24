// The mouse: all static. Listeners receive onMouseDown, onMouseMove, onMouseUp, onMouseWheel.
intrinsic class Mouse
{
	static function addListener(listener:Object):Void;
	static function removeListener(listener:Object):Boolean;
	static function hide():Number;
	static function show():Number;

	static function onMouseDown():Void;
	static function onMouseMove():Void;
	static function onMouseUp():Void;
	static function onMouseWheel(delta:Number, scrollTarget:Object):Void;
}
