// The Output panel, as Flash 8's: the movie's trace() lines, in order, cleared on each Test Movie.
// A screen reader hears the new lines politely, gathered: at most one announcement every 2 s.

import { createAnnouncer, liveRegion } from "./announce.js";
import { el } from "./dom.js";

const MAX_LINES = 2000;

export function createOutput(container) {
  const lines = el("pre", { class: "output-lines", id: "output-lines", tabindex: "0", "aria-labelledby": "output-label" });
  const region = liveRegion();
  region.id = "output-announcement";
  const announcer = createAnnouncer(region);
  const empty = el("p", { class: "muted small output-empty", text: "trace() lines of the movie appear here." });
  container.replaceChildren(
    el("section", { class: "output panel", "aria-labelledby": "output-label" },
      el("h2", { id: "output-label", class: "output-label", text: "Output" }), empty, lines, region));
  let count = 0;
  let unannounced = 0;

  function append(line) {
    // A movie that traces every frame would otherwise grow the page without end.
    if (count >= MAX_LINES) lines.firstChild?.remove(); else count++;
    lines.append(`${line}\n`);
    empty.hidden = true;
    lines.scrollTop = lines.scrollHeight;
    unannounced++;
    announcer.say(() => {
      const text = unannounced === 1 ? `Output: ${line}` : `Output: ${unannounced} new lines, the last: ${line}`;
      unannounced = 0;
      return text;
    });
  }

  function clear() {
    lines.replaceChildren();
    count = 0;
    empty.hidden = false;
    unannounced = 0;
    announcer.clear();
  }

  return { append, clear, get text() { return lines.textContent; } };
}
