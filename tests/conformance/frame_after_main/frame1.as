trace("then the frame");
trace(fromMain);
var fromFrame:String = "frame var";
trace(_root.fromFrame);
