/**
 * ch14_05.fla: "I've dynamically attached 50 segments and scaled them down a
 * bit more" (Figure 14-3). The book gives no listing for this file, so the
 * attaching is written here in the book's style; the dragging is ch14_04's
 * code with its loop running over all the segments instead of five.
 *
 * Nothing in this class is a book listing, so it has no "book:" markers; the
 * parts taken from ch14_03 and ch14_04 are marked as such.
 */
class Ch14_05 extends MovieClip
{
    // Filled in by init(); seg0 is named here so onEnterFrame reads as ch14_04's.
    var seg0:MovieClip;

    // Segments are 20% of the library symbol's 120 pixels.
    var segLength:Number = 24;
    var numSegments:Number = 50;

    // Attaches seg0 ... seg49 from the library symbol exported as "segment".
    function init():Void
    {
        for(var i:Number = 0;i<numSegments;i++)
        {
            var seg:MovieClip = attachMovie("segment", "seg" + i, i);
            seg._xscale = 20;
            seg._yscale = 20;
            seg._x = 275;
            seg._y = 200;
        }
    }

    // from ch14_04 (its loop bound 5 becomes numSegments-1): begin
    function onEnterFrame():Void
    {
        drag(seg0, _xmouse, _ymouse);
        for(var i=0;i<numSegments-1;i++)
        {
            var segA:MovieClip = this["seg" + i];
            var segB:MovieClip = this["seg" + (i+1)];
            drag(segB, segA._x, segA._y);
        }
    }
    // from ch14_04: end

    // from ch14_03: begin
    function drag(seg:MovieClip, x:Number, y:Number)
    {
        var dx:Number = x - seg._x;
        var dy:Number = y - seg._y;
        var angle:Number = Math.atan2(dy, dx);
        seg._rotation = angle * 180 / Math.PI;
        seg._x = x - Math.cos(angle) * segLength;
        seg._y = y - Math.sin(angle) * segLength;
    }
    // from ch14_03: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_05.prototype;
        IkProbe.watch(mc);
        Ch14_05(mc).init();
    }
}
