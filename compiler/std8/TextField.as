// A text field (Flash Player 8): Flash 7's API plus anti-aliasing control and filters.
// Dynamic, like the player's text field objects.
dynamic intrinsic class TextField
{
	// Display properties shared with movie clips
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

	// Flash 8 rendering
	var antiAliasType:String;
	var filters:Array;
	var gridFitType:String;
	var sharpness:Number;
	var thickness:Number;

	// Text properties
	// autoSize takes a String ("none", "left", "center", "right") or a Boolean.
	var autoSize:Object;
	var background:Boolean;
	var backgroundColor:Number;
	var border:Boolean;
	var borderColor:Number;
	var bottomScroll:Number;
	var condenseWhite:Boolean;
	var embedFonts:Boolean;
	var hscroll:Number;
	var html:Boolean;
	var htmlText:String;
	var length:Number;
	var maxChars:Number;
	var maxhscroll:Number;
	var maxscroll:Number;
	var menu:ContextMenu;
	var mouseWheelEnabled:Boolean;
	var multiline:Boolean;
	var password:Boolean;
	var restrict:String;
	var scroll:Number;
	var selectable:Boolean;
	var styleSheet:TextField.StyleSheet;
	var tabEnabled:Boolean;
	var tabIndex:Number;
	var text:String;
	var textColor:Number;
	var textHeight:Number;
	var textWidth:Number;
	var type:String;
	var variable:String;
	var wordWrap:Boolean;

	function addListener(listener:Object):Boolean;
	function removeListener(listener:Object):Boolean;
	function getDepth():Number;
	function getNewTextFormat():TextFormat;
	function setNewTextFormat(tf:TextFormat):Void;
	function getTextFormat(beginIndex:Number, endIndex:Number):TextFormat;
	// setTextFormat(tf), setTextFormat(index, tf) or setTextFormat(beginIndex, endIndex, tf)
	function setTextFormat(beginIndex:Object, endIndex:Object, textFormat:Object):Void;
	function removeTextField():Void;
	function replaceSel(newText:String):Void;
	function replaceText(beginIndex:Number, endIndex:Number, newText:String):Void;

	static function getFontList():Array;

	function onChanged(changedField:TextField):Void;
	function onKillFocus(newFocus:Object):Void;
	function onScroller(scrolledField:TextField):Void;
	function onSetFocus(oldFocus:Object):Void;
}
