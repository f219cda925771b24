/**
 * ch14_03.fla: "Dragging two segments" with the duplicated code moved into
 * drag(): seg0 is dragged to the mouse, seg1 to seg0.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged. The class stands for the root timeline they were typed on.
 */
class Ch14_03 extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/ch14_03.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;

    // book: begin
    var segLength:Number = 60;

    function onEnterFrame():Void
    {
        drag(seg0, _xmouse, _ymouse);
        drag(seg1, seg0._x, seg0._y);
    }

    function drag(seg:MovieClip, x:Number, y:Number)
    {
        var dx:Number = x - seg._x;
        var dy:Number = y - seg._y;
        var angle:Number = Math.atan2(dy, dx);
        seg._rotation = angle * 180 / Math.PI;
        seg._x = x - Math.cos(angle) * segLength;
        seg._y = y - Math.sin(angle) * segLength;
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_03.prototype;
        IkProbe.watch(mc);
    }
}
