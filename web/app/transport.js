// Drives one or more movie views from the page's manual clock: play, pause, step one frame, and a
// steady refresh of the probe readings while playing. One clock for the page keeps compared movies
// in lockstep.

import { installManualClock } from "/web/lib/clock.js";

const REFRESH_MS = 1000 / 60;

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

  async function refreshAll() {
    const probes = await Promise.all(views.map((view) => view.refresh()));
    onFrame(probes);
    return probes;
  }

  setInterval(() => { if (manual.playing && !stepping) refreshAll(); }, REFRESH_MS);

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
