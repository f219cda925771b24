// Drives one or more movie views from the page's manual clock: play, pause, step one frame, and a
// steady refresh of the probe readings while playing. One clock for the page keeps compared movies
// in lockstep.

import { installManualClock } from "/web/lib/clock.js";

let clock = null;
export function pageClock() {
  clock ??= installManualClock();
  return clock;
}

const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));

// stepFrame() runs the player's queued animation callback; if the player had none queued at that
// instant the frame counter does not move. Giving the page a task to queue it again and retrying
// is enough.
async function stepOnce(movie, tries = 3) {
  for (let attempt = 1; ; attempt++) {
    try {
      return movie.stepFrame();
    } catch (error) {
      if (attempt >= tries || !/stuck/.test(error.message)) throw error;
      await nextTask();
    }
  }
}

export function createTransport(views, { onFrame = () => {}, onStepError = (error) => console.warn(error.message) } = {}) {
  const manual = pageClock();
  let stepping = false;

  async function refreshAll(options) {
    const probes = await Promise.all(views.map((view) => view.refresh(options)));
    onFrame(probes);
    return probes;
  }

  // While playing, the views look for a new frame after each of the display's frames has run the
  // movies, and read it when there is one: the overlay and the table are drawn in the frame that
  // shows the movie's picture (one frame of the browser's drawing, not two).
  manual.afterEachFrame(() => { if (!stepping) refreshAll({ whenMoved: true }); });

  function play() { manual.play(); }
  // Pausing reads the movies once more, so what the page shows is the frame the movie holds.
  async function pause() { manual.pause(); await refreshAll(); }
  async function toggle() {
    if (manual.playing) await pause(); else play();
    return manual.playing;
  }

  // One frame for every loaded movie. movie.stepFrame() advances the shared clock by one frame,
  // so it is called once, on the first loaded movie; the others ride the same clock.
  async function step() {
    if (stepping) return null;
    stepping = true;
    try {
      if (manual.playing) manual.pause();
      const driver = views.find((view) => view.movie);
      if (driver) await stepOnce(driver.movie);
      return await refreshAll();
    } catch (error) {
      onStepError(error);
      return null;
    } finally {
      stepping = false;
    }
  }

  return { play, pause, toggle, step, refreshAll, get playing() { return manual.playing; } };
}
