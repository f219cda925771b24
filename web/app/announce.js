// What a screen reader is told of the running movie, through a polite live region that is not seen
// on the page: written only when there is something new, and at most once every intervalMs, so a
// reader hears the last of a burst (a movie tracing every frame), not every frame.

import { el } from "./dom.js";

export function liveRegion() {
  return el("p", { class: "visually-hidden", role: "status", "aria-live": "polite", "aria-atomic": "true" });
}

// say(text) now, or when intervalMs has passed since the last announcement; a newer text replaces a
// waiting one. text may be a function, asked for the text when it is written. clear() drops what is
// waiting and empties the region.
export function createAnnouncer(region, { intervalMs = 2000 } = {}) {
  let last = -Infinity;
  let waiting = null;
  let timer = null;

  function write() {
    timer = null;
    last = Date.now();
    const text = typeof waiting === "function" ? waiting() : waiting;
    waiting = null;
    region.textContent = text;
  }

  function say(text) {
    waiting = text;
    if (timer !== null) return;
    const wait = last + intervalMs - Date.now();
    if (wait <= 0) write();
    else timer = setTimeout(write, wait);
  }

  function clear() {
    clearTimeout(timer);
    timer = null;
    waiting = null;
    region.textContent = "";
  }

  return { say, clear };
}
