// Several files chosen at once; fileList holds flash.net.FileReference objects.
intrinsic class flash.net.FileReferenceList
{
	var fileList:Array;

	function FileReferenceList();

	function addListener(listener:Object):Void;
	function removeListener(listener:Object):Boolean;
	function browse(typelist:Array):Boolean;

	function onCancel(fileRefList:flash.net.FileReferenceList):Void;
	function onSelect(fileRefList:flash.net.FileReferenceList):Void;
}
