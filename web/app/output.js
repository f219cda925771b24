// The Output panel, as Flash 8's: the movie's trace() lines, in order, cleared on each Test Movie.

import { el } from "./dom.js";

const MAX_LINES = 2000;

export function createOutput(container) {
  const lines = el("pre", { class: "output-lines", id: "output-lines", tabindex: "0" });
  const empty = el("p", { class: "muted small output-empty", text: "trace() lines of the movie appear here." });
  container.replaceChildren(
    el("section", { class: "output panel", "aria-labelledby": "output-label" },
      el("h2", { id: "output-label", class: "output-label", text: "Output" }), empty, lines));
  let count = 0;

  function append(line) {
    // A movie that traces every frame would otherwise grow the page without end.
    if (count >= MAX_LINES) lines.firstChild?.remove(); else count++;
    lines.append(`${line}\n`);
    empty.hidden = true;
    lines.scrollTop = lines.scrollHeight;
  }

  function clear() {
    lines.replaceChildren();
    count = 0;
    empty.hidden = false;
  }

  return { append, clear, get text() { return lines.textContent; } };
}
