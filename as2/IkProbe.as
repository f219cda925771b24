/**
 * IkProbe lets a web page steer a chapter-14 movie and watch it, frame by
 * frame, without changing a line of the example's code. Each example's main()
 * calls IkProbe.watch(mc) right after making the root timeline an instance of
 * its class. watch(mc):
 *
 * 1. Turns parameters into Numbers. FlashVars (numSegments=5, segLength=80,
 *    grav, bounce, vx, vy, ...) arrive on the root timeline as strings; every
 *    string property that reads as a number becomes that Number, so the
 *    example's arithmetic works on it as on its own variables. The book's
 *    variables in limits() keep to the bounds the page gives them: a value
 *    outside is brought to the nearest bound, a count to a whole number, and a
 *    value that is not a finite number is deleted, so the example's own value
 *    stands. Each of these is trace()d. So a movie played on its own, with any
 *    FlashVars, cannot be made to attach a million segments.
 *
 * 2. Adds segments. If mc.numSegments is larger than the number of clips
 *    seg0, seg1, ... on stage, it attaches the missing ones from the library
 *    symbol exported as "segment", named seg<i>, each at the next free depth,
 *    at the position and scale (_x, _y, _xscale, _yscale) of the last segment
 *    present, rotation 0: the new segments start folded onto the arm's end and
 *    the example's code pulls them into place. If no segment is on stage
 *    (ch14_05 attaches its own), it attaches none.
 *
 * 3. Counts frames with an empty clip of its own, "ikProbeClock" at depth
 *    CLOCK_DEPTH (far above the examples' depths, so attachMovie calls never
 *    replace it); mc.onEnterFrame stays the example's.
 *
 * 4. Registers the ExternalInterface callback "ikProbe", which returns one
 *    flat Array of Numbers:
 *
 *      [0]         frame       frames counted since watch()
 *      [1], [2]    _xmouse, _ymouse of the root timeline
 *      [3]         n           number of clips seg0 .. seg(n-1) (counting
 *                              stops at the first name that is missing)
 *      [4+3i]      seg<i>._x
 *      [5+3i]      seg<i>._y
 *      [6+3i]      seg<i>._rotation          for i = 0 .. n-1
 *      [4+3n]      1 if the timeline has a clip named ball, else 0
 *      [5+3n]      ball._x     (0 without a ball)
 *      [6+3n]      ball._y     (0 without a ball)
 *      [7+3n]      vx          the timeline's vx (0 without a ball)
 *      [8+3n]      vy          the timeline's vy (0 without a ball)
 *
 *    The page's reader is parseProbe() in web/lib/movie.js.
 *
 * 5. Registers "ikProbeFrame", which returns the frame count alone. Each value
 *    handed over costs the player a few microseconds, so a page that looks
 *    more often than the movie plays asks this first and takes a snapshot
 *    only when a frame has passed.
 *
 * 6. Registers "ikProbeValues", which takes an Array of names and returns
 *    the timeline's value of each as a Number (NaN for one it does not have):
 *    the page's Parameters form shows what the playing movie uses.
 */
class IkProbe
{
    static var CALLBACK_NAME:String = "ikProbe";
    static var FRAME_CALLBACK_NAME:String = "ikProbeFrame";
    static var VALUES_CALLBACK_NAME:String = "ikProbeValues";
    static var CLOCK_DEPTH:Number = 1048000;

    static var timeline:MovieClip;
    static var frame:Number = 0;

    static function watch(mc:MovieClip):Void
    {
        IkProbe.timeline = mc;
        numbersFromFlashVars(mc);
        attachMissingSegments(mc);
        startFrameCounter(mc);
        flash.external.ExternalInterface.addCallback(CALLBACK_NAME, null, IkProbe.snapshot);
        flash.external.ExternalInterface.addCallback(FRAME_CALLBACK_NAME, null, IkProbe.frameNumber);
        flash.external.ExternalInterface.addCallback(VALUES_CALLBACK_NAME, null, IkProbe.values);
    }

    // The book's variables a FlashVar may set, with the kinds and bounds of the
    // page's table, web/parameters.js (tests/unit/parameters.test.js checks
    // that the two agree).
    static function limits():Array
    {
        return [
            {name: "numSegments", kind: "integer", min: 1, max: 200},
            {name: "segLength", kind: "number", min: 5, max: 200},
            {name: "vx", kind: "number", min: -30, max: 30},
            {name: "vy", kind: "number", min: -30, max: 30},
            {name: "grav", kind: "number", min: -2, max: 2},
            {name: "bounce", kind: "number", min: -1.5, max: 0},
            {name: "throwSpeed", kind: "number", min: 1, max: 20},
            {name: "hoopX", kind: "number", min: 300, max: 530},
            {name: "hoopY", kind: "number", min: 60, max: 300}
        ];
    }

    static function numbersFromFlashVars(mc:MovieClip):Void
    {
        var limits:Array = IkProbe.limits();
        var limited:Object = new Object();
        for (var i:Number = 0; i < limits.length; i++)
        {
            limited[limits[i].name] = true;
            keepWithin(mc, limits[i]);
        }
        for (var name in mc)
        {
            if (limited[name] != true && typeof(mc[name]) == "string")
            {
                var text:String = mc[name];
                if (text.length > 0 && !isNaN(Number(text)))
                {
                    mc[name] = Number(text);
                }
            }
        }
    }

    // Makes the FlashVar limit.name a Number within the limit, or deletes it.
    static function keepWithin(mc:MovieClip, limit:Object):Void
    {
        var name:String = limit.name;
        if (typeof(mc[name]) != "string")
        {
            return;
        }
        var value:Number = Number(mc[name]);
        var text:String = shown(mc[name]);
        if (text.length == 0 || !isFinite(value))
        {
            delete mc[name];
            refuse(name + " \"" + text + "\" is not a finite number: ignored");
            return;
        }
        var whole:Number = limit.kind == "integer" ? Math.round(value) : value;
        if (whole < limit.min)
        {
            mc[name] = limit.min;
            refuse(name + " " + text + " is below " + limit.min + ": using " + limit.min);
        }
        else if (whole > limit.max)
        {
            mc[name] = limit.max;
            refuse(name + " " + text + " is above " + limit.max + ": using " + limit.max);
        }
        else
        {
            mc[name] = whole;
            if (whole != value)
            {
                refuse(name + " " + text + " is not a whole number: using " + whole);
            }
        }
    }

    // A FlashVar as the trace shows it: a long one is cut.
    static function shown(text:String):String
    {
        return text.length > 40 ? text.substr(0, 40) + "..." : text;
    }

    static function refuse(what:String):Void
    {
        trace("IkProbe: FlashVar " + what);
    }

    static function countSegments(mc:MovieClip):Number
    {
        var n:Number = 0;
        while (mc["seg" + n] != undefined)
        {
            n++;
        }
        return n;
    }

    static function attachMissingSegments(mc:MovieClip):Void
    {
        var wanted:Number = mc["numSegments"];
        var present:Number = countSegments(mc);
        if (present == 0 || !(wanted > present))
        {
            return;
        }
        var last:MovieClip = mc["seg" + (present - 1)];
        for (var i:Number = present; i < wanted; i++)
        {
            var seg:MovieClip = mc.attachMovie("segment", "seg" + i, mc.getNextHighestDepth());
            seg._x = last._x;
            seg._y = last._y;
            seg._xscale = last._xscale;
            seg._yscale = last._yscale;
        }
    }

    static function startFrameCounter(mc:MovieClip):Void
    {
        var clock:MovieClip = mc.createEmptyMovieClip("ikProbeClock", CLOCK_DEPTH);
        clock.onEnterFrame = function():Void
        {
            IkProbe.frame++;
        };
    }

    static function frameNumber():Number
    {
        return IkProbe.frame;
    }

    static function values(names:Array):Array
    {
        var mc:MovieClip = IkProbe.timeline;
        var found:Array = new Array();
        for (var i:Number = 0; i < names.length; i++)
        {
            found.push(Number(mc[names[i]]));
        }
        return found;
    }

    static function snapshot():Array
    {
        var mc:MovieClip = IkProbe.timeline;
        var values:Array = new Array();
        values.push(IkProbe.frame);
        values.push(mc._xmouse);
        values.push(mc._ymouse);
        var n:Number = countSegments(mc);
        values.push(n);
        for (var i:Number = 0; i < n; i++)
        {
            var seg:MovieClip = mc["seg" + i];
            values.push(seg._x);
            values.push(seg._y);
            values.push(seg._rotation);
        }
        var ball:MovieClip = mc["ball"];
        if (ball == undefined)
        {
            values.push(0);
            values.push(0);
            values.push(0);
            values.push(0);
            values.push(0);
        }
        else
        {
            values.push(1);
            values.push(ball._x);
            values.push(ball._y);
            values.push(Number(mc["vx"]));
            values.push(Number(mc["vy"]));
        }
        return values;
    }
}
