/**
 * ch14_06.fla: "Reaching for the mouse" (Figure 14-4): seg0 reaches for the
 * mouse, seg1 reaches for where seg0 would like to be (tx, ty), then seg0 is
 * put back on the end of seg1. seg1's base stays where it was placed.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged. The class stands for the root timeline they were typed on.
 * "var dx" and the others are declared twice in one function, which Flash 8
 * allowed; the compiler accepts it with a warning.
 */
class Ch14_06 extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/ch14_06.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;

    // book: begin
    var segLength:Number = 60;

    function onEnterFrame():Void
    {
        var dx:Number = _xmouse - seg0._x;
        var dy:Number = _ymouse - seg0._y;
        var angle:Number = Math.atan2(dy, dx);
        seg0._rotation = angle * 180 / Math.PI;

        var tx:Number = _xmouse - Math.cos(angle) * segLength;
        var ty:Number = _ymouse - Math.sin(angle) * segLength;

        var dx:Number = tx - seg1._x;
        var dy:Number = ty - seg1._y;
        var angle:Number = Math.atan2(dy, dx);
        seg1._rotation = angle * 180 / Math.PI;

        seg0._x = seg1._x + Math.cos(seg1._rotation * Math.PI / 180)
                    * segLength;
        seg0._y = seg1._y + Math.sin(seg1._rotation * Math.PI / 180)
                    * segLength;
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_06.prototype;
        IkProbe.watch(mc);
    }
}
