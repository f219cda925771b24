// With -main, the class's main(this) runs before the frame's own actions, as the IDE's
// class DoInitActions run before frame 1's DoAction.
class Main
{
	static function main(mc:MovieClip):Void
	{
		trace("main first");
		mc.fromMain = "set by main";
	}
}
