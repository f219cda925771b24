// Loads SWF and JPEG files into clips, telling listeners how far it has got.
intrinsic class MovieClipLoader
{
	function MovieClipLoader();

	function addListener(listener:Object):Boolean;
	function removeListener(listener:Object):Boolean;
	// Returns {bytesLoaded:Number, bytesTotal:Number}.
	function getProgress(target:Object):Object;
	// target: a movie clip, or a level number.
	function loadClip(url:String, target:Object):Boolean;
	function unloadClip(target:Object):Boolean;

	function onLoadComplete(target:MovieClip):Void;
	function onLoadError(target:MovieClip, errorCode:String):Void;
	function onLoadInit(target:MovieClip):Void;
	function onLoadProgress(target:MovieClip, loadedBytes:Number, totalBytes:Number):Void;
	function onLoadStart(target:MovieClip):Void;
}
