/**
 * "Dragging two segments", the first listing (no file name in the book):
 * the one-segment drag copied and pasted for seg1, both segments at 50%.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged. The class stands for the root timeline they were typed on.
 * The second "var dx" redeclares a local, which Flash 8 allowed (every var
 * belongs to the whole function); the compiler accepts it with a warning.
 */
class DragTwoSegmentsInline extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/drag_two_segments_inline.toml).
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
        seg0._x = _xmouse - Math.cos(angle) * segLength;
        seg0._y = _ymouse - Math.sin(angle) * segLength;

        var dx:Number = seg0._x - seg1._x;
        var dy:Number = seg0._y - seg1._y;
        var angle:Number = Math.atan2(dy, dx);
        seg1._rotation = angle * 180 / Math.PI;
        seg1._x = seg0._x - Math.cos(angle) * segLength;
        seg1._y = seg0._y - Math.sin(angle) * segLength;
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = DragTwoSegmentsInline.prototype;
        IkProbe.watch(mc);
    }
}
