// Array methods: push, pop, shift, unshift, splice, slice, join, reverse, concat, sort
// (default, compare function, flags), sortOn, length, toString of nested arrays.
class Main
{
	static function byNumber(a:Number, b:Number):Number
	{
		return a - b;
	}

	static function main(mc:MovieClip):Void
	{
		var a:Array = [3, 1, 2];
		trace(a.length);
		trace(a.push(4));
		trace(a);
		trace(a.pop());
		trace(a.shift());
		trace(a.unshift(0));
		trace(a);
		trace(a.splice(1, 1));
		trace(a);
		trace(a.splice(1, 0, "x", "y").length);
		trace(a);
		trace(a.slice(1, 3));
		trace(a.slice(-2));
		trace(a.join("-"));
		a.reverse();
		trace(a);
		trace([1, 2].concat([3, 4], 5));
		trace([1, [2, 3], [4, [5, 6]]]);
		trace([1, [2, 3]].length);

		var nums:Array = [10, 9, 1, 100];
		nums.sort();
		trace(nums);
		nums.sort(byNumber);
		trace(nums);
		nums.sort(function(x:Number, y:Number):Number {
			return y - x;
		});
		trace(nums);
		nums.sort(Array.NUMERIC);
		trace(nums);
		nums.sort(Array.NUMERIC | Array.DESCENDING);
		trace(nums);

		var words:Array = ["b", "C", "a"];
		words.sort();
		trace(words);
		words.sort(Array.CASEINSENSITIVE);
		trace(words);

		var people:Array = [{name: "Cy", age: 30}, {name: "Al", age: 41}, {name: "Bo", age: 25}];
		people.sortOn("name");
		trace(people[0].name + people[1].name + people[2].name);
		people.sortOn("age", Array.NUMERIC);
		trace(people[0].age + "," + people[1].age + "," + people[2].age);

		var grow:Array = [];
		grow[4] = "e";
		trace(grow.length);
		grow.length = 2;
		trace(grow.length);
		var made:Array = new Array(3);
		trace(made.length);
		var listed:Array = new Array("p", "q");
		trace(listed);
		var sq:Array = [];
		for (var i:Number = 1; i <= 4; i++)
			sq.push(i * i);
		trace(sq.join(" "));
		var sum:Number = 0;
		for (var j:Number = 0; j < sq.length; j++)
			sum += sq[j];
		trace(sum);
	}
}
