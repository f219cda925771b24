// The live table of every segment's _x, _y, _rotation as the running movie reports them. The table
// itself is not live (it changes every frame); announce() tells a screen reader what it holds, when
// the reader has paused or stepped the movie.

import { liveRegion } from "./announce.js";
import { el, setText } from "./dom.js";

// More segments than this are announced as the first and a count (ch14_05 has fifty).
const SEGMENTS_SAID = 6;

export function formatNumber(value, digits) {
  return typeof value === "number" && Number.isFinite(value) ? value.toFixed(digits) : String(value);
}

export function createSegmentTable(container) {
  const body = el("tbody");
  const ball = el("p", { class: "ball-readout muted" });
  const region = liveRegion();
  container.replaceChildren(
    el("table", { class: "segments" },
      el("thead", {}, el("tr", {},
        el("th", { text: "clip" }), el("th", { text: "_x" }), el("th", { text: "_y" }), el("th", { text: "_rotation" }))),
      body),
    ball,
    region,
  );
  let rows = [];
  let last = null;

  function ensureRows(count) {
    if (rows.length === count) return;
    rows = Array.from({ length: count }, (_, index) => {
      const cells = [el("td", { text: `seg${index}` }), el("td"), el("td"), el("td")];
      return el("tr", { "data-segment": index }, cells);
    });
    body.replaceChildren(...rows);
  }

  function update(probe) {
    last = probe;
    const segments = probe?.segments ?? [];
    ensureRows(segments.length);
    segments.forEach((segment, index) => {
      const cells = rows[index].children;
      setText(cells[1], formatNumber(segment.x, 2));
      setText(cells[2], formatNumber(segment.y, 2));
      setText(cells[3], formatNumber(segment.rotation, 3));
    });
    setText(ball, probe?.ball
      ? `ball: _x ${formatNumber(probe.ball.x, 2)}, _y ${formatNumber(probe.ball.y, 2)}, vx ${formatNumber(probe.ball.vx, 3)}, vy ${formatNumber(probe.ball.vy, 3)}`
      : "");
  }

  function announce() {
    if (last) region.textContent = describeReading(last);
  }

  return { update, announce };
}

// One reading in words: "frame 12: seg0 _x 226.45, _y 164.70, _rotation -143.971; seg1 …".
export function describeReading(probe) {
  const segment = (s, i) => `seg${i} _x ${formatNumber(s.x, 2)}, _y ${formatNumber(s.y, 2)}, _rotation ${formatNumber(s.rotation, 3)}`;
  const segments = probe.segments ?? [];
  const said = segments.length > SEGMENTS_SAID
    ? [segment(segments[0], 0), `and ${segments.length - 1} more segments in the table`]
    : segments.map(segment);
  const ball = probe.ball ? [`ball _x ${formatNumber(probe.ball.x, 2)}, _y ${formatNumber(probe.ball.y, 2)}`] : [];
  return `frame ${probe.frame}: ${[...said, ...ball].join("; ")}`;
}
