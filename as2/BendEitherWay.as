/**
 * Beyond the chapter: the two-segment arm of ch14_09 bending either way.
 * This is not the book's code: it is this project's answer to the exercise
 * the chapter leaves open ("If you want it to bend either way, you'll need to
 * figure out some kind of conditional logic"). The triangle is ch14_09's,
 * carried over and marked; the conditional is new.
 *
 * The rule: the elbow stays up, like an arm standing on a table. The arm
 * keeps the bend it has as long as that bend keeps the elbow level with the
 * base or above it. When the bend it has would drop the elbow below the base
 * and the other bend would keep it up, it bends the other way. With the mouse
 * well below the base both bends drop the elbow, and the arm keeps its bend.
 *
 * bend is 1 for ch14_09's bend (B and C added) and -1 for the other one
 * (B and C subtracted, as in the book's second listing). seg1 is the base.
 */
class BendEitherWay extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/bend_either_way.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;

    // from ch14_09: begin
    var segLength:Number = 60;
    // from ch14_09: end
    var bend:Number = 1;

    function onEnterFrame():Void
    {
        // from ch14_09: begin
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
        // from ch14_09: end

        chooseBend(D, B);
        var E:Number = D + B * bend + Math.PI + C * bend;

        seg1._rotation = (D + B * bend) * 180 / Math.PI;

        seg0._x = seg1._x + Math.cos(D + B * bend) * segLength;
        seg0._y = seg1._y + Math.sin(D + B * bend) * segLength;

        seg0._rotation = E * 180 / Math.PI;
    }

    // Keeps the bend while the elbow stays up; flips it when only the other
    // bend keeps the elbow up. seg1 points at D + B * bend.
    function chooseBend(D:Number, B:Number):Void
    {
        if(elbowDrops(D + B * bend) && !elbowDrops(D - B * bend))
        {
            bend = -bend;
        }
    }

    // Would seg1, turned to angle, put the elbow below the base? (y grows downward.)
    function elbowDrops(angle:Number):Boolean
    {
        return Math.sin(angle) > 0;
    }

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = BendEitherWay.prototype;
        IkProbe.watch(mc);
    }
}
