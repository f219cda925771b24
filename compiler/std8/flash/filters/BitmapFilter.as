// The base of every Flash 8 filter.
intrinsic class flash.filters.BitmapFilter
{
	function clone():flash.filters.BitmapFilter;
}
