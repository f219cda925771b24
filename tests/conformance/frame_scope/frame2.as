// Frame 2 (-timeline 2:frame2.as) runs after frame 1, on the same timeline.
stop();
trace("frame 2 sees " + count + " and " + twice(4));
