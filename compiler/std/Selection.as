// Keyboard focus and text selection: all static. Listeners receive onSetFocus.
intrinsic class Selection
{
	static function addListener(listener:Object):Void;
	static function removeListener(listener:Object):Boolean;
	static function getBeginIndex():Number;
	static function getCaretIndex():Number;
	static function getEndIndex():Number;
	// The target path of the focused object, or null.
	static function getFocus():String;
	static function setFocus(newFocus:Object):Boolean;
	static function setSelection(beginIndex:Number, endIndex:Number):Void;

	static function onSetFocus(oldFocus:Object, newFocus:Object):Void;
}
