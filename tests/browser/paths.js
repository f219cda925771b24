// Mouse paths for the frame-by-frame tests: one pointer position per frame,
// in stage pixels (negative or past 550 x 400 means off the player). Each
// position carries the name of the part of the path it belongs to, so a
// failure says where the mouse was going.

const STAGE = { width: 550, height: 400 };
// Keep "inside" moves off the last pixel row/column, where the edge is.
const MARGIN = 2;

const clampInside = (v, size) => Math.min(size - MARGIN, Math.max(MARGIN, v));
const inside = (x, y) => ({ x: clampInside(x, STAGE.width), y: clampInside(y, STAGE.height) });

function repeat(point, frames, part) {
  return Array.from({ length: frames }, () => ({ ...point, part }));
}

function line(from, to, frames, part) {
  return Array.from({ length: frames }, (_, i) => {
    const t = (i + 1) / frames;
    return { x: from.x + (to.x - from.x) * t, y: from.y + (to.y - from.y) * t, part };
  });
}

function circle(center, radius, frames, part, turns = 1) {
  return Array.from({ length: frames }, (_, i) => {
    const angle = (2 * Math.PI * turns * (i + 1)) / frames;
    return { ...inside(center.x + radius * Math.cos(angle), center.y + radius * Math.sin(angle)), part };
  });
}

// A small fixed-seed generator: the same "random" jumps on every run.
function jumps(frames, seed, part) {
  let state = seed >>> 0;
  const next = () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
  return Array.from({ length: frames }, () => ({
    ...inside(next() * STAGE.width, next() * STAGE.height),
    part,
  }));
}

// base: where the arm is fixed (reaching) or the stage centre (dragging);
// reach: how far the arm's tip gets from the base.
export function standardPath(base, reach) {
  const near = inside(base.x + reach * 0.5, base.y + reach * 0.2);
  const far = inside(base.x - reach * 2, base.y - reach * 1.5);
  return [
    ...repeat(near, 24, "standing still so the chain settles"),
    ...circle(base, reach * 0.6, 30, "circling inside reach"),
    ...line(near, far, 6, "out of reach"),
    ...repeat(far, 8, "out of reach, still"),
    ...circle(base, reach * 1.6, 24, "circling out of reach"),
    ...line(inside(base.x - reach * 0.8, base.y), inside(base.x + reach * 0.8, base.y), 16, "across the base"),
    ...line(inside(base.x, base.y - reach * 0.8), inside(base.x, base.y + reach * 0.8), 8, "across the base, up to down"),
    ...jumps(16, 14, "fast jumps"),
    ...[
      { x: 100.5, y: 200.5 },
      { x: 101.5, y: 203.5 },
      { x: 250.25, y: 120.75 },
      { x: 333.5, y: 66.5 },
    ].map((p) => ({ ...p, part: "half pixels (ties to even)" })),
    ...repeat({ x: -30, y: 120 }, 3, "off the stage, left"),
    ...repeat({ x: 620, y: 240 }, 3, "off the stage, right"),
    ...repeat({ x: 300, y: 440 }, 3, "off the stage, below"),
    ...repeat(inside(base.x + reach * 0.3, base.y - reach * 0.4), 1, "back on the stage"),
    ...repeat(inside(base.x - reach * 0.4, base.y + reach * 0.3), 24, "standing still again"),
  ];
}

export { STAGE };
