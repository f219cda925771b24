/**
 * The probe's entry for frame code. Test Movie of a Frame 1 view (and the
 * frame checks of tests/browser/) compile the frame's text with
 *
 *   as2c -swf stage.swf -out movie.swf -version 8 -cp as2 -main IkTimeline.as -timeline frame1.as
 *
 * With -main, the classes and IkTimeline.main(this) run before frame 1's own
 * actions, so the probe is watching when the book's code starts, as it is
 * when a class's main calls IkProbe.watch(mc). The probe counts frames with a
 * clip of its own (IkProbe.startFrameCounter), so the onEnterFrame the frame
 * code gives the timeline stays the frame code's.
 *
 * Frame code sets its variables after main has run, where a class had them on
 * its prototype before: the segments a changed numSegments asks for are
 * attached on the first enterFrame (attachSegmentsLater).
 */
class IkTimeline
{
    static var SEGMENTS_DEPTH:Number = IkProbe.CLOCK_DEPTH + 1;

    static function main(mc:MovieClip):Void
    {
        IkProbe.watch(mc);
        attachSegmentsLater(mc);
    }

    // The frame code sets numSegments after watch() has looked for it, so the
    // segments it asks for are attached on the first enterFrame, by a clip
    // that then removes itself (a class's numSegments was there to be read).
    static function attachSegmentsLater(mc:MovieClip):Void
    {
        var later:MovieClip = mc.createEmptyMovieClip("ikTimelineSegments", SEGMENTS_DEPTH);
        later.onEnterFrame = function():Void
        {
            IkProbe.attachMissingSegments(mc);
            this.removeMovieClip();
        };
    }
}
