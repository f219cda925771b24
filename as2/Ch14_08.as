/**
 * ch14_08.fla: "Reaching for an object" and "Adding some interaction"
 * (Figure 14-6): the arm of ch14_07 reaches for a bouncing ball, and when
 * its tip touches the ball it throws it up and sideways.
 *
 * The lines between "book: begin" and "book: end" are the book's code,
 * unchanged: the new variables, the final onEnterFrame, moveBall (its listing
 * is split across a page break, which repeats one closing brace) and the
 * final checkHit. segLength, numSegments, position() and reach() carry over
 * from ch14_07 ("this code builds on the last example") and are marked so.
 */
class Ch14_08 extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/ch14_08.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;
    var ball:MovieClip;

    // from ch14_07: begin
    var segLength:Number = 60;
    var numSegments:Number = 2;
    // from ch14_07: end

    // book: begin
    var vx:Number = 5;
    var vy:Number = 0;
    var grav:Number = 0.5;
    var bounce:Number = -0.9;
    var top:Number = 0;
    var bottom:Number = Stage.height;
    var left:Number = 0;
    var right:Number = Stage.width;
    // book: end

    // book: begin
    function onEnterFrame():Void
    {
        moveBall();
        var target = reach(seg0, ball._x, ball._y);
        for(var i:Number = 1;i<numSegments;i++)
        {
            target = reach(this["seg" + i], target.tx, target.ty);
        }
        for(i = numSegments-1;i>=1;i--)
        {
            position(this["seg" + i], this["seg" + (i-1)]);
        }
        checkHit();
    }
    // book: end

    // from ch14_07: begin
    function position(segA:MovieClip, segB:MovieClip):Void
    {
        var angle:Number = segA._rotation * Math.PI / 180;
        segB._x = segA._x + Math.cos(angle) * segLength;
        segB._y = segA._y + Math.sin(angle) * segLength;
    }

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
    // from ch14_07: end

    // book: begin
    function moveBall():Void
    {
        vy += grav;
        ball._x += vx;
        ball._y += vy;
        if(ball._x > right - ball._width / 2)
        {
            ball._x = right - ball._width / 2;
            vx *= bounce;
        }
        else if(ball._x < left + ball._width / 2)
        {
            ball._x = left + ball._width / 2;
            vx *= bounce;
        }
        if(ball._y > bottom - ball._height / 2)
        {
            ball._y = bottom - ball._height / 2;
            vy *= bounce;
        }
        else if(ball._y < top + ball._height / 2)
        {
            ball._y = top + ball._height / 2;
            vy *= bounce;
        }
    }
    // book: end

    // book: begin
    function checkHit():Void
    {
        var angle:Number = seg0._rotation * Math.PI / 180;
        var tx:Number = seg0._x + Math.cos(angle) * segLength;
        var ty:Number = seg0._y + Math.sin(angle) * segLength;

        var dx:Number = tx - ball._x;
        var dy:Number = ty - ball._y;
        var dist:Number = Math.sqrt(dx * dx + dy * dy);
        if(dist < ball._width / 2)
        {
            vx += Math.random() * 2 - 1;
            vy -= 1;
        }
    }
    // book: end

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Ch14_08.prototype;
        IkProbe.watch(mc);
    }
}
