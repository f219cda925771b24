// Cross-domain permissions (Flash Player 8: adds sandboxType).
intrinsic class System.security
{
	// "remote", "localWithFile", "localWithNetwork" or "localTrusted"
	static var sandboxType:String;

	static function allowDomain(domain:String):Void;
	static function allowInsecureDomain(domain:String):Void;
	static function loadPolicyFile(url:String):Void;
}
