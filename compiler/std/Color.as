// The colour transform of a movie clip (Flash 5 to 7; flash.geom.ColorTransform in Flash 8).
intrinsic class Color
{
	function Color(target:Object);

	function getRGB():Number;
	function getTransform():Object;
	function setRGB(offset:Number):Void;
	function setTransform(transformObject:Object):Void;
}
