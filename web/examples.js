// The examples, as the catalogue (examples.json, at the top of the repository) lists them: the
// book's twelve in its order, then the three exercises the chapter leaves open, answered by this
// project (not the book's code). The pages, the server, build.xml, the model, the tests and
// fla2swf's checks all read that one file; descriptions are ours, the book's prose stays in the book.
//
// An example's fields there:
//   name, className  the movie (swf/<name>.swf, fla_equivalents/<name>.toml) and its class
//                    (as2/<className>.as)
//   part, section    where the chapter has it (part: one of "parts"); variant: which listing, when a
//                    section has several
//   figure           the book's figure ("14-1", "14-7 – 14-9") or null
//   kind             what the overlays can show:
//     "rotate"   – one segment turning toward the mouse from a fixed pivot
//     "drag"     – a chain pulled by its free end; no fixed base, no reach target
//     "reach"    – the chapter's reaching method: tx, ty handed up the chain to a fixed base
//     "cosines"  – two segments solved with the law of cosines from a fixed base (seg1)
//     "two-arms" – two reaching arms of two segments each: seg0 on seg1, seg2 on seg3
//   target           "ball" when the arm reaches for the ball instead of the mouse
//   segLength        what the overlays use for a segment's length when the example has no such variable
//   params           the book's variables the movie reads from FlashVars, with the book's values
//                    (their kinds and bounds: the table in parameters.js)
//   description, explanation   the page's words (explanation: paragraphs, for the exercises)

import catalogue from "../examples.json" with { type: "json" };
import { parametersOf } from "./parameters.js";

export const STAGE = Object.freeze({ width: 550, height: 400, fps: 24 });

// The book's four parts; the exercises' comes last in the catalogue's "parts".
export const BEYOND = catalogue.parts.at(-1);
export const PARTS = catalogue.parts.slice(0, -1);

export const EXAMPLES = catalogue.examples.map((example) => ({
  ...example,
  beyond: example.part === BEYOND,
  params: parametersOf(example.params),
}));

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
