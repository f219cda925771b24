// A movie clip's geometry and colour transforms, from MovieClip.transform.
intrinsic class flash.geom.Transform
{
	var colorTransform:flash.geom.ColorTransform;
	var concatenatedColorTransform:flash.geom.ColorTransform;
	var matrix:flash.geom.Matrix;
	var concatenatedMatrix:flash.geom.Matrix;
	var pixelBounds:flash.geom.Rectangle;

	function Transform(mc:MovieClip);
}
