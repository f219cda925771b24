class Second {
	static var base:Number = 41;
}
