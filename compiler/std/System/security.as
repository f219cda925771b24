// Cross-domain permissions (Flash Player 7).
intrinsic class System.security
{
	static function allowDomain(domain:String):Void;
	static function allowInsecureDomain(domain:String):Void;
	static function loadPolicyFile(url:String):Void;
}
