intrinsic class flash.filters.ColorMatrixFilter extends flash.filters.BitmapFilter
{
	// 20 numbers: a 4x5 matrix, row by row (red, green, blue, alpha).
	var matrix:Array;

	function ColorMatrixFilter(matrix:Array);

	function clone():flash.filters.ColorMatrixFilter;
}
