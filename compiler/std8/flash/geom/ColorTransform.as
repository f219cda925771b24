intrinsic class flash.geom.ColorTransform
{
	var redMultiplier:Number;
	var greenMultiplier:Number;
	var blueMultiplier:Number;
	var alphaMultiplier:Number;
	var redOffset:Number;
	var greenOffset:Number;
	var blueOffset:Number;
	var alphaOffset:Number;
	// The offsets as one 0xRRGGBB value; setting it clears the multipliers.
	var rgb:Number;

	function ColorTransform(redMultiplier:Number, greenMultiplier:Number, blueMultiplier:Number, alphaMultiplier:Number, redOffset:Number, greenOffset:Number, blueOffset:Number, alphaOffset:Number);

	function concat(second:flash.geom.ColorTransform):Void;
	function toString():String;
}
