/**
 * ch14_04.fla: "Dragging more segments" (Figure 14-2): six segments,
 * seg0 through seg5, each dragged to the one before it.
 *
 * The lines between "book: begin" and "book: end" are the book's code,
 * unchanged. The book lists only onEnterFrame ("the only part that
 * changes"); segLength and drag() are ch14_03's, marked "from ch14_03".
 */
class Ch14_04 extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/ch14_04.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;
    var seg2:MovieClip;
    var seg3:MovieClip;
    var seg4:MovieClip;
    var seg5:MovieClip;

    // from ch14_03: begin
    var segLength:Number = 60;
    // from ch14_03: end

    // book: begin
    function onEnterFrame():Void
    {
        drag(seg0, _xmouse, _ymouse);
        for(var i=0;i<5;i++)
        {
            var segA:MovieClip = this["seg" + i];
            var segB:MovieClip = this["seg" + (i+1)];
            drag(segB, segA._x, segA._y);
        }
    }
    // book: end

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
        mc.__proto__ = Ch14_04.prototype;
        IkProbe.watch(mc);
    }
}
