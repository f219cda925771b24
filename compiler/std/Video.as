// A video object on the stage (Flash Player 7).
intrinsic class Video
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
	var _name:String;
	var _parent:MovieClip;

	var deblocking:Number;
	var smoothing:Boolean;
	// The size of the video stream, read-only.
	var width:Number;
	var height:Number;

	// source: a Camera, a NetStream, or null to stop showing.
	function attachVideo(source:Object):Void;
	function clear():Void;
}
