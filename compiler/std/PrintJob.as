intrinsic class PrintJob
{
	var orientation:String;
	var pageHeight:Number;
	var pageWidth:Number;
	var paperHeight:Number;
	var paperWidth:Number;

	function PrintJob();

	// printArea: {xMin, xMax, yMin, yMax}; options: {printAsBitmap:Boolean}.
	function addPage(target:Object, printArea:Object, options:Object, frameNum:Number):Boolean;
	function send():Void;
	function start():Boolean;
}
