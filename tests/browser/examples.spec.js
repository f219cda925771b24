// Every example, every frame, every segment against model/ik-model.js.
// The SWFs come from SWF_DIR (default swf/), served at /swf/.
import { expect } from "@playwright/test";
import { EXAMPLES, cosinesGeometry } from "../../model/ik-model.js";
import { FrameChecker } from "../../model/frame-check.js";
import { runPath } from "./run-path.js";
import { PLAYER_ORIGIN, expectNoConsoleErrors, openInHarness, test } from "./helpers.js";
import { standardPath, STAGE } from "./paths.js";
import { exportedNames, swfPath } from "./swf-info.js";
import { LENGTH_TOLERANCE, trackerFor } from "../../model/exercise-checks.js";
import fs from "node:fs";
import catalogue from "../../examples.json" with { type: "json" };
import { blobUrlIn, frame1Swf } from "./frame1-swf.js";

// The stage builder's manifest (build/stage/<name>.json), when it was built:
// the instances as placed on stage before any code runs.
function stageInstances(name) {
  const file = `build/stage/${name}.json`;
  if (!fs.existsSync(file)) return null;
  return JSON.parse(fs.readFileSync(file, "utf8")).instances;
}

// Before the first frame's enterFrame, the movie shows the stage as built.
function expectStageAsBuilt(name, first) {
  const instances = stageInstances(name);
  if (!instances) return;
  for (const instance of instances) {
    const match = /^seg(\d+)$/.exec(instance.name);
    if (!match) continue;
    const seg = first.segments[Number(match[1])];
    expect(seg, `${name}: ${instance.name} from the stage manifest`).toEqual({
      x: instance.x,
      y: instance.y,
      rotation: instance.rotation,
    });
  }
}

// Geometry checks of the law-of-cosines arm, beside the model comparison.
// Positions are whole twips (up to 0.05 px off the exact value per axis), so
// lengths and the tip may be off by up to about 0.05 * sqrt(2) per segment.
const GEOMETRY_TOLERANCE = 0.15;
const FRAMES_FOR_THE_BALL = 720;
// The ball games must show what they are within those frames.
const BASKETS_AT_LEAST = 3;
const PASSES_AT_LEAST = 8;
const BALL_MOTIONS = ["ball", "basketball", "catch"];

// A player of 275 x 200: each page pixel is two stage pixels, exactly.
const HALF_SIZE = 0.5;

// What the tests run: each example with the book's values, as the class builds it and as its Frame 1
// (the book's listing as printed, compiled as frame code), and some with FlashVars that IkProbe
// turns into the example's variables.
const RUNS = [
  ...Object.keys(EXAMPLES).map((name) => ({ name })),
  ...Object.keys(EXAMPLES).map((name) => ({ name, frame1: true })),
  { name: "ch14_02", flashvars: { segLength: 80 } },
  { name: "ch14_05", flashvars: { numSegments: 20 } },
  { name: "ch14_07", flashvars: { numSegments: 5 } },
  { name: "reach_with_reach_function", flashvars: { numSegments: 3 } },
  { name: "ch14_08", flashvars: { vx: -3, vy: -4, grav: 0.3, bounce: -0.7 } },
  { name: "bend_either_way", flashvars: { segLength: 70 } },
  { name: "basketball", flashvars: { grav: 0.4, throwSpeed: 6, hoopX: 400, hoopY: 120, segLength: 65 } },
  { name: "two_arms_play_catch", flashvars: { grav: 0.6, throwSpeed: 6, segLength: 55 } },
  // The movie shown smaller than its stage, as a phone's page shows it: the player at half size.
  ...["ch14_07", "ch14_09"].map((name) => ({ name, scale: HALF_SIZE })),
];

function paramsOf(example, flashvars = {}) {
  const params = { ...example.params };
  for (const [key, value] of Object.entries(flashvars)) params[key] = Number(value);
  if (flashvars.numSegments !== undefined) params.segments = Number(flashvars.numSegments);
  return params;
}

function segmentsUsed(params) {
  return params.numSegments ?? params.segments;
}

// Where the mouse path is centred and how far it reaches.
function pathFrame(example, params, first) {
  const n = segmentsUsed(params);
  const length = params.segLength ?? 120;
  if (example.motion === "reach" || example.motion === "cosines" || BALL_MOTIONS.includes(example.motion)) {
    const base = first.segments[n - 1];
    return { base: { x: base.x, y: base.y }, reach: length * n };
  }
  return { base: { x: STAGE.width / 2, y: STAGE.height / 2 }, reach: Math.min(length * n, 150) };
}

function runTitle({ name, flashvars, scale, frame1 }) {
  if (frame1) return `${name} through Frame 1`;
  const size = scale ? ` at ${STAGE.width * scale} x ${STAGE.height * scale}` : "";
  return (flashvars ? `${name} with ${new URLSearchParams(flashvars)}` : name) + size;
}

// A scaled run's path, moved onto the points the player shows on whole page pixels (at 1/2, even
// stage pixels), where the movie reads the stage point itself. Between them Ruffle reads the pointer
// through its own rounding of the scaled position (measured: neither the twip truncation of 1:1
// nor a plain division), which the model does not claim to know.
function onPagePixels(path, scale) {
  const snap = (value) => Math.round(value * scale) / scale;
  return path.map((point) => ({ ...point, x: snap(point.x), y: snap(point.y) }));
}

// The base of a reaching arm stays where the stage put it.
function baseStaysPut(checker, first, n) {
  const base = first.segments[n - 1];
  return (observed, mouse, context) => {
    const now = observed.segments[n - 1];
    if (now.x !== base.x || now.y !== base.y) {
      checker.fail(observed.frame, `seg${n - 1} (the base) position`, `${base.x},${base.y}`, `${now.x},${now.y}`, context);
    }
  };
}

// A dragged chain's seg0 hangs with its far pivot on the mouse.
function seg0OnTheMouse(checker, segLength) {
  return (observed, mouse, context) => {
    const seg0 = observed.segments[0];
    const angle = (seg0.rotation * Math.PI) / 180;
    const endX = seg0.x + Math.cos(angle) * segLength;
    const endY = seg0.y + Math.sin(angle) * segLength;
    const off = Math.hypot(endX - mouse.x, endY - mouse.y);
    if (off > GEOMETRY_TOLERANCE) checker.fail(observed.frame, "seg0's end to the mouse (px)", `<= ${GEOMETRY_TOLERANCE}`, off, context);
  };
}

function lawOfCosinesHolds(checker, example, segLength, first) {
  const base = first.segments[1];
  return (observed, mouse, context) => {
    const frame = observed.frame;
    const g = cosinesGeometry(observed, mouse, segLength);
    if (g.dist === 0) return; // the mouse on the base: no triangle, nothing moves
    if (Math.abs(g.upperLength - segLength) > GEOMETRY_TOLERANCE) {
      checker.fail(frame, "seg1 length (seg1 to seg0)", segLength, g.upperLength, context);
    }
    if (observed.segments[1].x !== base.x || observed.segments[1].y !== base.y) {
      checker.fail(frame, "seg1 (the base) position", `${base.x},${base.y}`, `${observed.segments[1].x},${observed.segments[1].y}`, context);
    }
    if (g.tipError > GEOMETRY_TOLERANCE) {
      const where = g.reachable ? "on the mouse" : "on the line to the mouse, 2 segments out";
      checker.fail(frame, `tip ${where} (px off)`, `<= ${GEOMETRY_TOLERANCE}`, g.tipError, context);
    }
    // The bend only shows where the arm is clearly bent (bend_either_way's
    // choice is checked by its tracker, model/exercise-checks.js).
    if (example.bend !== "either" && g.dist < 2 * segLength - 1 && Math.abs(g.elbowSide) > 1) {
      const side = Math.sign(g.elbowSide);
      if (side !== example.bend) {
        const name = (s) => (s > 0 ? "clockwise of base→mouse" : "counter-clockwise of base→mouse");
        checker.fail(frame, "elbow side", name(example.bend), name(side), context);
      }
    }
  };
}

// The exercises' arms keep their segments' lengths (pivot to pivot, within a
// twip per axis) and their bases where the stage put them.
function armsHold(checker, params, first) {
  const arms = first.segments.length / 2;
  const bases = Array.from({ length: arms }, (_, arm) => 2 * arm + 1);
  return (observed, mouse, context) => {
    for (const b of bases) {
      const base = observed.segments[b];
      const seg = observed.segments[b - 1];
      if (base.x !== first.segments[b].x || base.y !== first.segments[b].y) {
        checker.fail(observed.frame, `seg${b} (a base) position`, `${first.segments[b].x},${first.segments[b].y}`, `${base.x},${base.y}`, context);
      }
      const length = Math.hypot(seg.x - base.x, seg.y - base.y);
      if (!(Math.abs(length - params.segLength) <= LENGTH_TOLERANCE)) {
        checker.fail(observed.frame, `seg${b} length (seg${b} to seg${b - 1})`, `${params.segLength} ± ${LENGTH_TOLERANCE}`, length, context);
      }
    }
  };
}

// The exercise's own invariants (model/exercise-checks.js), frame by frame.
function exerciseHolds(checker, tracker) {
  return (observed, mouse, context, expected) => {
    for (const problem of tracker.frame(observed, mouse, expected)) checker.fail(observed.frame, "invariant", "none", problem, context);
  };
}

function extraChecksFor(example, checker, params, first, tracker) {
  const n = segmentsUsed(params);
  const all = (...checks) => (...args) => checks.forEach((check) => check(...args));
  if (example.motion === "reach") return baseStaysPut(checker, first, n);
  if (example.motion === "drag") return seg0OnTheMouse(checker, params.segLength);
  if (example.motion === "cosines" && tracker) {
    return all(lawOfCosinesHolds(checker, example, params.segLength, first), exerciseHolds(checker, tracker));
  }
  if (example.motion === "cosines") return lawOfCosinesHolds(checker, example, params.segLength, first);
  if (example.motion === "ball") return baseStaysPut(checker, first, n);
  if (example.motion === "basketball" || example.motion === "catch") {
    return all(armsHold(checker, params, first), exerciseHolds(checker, tracker));
  }
  return () => {};
}

// Around the base within reach, both ways round, and through the space below
// it: the arm must flip to keep its elbow up, and keep its bend below.
function bothBendsPath(base, reach) {
  const around = (from, to, frames, part) => Array.from({ length: frames }, (_, i) => {
    const angle = from + ((to - from) * (i + 1)) / frames;
    return { x: base.x + reach * 0.6 * Math.cos(angle), y: base.y + reach * 0.6 * Math.sin(angle), part };
  });
  return [
    ...around(0, -2 * Math.PI, 48, "around the base above it, counter-clockwise on screen"),
    ...around(0, 2 * Math.PI, 48, "around the base, clockwise on screen"),
    ...around(Math.PI / 2, Math.PI / 2 + 0.6, 8, "below the base"),
    ...around(Math.PI / 2 + 0.6, Math.PI / 2 - 0.6, 16, "below the base, across"),
  ];
}

function pathFor(example, params, first) {
  const { base, reach } = pathFrame(example, params, first);
  const path = standardPath(base, reach);
  if (example.name === "bend_either_way") return [...path, ...bothBendsPath(base, reach)];
  if (!BALL_MOTIONS.includes(example.motion)) return path;
  // The ball movies ignore the mouse; it gets moved anyway, for long enough
  // that the arm hits the ball (ch14_08), scores, or passes.
  const long = [];
  while (long.length < FRAMES_FOR_THE_BALL) long.push(...path);
  return long.slice(0, FRAMES_FOR_THE_BALL);
}

// The ball games' counters on stage (Basketball's score, TwoArmsPlayCatch's passes): a text field
// of the movie's own, which the probe does not read. After the run it must show the model's count.
// It is read as pixels: the field as the movie draws it then, against the same movie opened afresh
// with the model's count as a FlashVar of that name, which the class's init() shows in the same
// field (a FlashVar on _root stands in front of the class's own "= 0").
const COUNTERS = { basketball: "score", two_arms_play_catch: "passes" };
const BALL_RADIUS = 20;
const MORE_FRAMES_FOR_THE_COUNTER = 96;

// Where the class puts the counter's field: createTextField("<counter>Field", depth, x, y, w, h).
function counterField(name, counter) {
  const { className } = catalogue.examples.find((example) => example.name === name);
  const source = fs.readFileSync(`as2/${className}.as`, "utf8");
  const call = new RegExp(`createTextField\\("${counter}Field", [^,]+, (\\d+), (\\d+), (\\d+), (\\d+)\\)`).exec(source);
  if (!call) throw new Error(`as2/${className}.as creates no ${counter}Field with createTextField`);
  const [x, y, width, height] = call.slice(1).map(Number);
  return { x, y, width, height };
}

const ballOver = (field, ball) =>
  ball.x + BALL_RADIUS > field.x && ball.x - BALL_RADIUS < field.x + field.width &&
  ball.y + BALL_RADIUS > field.y && ball.y - BALL_RADIUS < field.y + field.height;

const pixelsOf = (page, field) =>
  page.screenshot({ clip: { x: PLAYER_ORIGIN.x + field.x, y: PLAYER_ORIGIN.y + field.y, width: field.width, height: field.height } });

// The field's pixels now, once the ball is off it (further frames held against the model too),
// and those of a fresh movie with the model's count; both images go with a failure.
// atStart: the field's pixels before the first frame, showing 0.
async function expectCounterOnStage(harness, run, checker, last, extraChecks, atStart, testInfo) {
  const counter = COUNTERS[run.name];
  const field = counterField(run.name, counter);
  const still = { x: last.mouseX, y: last.mouseY, part: `still, the ball clear of the ${counter} field` };
  for (let more = 0; ballOver(field, last.ball) && more < MORE_FRAMES_FOR_THE_COUNTER; more++) {
    last = await runPath(harness.page, checker, last, [still], extraChecks);
  }
  expect(ballOver(field, last.ball), `${runTitle(run)}: the ball is still over the ${counter} field at frame ${last.frame}`).toBe(false);
  const count = last.memory[counter];
  const shown = await pixelsOf(harness.page, field);
  await openInHarness(harness, `/swf/${run.name}.swf`, { flashvars: { ...run.flashvars, [counter]: count } });
  const wanted = await pixelsOf(harness.page, field);
  await testInfo.attach(`${counter} on stage at frame ${last.frame}`, { body: shown, contentType: "image/png" });
  await testInfo.attach(`${counter}: ${count}, as the movie shows it`, { body: wanted, contentType: "image/png" });
  expect(count, `${runTitle(run)}: the model's ${counter}`).toBeGreaterThan(0);
  expect(wanted.equals(atStart), `${runTitle(run)}: ${counter} ${count} looks like ${counter} 0: pixels that cannot tell counts apart`).toBe(false);
  expect(shown.equals(wanted), `${runTitle(run)}: the ${counter} field at frame ${last.frame} does not show the model's ` +
    `${counter}: ${count} (the images attached: the field, and the movie opened with ${counter}=${count})`).toBe(true);
}

test.describe("every segment, every frame, against the model", () => {
  for (const run of RUNS) {
    test(runTitle(run), async ({ harness }, testInfo) => {
      const example = EXAMPLES[run.name];
      const params = paramsOf(example, run.flashvars);
      // IkProbe attaches missing segments from the library symbol "segment";
      // a stage that doesn't export it can't grow (ch14_05 attaches its own).
      const probeMustAttach = run.flashvars?.numSegments !== undefined && run.name !== "ch14_05";
      test.skip(
        probeMustAttach && !exportedNames(swfPath(run.name)).includes("segment"),
        `${run.name}'s stage exports no "segment" symbol, so IkProbe can't attach segments: ` +
          `fla_equivalents/${run.name}.toml needs linkage = "segment" on its segment symbol`,
      );
      const scale = run.scale ?? 1;
      let url = `/swf/${run.name}.swf`;
      if (run.frame1) {
        const movie = await frame1Swf(run.name);
        test.skip(Boolean(movie.skip), movie.skip);
        url = await blobUrlIn(harness.page, movie.swf);
      }
      const first = await openInHarness(harness, url,
        { flashvars: run.flashvars, width: STAGE.width * scale, height: STAGE.height * scale });
      const counterAtStart = COUNTERS[run.name] && await pixelsOf(harness.page, counterField(run.name, COUNTERS[run.name]));

      expect(first.frame, `${run.name}: the first reading comes before any enterFrame`).toBe(0);
      expectStageAsBuilt(run.name, first);
      const wanted = params.segments;
      expect(first.segments.length, `${run.name}: segments on stage after frame 1`).toBe(wanted);
      expect(first.ball === null, `${run.name}: ball present`).toBe(!BALL_MOTIONS.includes(example.motion));
      if (run.flashvars?.vx !== undefined) {
        expect(first.ball.vx, "vx from FlashVars, as a Number").toBeCloseTo(Number(run.flashvars.vx), 0);
      }

      const checker = new FrameChecker(run.name, params);
      const path = run.scale ? onPagePixels(pathFor(example, params, first), scale) : pathFor(example, params, first);
      const tracker = trackerFor(run.name, params);
      tracker?.frame(first, { x: first.mouseX, y: first.mouseY });
      const extraChecks = extraChecksFor(example, checker, params, first, tracker);
      const last = await runPath(harness.page, checker, first, path, extraChecks, { scale });
      if (COUNTERS[run.name]) await expectCounterOnStage(harness, run, checker, last, extraChecks, counterAtStart, testInfo);

      const s = checker.stats;
      const summary =
        `${runTitle(run)}: ${s.frames} frames x ${first.segments.length} segments, ` +
        `${s.segmentValues} segment values, ${s.exactRotations}/${s.segmentValues / 3} rotations bit-exact, ` +
        `largest rotation difference ${s.maxRotationDifference}, ${s.ambiguousTwips} twip-boundary cases (${s.twipsOtherThanTruncation} not the plain truncation)` +
        (example.motion === "ball" ? `, ${s.hits} hits` : "") +
        (tracker ? `, ${Object.entries(tracker.counts).map(([k, v]) => `${v} ${k}`).join(", ")}` : "");
      testInfo.annotations.push({ type: "checked", description: summary });
      console.log(summary);
      expect(checker.failureCount, checker.report()).toBe(0);
      if (example.motion === "ball") {
        expect(s.hits, `${run.name}: the arm never hit the ball in ${s.frames} frames`).toBeGreaterThan(0);
      }
      const c = tracker?.counts;
      if (example.bend === "either") {
        expect(c.bookBend, `${runTitle(run)}: frames with ch14_09's bend`).toBeGreaterThan(0);
        expect(c.otherBend, `${runTitle(run)}: frames with the other bend`).toBeGreaterThan(0);
        expect(c.flips, `${runTitle(run)}: flips of the bend`).toBeGreaterThan(0);
      }
      if (example.motion === "basketball") {
        expect(c.baskets, `${runTitle(run)}: baskets in ${s.frames} frames`).toBeGreaterThanOrEqual(BASKETS_AT_LEAST);
        expect(c.modelBaskets, `${runTitle(run)}: the model's baskets`).toBe(c.baskets);
        expect(c.throws, `${runTitle(run)}: throws`).toBeGreaterThanOrEqual(c.baskets);
      }
      if (example.motion === "catch") {
        expect(c.passes, `${runTitle(run)}: passes in ${s.frames} frames`).toBeGreaterThanOrEqual(PASSES_AT_LEAST);
        expect(c.drops, `${runTitle(run)}: catches by the arm the ball was not thrown to`).toBe(0);
      }
      expectNoConsoleErrors(harness.errors);
    });
  }
});
