// A CSS style sheet for a text field (Flash Player 7).
intrinsic class TextField.StyleSheet
{
	function StyleSheet();

	function clear():Void;
	function getStyle(name:String):Object;
	function getStyleNames():Array;
	function load(url:String):Boolean;
	function parseCSS(cssText:String):Boolean;
	function setStyle(name:String, style:Object):Void;
	function transform(style:Object):TextFormat;

	function onLoad(success:Boolean):Void;
}
