// The live table of every segment's _x, _y, _rotation as the running movie reports them.

import { el, setText } from "./dom.js";

export function formatNumber(value, digits) {
  return typeof value === "number" && Number.isFinite(value) ? value.toFixed(digits) : String(value);
}

export function createSegmentTable(container) {
  const body = el("tbody");
  const ball = el("p", { class: "ball-readout muted" });
  container.replaceChildren(
    el("table", { class: "segments" },
      el("thead", {}, el("tr", {},
        el("th", { text: "clip" }), el("th", { text: "_x" }), el("th", { text: "_y" }), el("th", { text: "_rotation" }))),
      body),
    ball,
  );
  let rows = [];

  function ensureRows(count) {
    if (rows.length === count) return;
    rows = Array.from({ length: count }, (_, index) => {
      const cells = [el("td", { text: `seg${index}` }), el("td"), el("td"), el("td")];
      return el("tr", { "data-segment": index }, cells);
    });
    body.replaceChildren(...rows);
  }

  function update(probe) {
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

  return { update };
}
