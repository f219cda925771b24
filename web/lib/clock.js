// Manual clock for pages that play SWFs in Ruffle.
//
// Ruffle advances the movie from window.requestAnimationFrame callbacks using
// the elapsed time it is given. Replacing requestAnimationFrame and
// performance.now with a clock we drive ourselves lets a page (or a test)
// run the movie one frame at a time, and run it at normal speed again.
// The callbacks get the manual time; performance.now is the manual time plus the real time spent
// inside the callbacks, so that a script that never ends still meets the player's time limit.
//
// API (kept stable; the teach-along page and the tests depend on it):
//
//   import { installManualClock } from "/web/lib/clock.js";
//   const clock = installManualClock({ fps: 24 });   // BEFORE Ruffle loads
//
//   clock.advance(ms)   moves time forward by ms and runs the animation-frame
//                       callbacks queued so far with the new time; returns how
//                       many ran. Callbacks they queue wait for the next call.
//   clock.play()        runs on its own again: each real animation frame moves
//                       the manual time forward by the real time elapsed
//                       (at most maxStepMs), so Ruffle plays at the movie's own
//                       frame rate.
//   clock.pause()       stops that; from now on only advance() moves time.
//   clock.afterEachFrame(fn)  while playing, runs fn() after the callbacks of every real
//                       animation frame, so what a page draws from the movie lands in the frame
//                       the movie drew; returns a function that stops it.
//   clock.playing       true while playing.
//   clock.now()         the manual time in ms.
//   clock.frameMs       duration of one movie frame (set by setFrameRate).
//   clock.setFrameRate(fps)
//   clock.reset()       (paused, no player left on the page) puts the manual time back to 0
//                       and forgets the queued callbacks, so the next movie starts as it would
//                       in a fresh page.
//   clock.uninstall()   puts the real functions back.
//
// The clock starts paused. Installing twice returns the installed clock.

const DEFAULT_FPS = 24;
// A tab that was hidden for a while must not make the movie jump many frames.
const DEFAULT_MAX_STEP_MS = 100;

export function installManualClock({ fps = DEFAULT_FPS, maxStepMs = DEFAULT_MAX_STEP_MS } = {}) {
  if (window.__manualClock) return window.__manualClock;

  const realRequestAnimationFrame = window.requestAnimationFrame.bind(window);
  const realCancelAnimationFrame = window.cancelAnimationFrame.bind(window);
  const realPerformanceNow = performance.now.bind(performance);

  // Manual time starts at 0: Ruffle measures its first tick from 0, so any
  // other start would run that many frames at once on the first advance().
  let now = 0;
  let nextId = 1;
  let queue = new Map(); // id -> callback, in request order
  const afterFrame = new Set();
  let playing = false;
  let realFrameId = 0;
  let lastRealTime = 0;

  function requestAnimationFrame(callback) {
    const id = nextId++;
    queue.set(id, callback);
    return id;
  }

  function cancelAnimationFrame(id) {
    queue.delete(id);
  }

  // Same as the browser: one failing callback doesn't stop the others.
  function runSafely(callback, ...args) {
    try {
      callback(...args);
    } catch (error) {
      setTimeout(() => {
        throw error;
      });
    }
  }

  // The real time spent inside the callbacks so far, and when the one running began: performance.now
  // counts it, so that a script that never ends meets the player's own time limit (Ruffle measures
  // it with performance.now; with the manual time alone it would wait for ever). The callbacks get
  // the manual time itself, which is what decides when a frame runs.
  let spent = 0;
  let runningSince = null;
  const manualNow = () => now + spent + (runningSince === null ? 0 : realPerformanceNow() - runningSince);

  function runQueued() {
    const due = queue;
    queue = new Map();
    runningSince = realPerformanceNow();
    try {
      for (const callback of due.values()) runSafely(callback, now);
    } finally {
      spent += realPerformanceNow() - runningSince;
      runningSince = null;
    }
    return due.size;
  }

  function advance(ms) {
    if (!(ms >= 0)) throw new Error(`clock.advance needs a time >= 0 in ms, got ${ms}`);
    now += ms;
    return runQueued();
  }

  function onRealFrame(realTime) {
    if (!playing) return;
    const elapsed = Math.min(Math.max(realTime - lastRealTime, 0), maxStepMs);
    lastRealTime = realTime;
    advance(elapsed);
    for (const listener of afterFrame) runSafely(listener);
    realFrameId = realRequestAnimationFrame(onRealFrame);
  }

  const clock = {
    frameMs: 1000 / fps,
    get playing() {
      return playing;
    },
    now: () => now,
    advance,
    afterEachFrame(listener) {
      afterFrame.add(listener);
      return () => afterFrame.delete(listener);
    },
    play() {
      if (playing) return;
      playing = true;
      lastRealTime = realPerformanceNow();
      realFrameId = realRequestAnimationFrame(onRealFrame);
    },
    pause() {
      playing = false;
      realCancelAnimationFrame(realFrameId);
    },
    setFrameRate(newFps) {
      if (!(newFps > 0)) throw new Error(`frame rate must be > 0, got ${newFps}`);
      clock.frameMs = 1000 / newFps;
    },
    reset() {
      if (playing) throw new Error("clock.reset needs a paused clock");
      now = 0;
      spent = 0;
      queue = new Map();
    },
    uninstall() {
      clock.pause();
      window.requestAnimationFrame = realRequestAnimationFrame;
      window.cancelAnimationFrame = realCancelAnimationFrame;
      performance.now = realPerformanceNow;
      delete window.__manualClock;
    },
  };

  window.requestAnimationFrame = requestAnimationFrame;
  window.cancelAnimationFrame = cancelAnimationFrame;
  performance.now = manualNow;
  window.__manualClock = clock;
  return clock;
}
