// A button instance (Flash Player 7).
intrinsic class Button
{
	var _x:Number;
	var _y:Number;
	var _xscale:Number;
	var _yscale:Number;
	var _rotation:Number;
	var _width:Number;
	var _height:Number;
	var _alpha:Number;
	var _visible:Boolean;
	var _xmouse:Number;
	var _ymouse:Number;
	var _name:String;
	var _parent:MovieClip;
	var _target:String;
	var _url:String;
	var _quality:String;
	var _highquality:Number;
	var _focusrect:Boolean;
	var _soundbuftime:Number;

	var enabled:Boolean;
	var useHandCursor:Boolean;
	var tabEnabled:Boolean;
	var tabIndex:Number;
	var trackAsMenu:Boolean;
	var menu:ContextMenu;

	function getDepth():Number;

	function onDragOut():Void;
	function onDragOver():Void;
	function onKeyDown():Void;
	function onKeyUp():Void;
	function onKillFocus(newFocus:Object):Void;
	function onPress():Void;
	function onRelease():Void;
	function onReleaseOutside():Void;
	function onRollOut():Void;
	function onRollOver():Void;
	function onSetFocus(oldFocus:Object):Void;
}
