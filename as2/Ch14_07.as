/**
 * ch14_07.fla: the final reaching code (Figure 14-5): every segment reaches
 * for the target of the one before it, then the chain is positioned back
 * from the base (the last segment) to the free end.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged. The class stands for the root timeline they were typed on.
 * The second loop reuses the first loop's i, which Flash 8 allowed (every
 * var belongs to the whole function); the compiler accepts it with a warning.
 */
class Ch14_07 extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/ch14_07.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;

    // book: begin
    var segLength:Number = 60;
    var numSegments:Number = 2;

    function onEnterFrame():Void
    {
        var target = reach(seg0, _xmouse, _ymouse);
        for(var i:Number = 1;i<numSegments;i++)
        {
            target = reach(this["seg" + i], target.tx, target.ty);
        }
        for(i = numSegments-1;i>=1;i--)
        {
            position(this["seg" + i], this["seg" + (i-1)]);
        }
    }

    function position(segA:MovieClip, segB:MovieClip):Void
    {
        var angle:Number = segA._rotation * Math.PI / 180;
        segB._x = segA._x + Math.cos(angle) * segLength;
        segB._y = segA._y + Math.sin(angle) * segLength;
    }

    function reach(seg:MovieClip, x:Number, y:Number):Object
    {
        var dx:Number = x - seg._x;
        var dy:Number = y - seg._y;
        var angle:Number = Math.atan2(dy, dx);
        seg._rotation = angle * 180 / Math.PI;

        var tx:Number = x - Math.cos(angle) * segLength;
        var ty:Number = y - Math.sin(angle) * segLength;

        return {tx:tx, ty:ty};
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_07.prototype;
        IkProbe.watch(mc);
    }
}
