/**
 * ch14_02.fla: "Dragging with a single segment".
 * seg0 hangs from the mouse by its second pivot and is dragged behind it.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged. The class stands for the root timeline they were typed on.
 */
class Ch14_02 extends MovieClip
{
    // The instance placed on stage in the FLA (fla_equivalents/ch14_02.toml).
    var seg0:MovieClip;

    // book: begin
    var segLength:Number = 120;

    function onEnterFrame():Void
    {
        var dx:Number = _xmouse - seg0._x;
        var dy:Number = _ymouse - seg0._y;
        var angle:Number = Math.atan2(dy, dx);
        seg0._rotation = angle * 180 / Math.PI;
        seg0._x = _xmouse - Math.cos(angle) * segLength;
        seg0._y = _ymouse - Math.sin(angle) * segLength;
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_02.prototype;
        IkProbe.watch(mc);
    }
}
