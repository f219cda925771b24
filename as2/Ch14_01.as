/**
 * ch14_01.fla: "Reaching with a single segment" (Figure 14-1).
 * seg0 turns toward the mouse.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged. The class stands for the root timeline they were typed on.
 */
class Ch14_01 extends MovieClip
{
    // The instance placed on stage in the FLA (fla_equivalents/ch14_01.toml).
    var seg0:MovieClip;

    // book: begin
    function onEnterFrame():Void
    {
        var dx:Number = _xmouse - seg0._x;
        var dy:Number = _ymouse - seg0._y;
        var angle:Number = Math.atan2(dy, dx);
        seg0._rotation = angle * 180 / Math.PI;
    }
    // book: end

    /**
     * MTASC-style entry, called from frame 1 with the root timeline: the
     * timeline becomes an instance of this class, so that _xmouse, seg0 and
     * onEnterFrame mean what they meant in the book's frame code.
     */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_01.prototype;
        IkProbe.watch(mc);
    }
}
