// Integer literals as MTASC pushes them: 0x up to 32 bits is a signed 32-bit integer
// (0xFFFFFFFF is -1), a decimal beyond 2147483647 or a longer 0x is a float, and a
// leading zero is decimal.
class Main {
	static function main(mc:MovieClip):Void {
		trace(0xFFFFFFFF);
		trace(0x80000000);
		trace(0x7FFFFFFF);
		trace(0xFFFFFFFF + 1);
		trace(0xFFFFFFFF == -1);
		trace(2147483647);
		trace(2147483648);
		trace(4294967296);
		trace(0x100000000);
		trace(010);
		trace(0xff);
	}
}
