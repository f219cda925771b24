// Screen reader support: all static.
intrinsic class Accessibility
{
	static function isActive():Boolean;
	static function updateProperties():Void;
}
