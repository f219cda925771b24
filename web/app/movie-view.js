// One example's live view: the movie in its stage box (as wide as its column, up to the movie's
// 550 px: style.css), the overlay canvas above it, the segment table, and the reading of the probe
// that feeds them. Used by the example and compare pages.

import { el, showFailure } from "./dom.js";
import { STAGE, exampleTitle } from "/web/examples.js";
import { createOverlay } from "./overlay.js";
import { createSegmentTable } from "./segment-table.js";
import { movieLabel, openMovie, readFrameSafely, readProbeSafely, swfUrl } from "./stage.js";

// What a reader who cannot see the movie is told it answers to.
const HOW_TO_DRIVE = {
  mouse: "It follows the pointer over the movie: move the mouse, or drag a finger, on it.",
  ball: "It plays by itself; the pointer does not steer it.",
};

function sameReading(a, b) {
  if (!a || !b || a.frame !== b.frame || a.mouseX !== b.mouseX || a.mouseY !== b.mouseY) return false;
  if (a.segments.length !== b.segments.length || Boolean(a.ball) !== Boolean(b.ball)) return false;
  const same = (p, q, keys) => keys.every((key) => Object.is(p[key], q[key]));
  return a.segments.every((segment, i) => same(segment, b.segments[i], ["x", "y", "rotation"]))
    && (!a.ball || same(a.ball, b.ball, ["x", "y", "vx", "vy"]));
}

export function createMovieView(example, { tableContainer = null, capturePointer = false, segLength: length = 60 } = {}) {
  const host = el("div", { class: "player-host" });
  const canvas = el("canvas", { class: "overlay", "aria-hidden": "true" });
  const message = el("div", { class: "stage-message", hidden: true });
  // What the player said about the movie playing (a script it stopped), until the next load.
  const alert = el("div", { class: "stage-alert", role: "alert", hidden: true });
  const layer = capturePointer ? el("div", { class: "pointer-layer", title: "Pointer drives both movies" }) : null;
  const described = `stage-about-${example.name}`;
  const stage = el("div", {
    class: "stage", "data-example": example.name, style: `aspect-ratio:${STAGE.width} / ${STAGE.height}`,
    role: "group", "aria-label": `Movie ${example.name}: ${exampleTitle(example)}`, "aria-describedby": described,
  }, el("p", { class: "visually-hidden", id: described, text: `${example.description} ${HOW_TO_DRIVE[example.target ?? "mouse"]}` }),
  host, canvas, layer, message, alert);
  const overlay = createOverlay(canvas, STAGE);
  const table = tableContainer ? createSegmentTable(tableContainer) : null;
  const listeners = new Set();
  let movie = null;
  let probe = null;
  let segLength = length;
  let loadCount = 0;

  function say(text, kind = "info") {
    message.hidden = !text;
    message.className = `stage-message ${kind}`;
    message.replaceChildren(text ? el("p", { text }) : "");
  }

  function warn(text) {
    alert.hidden = !text;
    alert.textContent = text;
    stage.dataset.alert = text ? "shown" : "";
  }

  function unload() {
    movie?.destroy?.();
    movie = null;
    probe = null;
    host.replaceChildren();
    overlay.draw(example.kind, null, segLength);
  }

  // url: a SWF other than swf/<name>.swf (Test Movie's); data: its bytes; onTrace(line): the movie's
  // trace() lines. The player on the stage takes the new movie (Ruffle starts a new instance in
  // it), which is quicker than a new player.
  async function load({ flashvars = {}, timeoutMs, length, url = swfUrl(example.name), data = null, maxExecutionSeconds, onTrace } = {}) {
    const generation = ++loadCount;
    warn("");
    const player = movie?.player ?? null;
    if (!player) host.replaceChildren();
    movie = null;
    probe = null;
    overlay.draw(example.kind, null, segLength);
    if (length !== undefined) segLength = length;
    stage.dataset.state = "loading";
    stage.dataset.movie = url.startsWith("blob:") ? "tested" : "committed";
    say(`Loading ${movieLabel(url)}…`);
    try {
      const loaded = await openMovie(host, example.name, { flashvars, timeoutMs, url, data, player, maxExecutionSeconds, onTrace });
      if (generation !== loadCount) return null;
      movie = loaded;
      stage.dataset.state = "ready";
      say("");
      await refresh();
      return movie;
    } catch (error) {
      if (generation !== loadCount) return null;
      host.replaceChildren();
      stage.dataset.state = "failed";
      message.hidden = false;
      message.className = "stage-message error";
      showFailure(message, `Could not play ${movieLabel(url)}`, error.detail ?? error.message);
      throw error;
    }
  }

  // Reads the running movie once and redraws everything that depends on it. whenMoved: only if a
  // frame has passed since the last reading. A whole reading hands over three numbers a segment,
  // each costly for the player, and the page looks more often than the movie plays; the frame
  // counter alone is one number.
  async function refresh({ whenMoved = false } = {}) {
    if (!movie) return null;
    if (whenMoved && probe && readFrameSafely(movie) === probe.frame) return probe;
    const reading = await readProbeSafely(movie);
    if (!reading) return probe;
    // The page reads faster than the movie's frame rate; an unchanged reading redraws nothing.
    if (sameReading(reading, probe)) return probe;
    probe = reading;
    overlay.draw(example.kind, probe, segLength, example.target);
    table?.update(probe);
    for (const listener of listeners) listener(probe);
    return probe;
  }

  return {
    example, stage, host, canvas, overlay, load, refresh, unload, say, warn,
    // Tells a screen reader the table's reading (after a pause or a step, not while playing).
    announce: () => table?.announce(),
    get movie() { return movie; },
    get probe() { return probe; },
    get pointerLayer() { return layer; },
    onProbe(listener) { listeners.add(listener); },
  };
}
