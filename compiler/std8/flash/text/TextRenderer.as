// Settings of the advanced anti-aliasing text renderer: all static.
intrinsic class flash.text.TextRenderer
{
	static var maxLevel:Number;

	static function setAdvancedAntialiasingTable(fontName:String, fontStyle:String, colorType:String, advancedAntialiasingTable:Array):Void;
}
