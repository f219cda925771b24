/**
 * ch14_09.fla: "ActionScripting the law of cosines" (Figures 14-7 to 14-9):
 * the two angles of a two-segment arm solved exactly from the triangle
 * base, elbow, target. seg1 is the base; the elbow always bends one way.
 *
 * The lines between "book: begin" and "book: end" are the book's frame-1
 * code, unchanged (one expression is split across a page break there).
 * The class stands for the root timeline they were typed on.
 */
class Ch14_09 extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/ch14_09.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;

    // book: begin
    var segLength:Number = 60;
    function onEnterFrame():Void
    {
        var dx:Number = _xmouse - seg1._x;
        var dy:Number = _ymouse - seg1._y;
        var dist:Number = Math.sqrt(dx * dx + dy * dy);

        var a:Number = segLength;
        var b:Number = segLength;
        var c:Number = Math.min(dist, a + b);

        var B:Number = Math.acos((b * b - a * a - c * c) /
            (-2 * a * c));
        var C:Number = Math.acos((c * c - a * a - b * b) /
            (-2 * a * b));
        var D:Number = Math.atan2(dy, dx);
        var E:Number = D + B + Math.PI + C;

        seg1._rotation = (D + B) * 180 / Math.PI;

        seg0._x = seg1._x + Math.cos(D + B) * segLength;
        seg0._y = seg1._y + Math.sin(D + B) * segLength;

        seg0._rotation = E * 180 / Math.PI;
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_09.prototype;
        IkProbe.watch(mc);
    }
}
