/**
 * Beyond the chapter: a game of basketball. This is not the book's code: it
 * is this project's answer to the chapter's suggestion ("You might want to
 * have it catch the ball and throw it towards a target. A game of basketball
 * maybe?"). The arm, the ball and moveBall() are ch14_08's, carried over and
 * marked; catching, carrying, throwing and scoring are new.
 *
 * The arm reaches for the ball as in ch14_08. When its tip touches a ball
 * that has been in the air for more than catchDelay frames, it catches it:
 * the ball stays on the tip. The arm carries it, easing (reaching each frame
 * for a point easing from the ball toward the lift point), to its lift point
 * (liftAngle degrees from the base, liftReach of the arm's length out) and
 * throws it at the hoop from there. The throw takes |dx| / throwSpeed frames,
 * and moveBall() adds grav to vy before it moves the ball, so after n frames
 * the ball has moved n * vx across and n * vy + grav * n * (n + 1) / 2 down:
 * throwAt() solves that for vx and vy so the arc passes through the hoop. A
 * basket is a ball whose centre crosses the hoop's line going down, within
 * the rim. A missed ball falls and bounces until the arm catches it again.
 */
class Basketball extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/basketball.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;
    var ball:MovieClip;

    // from ch14_08: begin
    var segLength:Number = 60;
    var numSegments:Number = 2;
    var vx:Number = 5;
    var vy:Number = 0;
    var grav:Number = 0.5;
    var bounce:Number = -0.9;
    var top:Number = 0;
    var bottom:Number = Stage.height;
    var left:Number = 0;
    var right:Number = Stage.width;
    // from ch14_08: end

    var hoopX:Number = 450;
    var hoopY:Number = 150;
    var hoopWidth:Number = 50;
    var throwSpeed:Number = 7;
    var liftAngle:Number = -60;
    var liftReach:Number = 0.75;
    var liftRange:Number = 2;
    var easing:Number = 0.2;
    var catchDelay:Number = 10;

    var holding:Boolean = false;
    var airTime:Number = 0;
    var score:Number = 0;
    var scoreField:TextField;

    function init():Void
    {
        drawHoop();
        scoreField = createTextField("scoreField", getNextHighestDepth(), 10, 8, 200, 28);
        scoreField.selectable = false;
        scoreField.setNewTextFormat(new TextFormat("_sans", 18, 0x333333, true));
        showScore();
    }

    function onEnterFrame():Void
    {
        var lastY:Number = ball._y;
        if(holding)
        {
            var carry:Object = carryPoint();
            reachFor(carry.x, carry.y);
            holdBall();
            checkThrow();
        }
        else
        {
            moveBall();
            reachFor(ball._x, ball._y);
            checkBasket(lastY);
            checkCatch();
        }
    }

    // from ch14_08 (its onEnterFrame's two loops; the second has its own j, as MTASC wants): begin
    function reachFor(x:Number, y:Number):Void
    {
        var target:Object = reach(seg0, x, y);
        for(var i:Number = 1;i<numSegments;i++)
        {
            target = reach(this["seg" + i], target.tx, target.ty);
        }
        for(var j:Number = numSegments-1;j>=1;j--)
        {
            position(this["seg" + j], this["seg" + (j-1)]);
        }
    }
    // from ch14_08: end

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

    // from ch14_08: begin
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
    // from ch14_08: end

    // ch14_08's checkHit, catching instead of kicking.
    function checkCatch():Void
    {
        airTime++;
        var angle:Number = seg0._rotation * Math.PI / 180;
        var tx:Number = seg0._x + Math.cos(angle) * segLength;
        var ty:Number = seg0._y + Math.sin(angle) * segLength;

        var dx:Number = tx - ball._x;
        var dy:Number = ty - ball._y;
        var dist:Number = Math.sqrt(dx * dx + dy * dy);
        if(dist < ball._width / 2 && airTime > catchDelay)
        {
            holding = true;
            vx = 0;
            vy = 0;
            holdBall();
        }
    }

    // A held ball sits on the tip of seg0.
    function holdBall():Void
    {
        var angle:Number = seg0._rotation * Math.PI / 180;
        ball._x = seg0._x + Math.cos(angle) * segLength;
        ball._y = seg0._y + Math.sin(angle) * segLength;
    }

    // Where the arm lifts the ball to before it throws.
    function liftPoint():Object
    {
        var base:MovieClip = this["seg" + (numSegments - 1)];
        var angle:Number = liftAngle * Math.PI / 180;
        var length:Number = numSegments * segLength * liftReach;
        return {x:base._x + Math.cos(angle) * length, y:base._y + Math.sin(angle) * length};
    }

    // Where the held ball is to go next, easing toward the lift point: the
    // arm reaches there, and holdBall() brings the ball along.
    function carryPoint():Object
    {
        var lift:Object = liftPoint();
        return {x:ball._x + (lift.x - ball._x) * easing, y:ball._y + (lift.y - ball._y) * easing};
    }

    function checkThrow():Void
    {
        var lift:Object = liftPoint();
        var dx:Number = lift.x - ball._x;
        var dy:Number = lift.y - ball._y;
        if(Math.sqrt(dx * dx + dy * dy) < liftRange)
        {
            throwAt(hoopX, hoopY);
        }
    }

    // Lets go of the ball with the velocity whose arc passes through x, y.
    function throwAt(x:Number, y:Number):Void
    {
        var dx:Number = x - ball._x;
        var dy:Number = y - ball._y;
        var time:Number = Math.max(1, Math.abs(dx) / throwSpeed);
        vx = dx / time;
        vy = dy / time - grav * (time + 1) / 2;
        holding = false;
        airTime = 0;
    }

    function checkBasket(lastY:Number):Void
    {
        if(lastY < hoopY && ball._y >= hoopY && Math.abs(ball._x - hoopX) < hoopWidth / 2)
        {
            score++;
            showScore();
        }
    }

    function showScore():Void
    {
        scoreField.text = "score: " + score;
    }

    // The rim, in front of the ball, and a net below it.
    function drawHoop():Void
    {
        var hoop:MovieClip = createEmptyMovieClip("hoop", getNextHighestDepth());
        hoop.lineStyle(1, 0x999999, 100);
        hoop.moveTo(hoopX - hoopWidth / 2, hoopY);
        hoop.lineTo(hoopX - hoopWidth / 4, hoopY + 30);
        hoop.lineTo(hoopX + hoopWidth / 4, hoopY + 30);
        hoop.lineTo(hoopX + hoopWidth / 2, hoopY);
        hoop.lineStyle(4, 0xFF6600, 100);
        hoop.moveTo(hoopX - hoopWidth / 2, hoopY);
        hoop.lineTo(hoopX + hoopWidth / 2, hoopY);
    }

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = Basketball.prototype;
        IkProbe.watch(mc);
        mc.init();
    }
}
