// MovieClip properties as the player stores them: _x/_y in whole twips (truncated), _rotation
// wrapped into [-180, 180], scales, sizes of a drawn shape, depths, names and paths, removal.
class Main
{
	static function main(mc:MovieClip):Void
	{
		var c:MovieClip = mc.createEmptyMovieClip("child", 5);
		trace(c._name);
		trace(c);
		trace(c._parent == mc);
		trace(mc.child == c);
		trace(c.getDepth());
		trace(mc.getNextHighestDepth());

		trace(c._x);
		c._x = 10.123;
		trace(c._x);
		c._y = -3.33;
		trace(c._y);
		c._y = 100.06;
		trace(c._y);

		c._rotation = 190;
		trace(c._rotation);
		c._rotation = 180;
		trace(c._rotation);
		c._rotation = -90;
		trace(c._rotation);

		trace(c._xscale);
		c._xscale = 50;
		trace(c._xscale);
		trace(c._alpha);
		c._alpha = 50;
		trace(c._alpha);
		trace(c._visible);
		c._visible = false;
		trace(c._visible);

		var box:MovieClip = mc.createEmptyMovieClip("box", 7);
		box.beginFill(0xFF0000);
		box.moveTo(0, 0);
		box.lineTo(10, 0);
		box.lineTo(10, 10);
		box.lineTo(0, 10);
		box.lineTo(0, 0);
		box.endFill();
		trace(box._width);
		trace(box._height);
		box._xscale = 200;
		trace(box._width);
		box._width = 5;
		trace(box._xscale);

		var g:MovieClip = c.createEmptyMovieClip("grand", 1);
		trace(g);
		trace(g._target);
		c.score = 3;
		trace(c.score);

		c.swapDepths(9);
		trace(c.getDepth());
		trace(mc.getInstanceAtDepth(9) == c);
		trace(mc.getNextHighestDepth());

		var p:MovieClip = mc.createEmptyMovieClip("p", 8);
		p._x = 100;
		p._y = 50;
		var pt:Object = {x: 5, y: 5};
		p.localToGlobal(pt);
		trace(pt.x + "," + pt.y);
		p.globalToLocal(pt);
		trace(pt.x + "," + pt.y);

		g.removeMovieClip();
		trace(c.grand);
		trace(typeof c);
		trace(c instanceof MovieClip);
	}
}
