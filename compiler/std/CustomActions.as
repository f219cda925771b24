// Custom actions installed in the authoring tool: all static.
intrinsic class CustomActions
{
	static function get(name:String):String;
	static function install(name:String, data:String):Boolean;
	static function list():Array;
	static function uninstall(name:String):Boolean;
}
