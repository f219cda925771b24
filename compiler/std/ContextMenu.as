// The context (right-click) menu of a movie clip, button or text field.
intrinsic class ContextMenu
{
	// builtInItems: {save, zoom, quality, play, loop, rewind, forward_back, print}, each Boolean.
	var builtInItems:Object;
	var customItems:Array;

	function ContextMenu(callbackFunction:Function);

	function copy():ContextMenu;
	function hideBuiltInItems():Void;

	function onSelect(item:Object, itemMenu:ContextMenu):Void;
}
