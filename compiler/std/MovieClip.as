// A movie clip (Flash Player 7). Dynamic: timeline variables and child clips are fields.
dynamic intrinsic class MovieClip
{
	// Display properties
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

	// Timeline and identity
	var _currentframe:Number;
	var _totalframes:Number;
	var _framesloaded:Number;
	var _name:String;
	var _parent:MovieClip;
	var _target:String;
	var _droptarget:String;
	var _url:String;
	var _lockroot:Boolean;

	// Player-wide properties, also readable through any clip
	var _focusrect:Boolean;
	var _soundbuftime:Number;
	var _quality:String;
	var _highquality:Number;

	// Interaction
	var enabled:Boolean;
	var useHandCursor:Boolean;
	var hitArea:Object;
	var tabEnabled:Boolean;
	var tabIndex:Number;
	var tabChildren:Boolean;
	var focusEnabled:Boolean;
	var trackAsMenu:Boolean;
	var menu:ContextMenu;

	// Children and depth
	function attachMovie(id:String, name:String, depth:Number, initObject:Object):MovieClip;
	function createEmptyMovieClip(name:String, depth:Number):MovieClip;
	function createTextField(instanceName:String, depth:Number, x:Number, y:Number, width:Number, height:Number):Void;
	function duplicateMovieClip(name:String, depth:Number, initObject:Object):MovieClip;
	function removeMovieClip():Void;
	function getDepth():Number;
	function getNextHighestDepth():Number;
	function getInstanceAtDepth(depth:Number):MovieClip;
	function swapDepths(target:Object):Void;

	// Geometry
	function getBounds(targetCoordinateSpace:Object):Object;
	function globalToLocal(pt:Object):Void;
	function localToGlobal(pt:Object):Void;
	// hitTest(target) or hitTest(x, y, shapeFlag)
	function hitTest(target:Object, y:Number, shapeFlag:Boolean):Boolean;
	function setMask(mc:Object):Void;

	// Timeline control
	function play():Void;
	function stop():Void;
	function nextFrame():Void;
	function prevFrame():Void;
	function gotoAndPlay(frame:Object):Void;
	function gotoAndStop(frame:Object):Void;

	// Dragging
	function startDrag(lockCenter:Boolean, left:Number, top:Number, right:Number, bottom:Number):Void;
	function stopDrag():Void;

	// Drawing
	function beginFill(rgb:Number, alpha:Number):Void;
	function beginGradientFill(fillType:String, colors:Array, alphas:Array, ratios:Array, matrix:Object):Void;
	function lineStyle(thickness:Number, rgb:Number, alpha:Number):Void;
	function moveTo(x:Number, y:Number):Void;
	function lineTo(x:Number, y:Number):Void;
	function curveTo(controlX:Number, controlY:Number, anchorX:Number, anchorY:Number):Void;
	function endFill():Void;
	function clear():Void;

	// Loading
	function loadMovie(url:String, method:String):Void;
	function loadVariables(url:String, method:String):Void;
	function unloadMovie():Void;
	function getURL(url:String, window:String, method:String):Void;
	function getBytesLoaded():Number;
	function getBytesTotal():Number;
	function getSWFVersion():Number;

	// Media and text
	function attachAudio(source:Object):Void;
	function getTextSnapshot():TextSnapshot;

	// Event handlers: assign a function to receive the event
	function onData():Void;
	function onDragOut():Void;
	function onDragOver():Void;
	function onEnterFrame():Void;
	function onKeyDown():Void;
	function onKeyUp():Void;
	function onKillFocus(newFocus:Object):Void;
	function onLoad():Void;
	function onMouseDown():Void;
	function onMouseMove():Void;
	function onMouseUp():Void;
	function onPress():Void;
	function onRelease():Void;
	function onReleaseOutside():Void;
	function onRollOut():Void;
	function onRollOver():Void;
	function onSetFocus(oldFocus:Object):Void;
	function onUnload():Void;
}
