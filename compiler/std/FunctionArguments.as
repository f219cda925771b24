// The type of `arguments` inside a function body: an Array of the actual parameters,
// plus the function being called and its caller.
intrinsic class FunctionArguments extends Array
{
	var callee:Function;
	var caller:Function;
}
