intrinsic class flash.filters.GradientGlowFilter extends flash.filters.BitmapFilter
{
	var alphas:Array;
	var angle:Number;
	var blurX:Number;
	var blurY:Number;
	var colors:Array;
	var distance:Number;
	var knockout:Boolean;
	var quality:Number;
	var ratios:Array;
	var strength:Number;
	// "inner", "outer" or "full"
	var type:String;

	function GradientGlowFilter(distance:Number, angle:Number, colors:Array, alphas:Array, ratios:Array, blurX:Number, blurY:Number, strength:Number, quality:Number, type:String, knockout:Boolean);

	function clone():flash.filters.GradientGlowFilter;
}
