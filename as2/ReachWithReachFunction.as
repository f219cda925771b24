/**
 * The first clean-up of ch14_06 (no file name in the book): the rotation code
 * moved into reach(), which returns the next target; seg0 is still put on
 * the end of seg1 by hand, and numSegments = 2.
 *
 * The lines between "book: begin" and "book: end" are the book's code,
 * unchanged; segLength carries over from ch14_06 and is marked so.
 */
class ReachWithReachFunction extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/reach_with_reach_function.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;

    // from ch14_06: begin
    var segLength:Number = 60;
    // from ch14_06: end

    // book: begin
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

    // book: begin
    var numSegments:Number = 2;

    function onEnterFrame():Void
    {
        var target = reach(seg0, _xmouse, _ymouse);
        for(var i:Number = 1;i<numSegments;i++)
        {
            target = reach(this["seg" + i], target.tx, target.ty);
        }
        seg0._x = seg1._x + Math.cos(seg1._rotation * Math.PI / 180)
                    * segLength;
        seg0._y = seg1._y + Math.sin(seg1._rotation * Math.PI / 180)
                    * segLength;
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = ReachWithReachFunction.prototype;
        IkProbe.watch(mc);
    }
}
