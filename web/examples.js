// The example catalogue, in the book's order. Descriptions are ours; the book's prose stays in the book.
//
// kind decides what the overlays can show:
//   "rotate"  – one segment turning toward the mouse from a fixed pivot
//   "drag"    – a chain pulled by its free end; no fixed base, no reach target
//   "reach"   – the chapter's reaching method: tx, ty handed up the chain to a fixed base
//   "cosines" – two segments solved with the law of cosines from a fixed base (seg1)
//   "two-arms" – two reaching arms of two segments each: seg0 on seg1, seg2 on seg3
// params are the book's variables that a movie reads from FlashVars, from the table in parameters.js.
// segLength is what the overlays use for a segment's length when an example has no such variable.

import { parametersOf } from "./parameters.js";

export const STAGE = Object.freeze({ width: 550, height: 400, fps: 24 });

export const PARTS = [
  "Reaching and dragging single segments",
  "Dragging multiple segments",
  "Reaching with multiple segments",
  "Using the standard inverse kinematics method",
];

// The exercises the chapter leaves open, answered by this project (not the book's code).
export const BEYOND = "Beyond the chapter";

const CATALOGUE = [
  {
    name: "ch14_01", className: "Ch14_01", part: PARTS[0],
    section: "Reaching with a single segment", figure: "14-1",
    description: "One segment pivots on its fixed end and turns to point at the mouse with Math.atan2.",
    kind: "rotate", segLength: 120,
  },
  {
    name: "ch14_02", className: "Ch14_02", part: PARTS[0],
    section: "Dragging with a single segment", figure: null,
    description: "The segment turns toward the mouse and then moves so its far pivot sits right on the pointer.",
    kind: "drag",
  },
  {
    name: "drag_two_segments_inline", className: "DragTwoSegmentsInline", part: PARTS[1],
    section: "Dragging two segments", figure: null, variant: "copy-and-paste listing",
    description: "Two half-size segments: the second is dragged to the first with a pasted copy of the same code.",
    kind: "drag",
  },
  {
    name: "ch14_03", className: "Ch14_03", part: PARTS[1],
    section: "Dragging two segments", figure: null, variant: "the drag function",
    description: "The duplicated block becomes drag(seg, x, y): seg0 follows the mouse, seg1 follows seg0.",
    kind: "drag",
  },
  {
    name: "ch14_04", className: "Ch14_04", part: PARTS[1],
    section: "Dragging more segments", figure: "14-2",
    description: "Six segments, each dragged by a for loop onto the pivot of the one before it.",
    kind: "drag",
  },
  {
    name: "ch14_05", className: "Ch14_05", part: PARTS[1],
    section: "Dragging more segments", figure: "14-3", variant: "50 segments",
    description: "The same drag loop over fifty small segments attached at run time: a long, supple chain.",
    kind: "drag",
  },
  {
    name: "ch14_06", className: "Ch14_06", part: PARTS[2],
    section: "Reaching for the mouse", figure: "14-4",
    description: "seg0 turns to the mouse, its wished-for position tx, ty becomes seg1's target, then seg0 is put back on seg1's end.",
    kind: "reach",
  },
  {
    name: "reach_with_reach_function", className: "ReachWithReachFunction", part: PARTS[2],
    section: "Reaching for the mouse", figure: null, variant: "the reach() function",
    description: "The turning code moves into reach(seg, x, y), which returns the next target {tx, ty} for a loop to pass on.",
    kind: "reach",
  },
  {
    name: "ch14_07", className: "Ch14_07", part: PARTS[2],
    section: "Reaching for the mouse", figure: "14-5", variant: "reach() and position()",
    description: "reach() climbs from the free end to the base, position() walks back down: an arm of any length.",
    kind: "reach",
  },
  {
    name: "ch14_08", className: "Ch14_08", part: PARTS[2],
    section: "Reaching for an object · Adding some interaction", figure: "14-6",
    description: "The arm reaches for a bouncing ball instead of the mouse and flicks it upward whenever its tip touches it.",
    kind: "reach", target: "ball",
  },
  {
    name: "ch14_09", className: "Ch14_09", part: PARTS[3],
    section: "ActionScripting the law of cosines", figure: "14-7 – 14-9",
    description: "Sides a, b, c and angles B, C, D, E of the triangle place both segments exactly; the elbow bends one way.",
    kind: "cosines",
  },
  {
    name: "law_of_cosines_bend_other", className: "LawOfCosinesBendOther", part: PARTS[3],
    section: "ActionScripting the law of cosines", figure: null, variant: "bending the other way",
    description: "The same triangle with B and C subtracted instead of added, so the elbow bends the opposite way.",
    kind: "cosines",
  },
  {
    name: "bend_either_way", className: "BendEitherWay", part: BEYOND,
    section: "Bending either way", figure: null, beyond: true,
    description: "ch14_09's arm with the conditional the chapter asks for: it keeps its bend while the elbow stays up, and flips when only the other bend keeps it up.",
    explanation: [
      "The chapter: \"If you want it to bend either way, you'll need to figure out some kind of conditional logic.\" Here is one rule: the elbow stays up, like an arm standing on a table.",
      "The arm keeps the bend it has (bend = 1 is ch14_09's, -1 the other listing's) as long as that bend keeps the elbow level with the base or above it. When the bend it has would drop the elbow below the base and the other bend would keep it up, it bends the other way: move the pointer round the base above it and watch the elbow flip sides as the pointer passes over the top. With the pointer well below the base both bends drop the elbow, and the arm keeps the one it has.",
    ],
    kind: "cosines",
  },
  {
    name: "basketball", className: "Basketball", part: BEYOND,
    section: "Basketball", figure: null, beyond: true,
    description: "ch14_08's arm catches the ball, carries it up and throws it at a hoop, with the release velocity whose arc under grav passes through the hoop.",
    explanation: [
      "The chapter: \"You might want to have it catch the ball and throw it towards a target. A game of basketball maybe?\"",
      "The arm reaches for the ball as in ch14_08. When its tip touches a ball that has been in the air for more than catchDelay (10) frames, it holds it on the tip and carries it to its lift point. From there it throws: the flight takes |dx| / throwSpeed frames, and moveBall adds grav before it moves the ball, so throwAt() solves x + n·vx = hoopX and y + n·vy + grav·n(n+1)/2 = hoopY for vx and vy. A ball that misses falls and bounces until the arm catches it again.",
    ],
    kind: "reach", target: "ball",
  },
  {
    name: "two_arms_play_catch", className: "TwoArmsPlayCatch", part: BEYOND,
    section: "Two arms play catch", figure: null, beyond: true,
    description: "Two arms from two bases: the one on whose side the ball is reaches for it, catches it and throws it to the other, which catches it, and so on.",
    explanation: [
      "The chapter: \"Or have two arms play catch?\"",
      "Arm 0 is seg0 on seg1, arm 1 is seg2 on seg3. The arm on whose side of the middle the ball is reaches for it; the other waits with its tip at its ready point. The catcher carries the ball to its lift point and throws it at the other arm's ready point with Basketball's throwAt(), so the arc passes right where the other tip waits; that arm reaches for the ball once it crosses the middle, and catches it.",
    ],
    kind: "two-arms", target: "ball",
  },
];

export const EXAMPLES = CATALOGUE.map((example) => ({ ...example, params: parametersOf(example.name) }));

// Suggested side-by-side pairs for the comparison view.
export const COMPARISONS = [
  { a: "ch14_07", b: "ch14_09", why: "the chapter's reaching method against the law of cosines" },
  { a: "ch14_09", b: "law_of_cosines_bend_other", why: "the two ways the elbow can bend" },
  { a: "drag_two_segments_inline", b: "ch14_03", why: "copy-and-paste code against the drag function: same motion" },
  { a: "ch14_06", b: "ch14_07", why: "the first two-segment reach against the refactored one" },
  { a: "ch14_09", b: "bend_either_way", why: "one bend always, against the bend chosen by a rule" },
];

// The segment length the overlays use when the reader has not changed it.
export function bookSegLength(example) {
  const param = example.params.find((entry) => entry.name === "segLength");
  return param?.default ?? example.segLength ?? 60;
}

export function findExample(name) {
  return EXAMPLES.find((example) => example.name === name) ?? null;
}

export function exampleIndex(name) {
  return EXAMPLES.findIndex((example) => example.name === name);
}

// The label a reader sees for an example: its section, plus which listing when a section has several.
export function exampleTitle(example) {
  return example.variant ? `${example.section} — ${example.variant}` : example.section;
}

export function figureLabel(example) {
  if (!example.figure) return "—";
  return example.figure.includes("–") ? `Figures ${example.figure}` : `Figure ${example.figure}`;
}

export function exampleUrl(name, query = "") {
  return `/web/example.html?name=${encodeURIComponent(name)}${query ? `&${query}` : ""}`;
}

export function compareUrl(a, b) {
  return `/web/compare.html?a=${encodeURIComponent(a)}&b=${encodeURIComponent(b)}`;
}
