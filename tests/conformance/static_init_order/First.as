class First {
	static var value:Number = Second.base + 1;
}
