/**
 * Beyond the chapter: two arms playing catch. This is not the book's code: it
 * is this project's answer to the chapter's "Or have two arms play catch?".
 * reach(), position() and moveBall() are ch14_07's and ch14_08's, carried
 * over and marked; catching, carrying and throwing are Basketball's, for two
 * arms.
 *
 * Arm 0 is seg0 on seg1 (the left base), arm 1 is seg2 on seg3 (the right
 * base). The arm on whose side of the middle between the bases the ball is
 * reaches for it (the arm holding it reaches for where it carries it); the
 * other arm waits with its tip at its ready point
 * (readyAngle degrees from its base, up and toward the other arm). The arm
 * that catches the ball carries it to its lift point and throws it at the
 * other arm's ready point, so that the ball's arc passes through it: the
 * other arm is waiting there, and reaches for the ball once it crosses the
 * middle. A dropped ball falls and bounces until the arm on its side catches
 * it. Angles are for arm 0; arm 1 mirrors them (see armAngle()).
 */
class TwoArmsPlayCatch extends MovieClip
{
    // The instances placed on stage in the FLA (fla_equivalents/two_arms_play_catch.toml).
    var seg0:MovieClip;
    var seg1:MovieClip;
    var seg2:MovieClip;
    var seg3:MovieClip;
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

    var throwSpeed:Number = 5;
    var liftAngle:Number = -75;
    var readyAngle:Number = -30;
    var liftReach:Number = 0.75;
    var liftRange:Number = 2;
    var easing:Number = 0.2;
    var catchDelay:Number = 10;

    var holder:Number = -1;
    var thrownTo:Number = -1;
    var airTime:Number = 0;
    var passes:Number = 0;
    var passesField:TextField;

    function init():Void
    {
        passesField = createTextField("passesField", getNextHighestDepth(), 10, 8, 200, 28);
        passesField.selectable = false;
        passesField.setNewTextFormat(new TextFormat("_sans", 18, 0x333333, true));
        showPasses();
    }

    function onEnterFrame():Void
    {
        var side:Number = holder;
        if(holder == -1)
        {
            moveBall();
            side = sideOf(ball._x);
            reachWith(side, ball._x, ball._y);
        }
        else
        {
            var carry:Object = carryPoint();
            reachWith(holder, carry.x, carry.y);
        }
        var ready:Object = readyPoint(1 - side);
        reachWith(1 - side, ready.x, ready.y);
        if(holder == -1)
        {
            checkCatch(side);
        }
        else
        {
            holdBall(holder);
            checkThrow();
        }
    }

    // Which arm's side of the middle between the bases x is on.
    function sideOf(x:Number):Number
    {
        if(x < (seg1._x + seg3._x) / 2)
        {
            return 0;
        }
        return 1;
    }

    // ch14_08's reaching loops for one arm of two segments.
    function reachWith(arm:Number, x:Number, y:Number):Void
    {
        var target:Object = reach(this["seg" + (2 * arm)], x, y);
        target = reach(this["seg" + (2 * arm + 1)], target.tx, target.ty);
        position(this["seg" + (2 * arm + 1)], this["seg" + (2 * arm)]);
    }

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

    // ch14_08's checkHit for the tip of one arm, catching instead of kicking.
    function checkCatch(arm:Number):Void
    {
        airTime++;
        var seg:MovieClip = this["seg" + (2 * arm)];
        var angle:Number = seg._rotation * Math.PI / 180;
        var tx:Number = seg._x + Math.cos(angle) * segLength;
        var ty:Number = seg._y + Math.sin(angle) * segLength;

        var dx:Number = tx - ball._x;
        var dy:Number = ty - ball._y;
        var dist:Number = Math.sqrt(dx * dx + dy * dy);
        if(dist < ball._width / 2 && airTime > catchDelay)
        {
            if(arm == thrownTo)
            {
                passes++;
                showPasses();
            }
            holder = arm;
            vx = 0;
            vy = 0;
            holdBall(arm);
        }
    }

    // A held ball sits on the tip of the arm that holds it.
    function holdBall(arm:Number):Void
    {
        var seg:MovieClip = this["seg" + (2 * arm)];
        var angle:Number = seg._rotation * Math.PI / 180;
        ball._x = seg._x + Math.cos(angle) * segLength;
        ball._y = seg._y + Math.sin(angle) * segLength;
    }

    // Arm 1 faces the other way: its angles are arm 0's mirrored left to right.
    function armAngle(arm:Number, angle:Number):Number
    {
        if(arm == 0)
        {
            return angle;
        }
        return -180 - angle;
    }

    // The point angle degrees from the arm's base, liftReach of the arm's length out.
    function armPoint(arm:Number, angle:Number):Object
    {
        var base:MovieClip = this["seg" + (2 * arm + 1)];
        var radians:Number = armAngle(arm, angle) * Math.PI / 180;
        var length:Number = numSegments * segLength * liftReach;
        return {x:base._x + Math.cos(radians) * length, y:base._y + Math.sin(radians) * length};
    }

    function readyPoint(arm:Number):Object
    {
        return armPoint(arm, readyAngle);
    }

    function liftPoint(arm:Number):Object
    {
        return armPoint(arm, liftAngle);
    }

    // Where the held ball is to go next, easing toward the holder's lift
    // point: the holder reaches there, and holdBall() brings the ball along.
    function carryPoint():Object
    {
        var lift:Object = liftPoint(holder);
        return {x:ball._x + (lift.x - ball._x) * easing, y:ball._y + (lift.y - ball._y) * easing};
    }

    function checkThrow():Void
    {
        var lift:Object = liftPoint(holder);
        var dx:Number = lift.x - ball._x;
        var dy:Number = lift.y - ball._y;
        if(Math.sqrt(dx * dx + dy * dy) < liftRange)
        {
            var catcher:Number = 1 - holder;
            var ready:Object = readyPoint(catcher);
            throwAt(ready.x, ready.y);
            thrownTo = catcher;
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
        holder = -1;
        airTime = 0;
    }

    function showPasses():Void
    {
        passesField.text = "passes: " + passes;
    }

    /** MTASC-style entry: the root timeline becomes an instance of this class. */
    static function main(mc:MovieClip):Void
    {
        mc.__proto__ = TwoArmsPlayCatch.prototype;
        IkProbe.watch(mc);
        mc.init();
    }
}
