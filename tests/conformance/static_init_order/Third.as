class Third extends Second {
	static var label:String = "third " + First.value;
}
