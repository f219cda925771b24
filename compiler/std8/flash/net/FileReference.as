// A file on the user's computer, chosen with browse(). Listeners receive the events.
intrinsic class flash.net.FileReference
{
	var creationDate:Date;
	var creator:String;
	var modificationDate:Date;
	var name:String;
	var size:Number;
	var type:String;

	function FileReference();

	function addListener(listener:Object):Void;
	function removeListener(listener:Object):Boolean;
	// typelist: Objects {description:String, extension:String[, macType:String]}.
	function browse(typelist:Array):Boolean;
	function cancel():Void;
	function download(url:String, defaultFileName:String):Boolean;
	function upload(url:String):Boolean;

	function onCancel(fileRef:flash.net.FileReference):Void;
	function onComplete(fileRef:flash.net.FileReference):Void;
	function onHTTPError(fileRef:flash.net.FileReference, httpError:Number):Void;
	function onIOError(fileRef:flash.net.FileReference):Void;
	function onOpen(fileRef:flash.net.FileReference):Void;
	function onProgress(fileRef:flash.net.FileReference, bytesLoaded:Number, bytesTotal:Number):Void;
	function onSecurityError(fileRef:flash.net.FileReference, errorString:String):Void;
	function onSelect(fileRef:flash.net.FileReference):Void;
}
