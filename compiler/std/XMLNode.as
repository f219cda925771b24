// One node of an XML tree (Flash Player 7).
intrinsic class XMLNode
{
	var attributes:Object;
	var childNodes:Array;
	var firstChild:XMLNode;
	var lastChild:XMLNode;
	var nextSibling:XMLNode;
	var previousSibling:XMLNode;
	var parentNode:XMLNode;
	var nodeName:String;
	// 1 for an element, 3 for a text node.
	var nodeType:Number;
	var nodeValue:String;

	function XMLNode(type:Number, value:String);

	function appendChild(newChild:XMLNode):Void;
	function cloneNode(deep:Boolean):XMLNode;
	function hasChildNodes():Boolean;
	function insertBefore(newChild:XMLNode, insertPoint:XMLNode):Void;
	function removeNode():Void;
	function toString():String;
}
