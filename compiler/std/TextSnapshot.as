// The static text of a movie clip, from MovieClip.getTextSnapshot().
intrinsic class TextSnapshot
{
	function findText(startIndex:Number, textToFind:String, caseSensitive:Boolean):Number;
	function getCount():Number;
	function getSelected(start:Number, end:Number):Boolean;
	function getSelectedText(includeLineEndings:Boolean):String;
	function getText(start:Number, end:Number, includeLineEndings:Boolean):String;
	function hitTestTextNearPos(x:Number, y:Number, closeDist:Number):Number;
	function setSelectColor(hexColor:Number):Void;
	function setSelected(start:Number, end:Number, select:Boolean):Void;
}
