// The order classes' static initialisers run in: MTASC writes a class after the classes
// its static initialisers name, so First's initialiser sees Second's value.
class Main {
	static function main(mc:MovieClip):Void {
		trace(First.value);
		trace(Second.base);
		trace(Third.label);
	}
}
