// The overnight run ("I actually left it running overnight, and the next
// morning, the arm was still happily playing with its toy!"): ch14_08,
// basketball and two_arms_play_catch for many frames, in the model and in
// Ruffle (stepped with the manual clock, no waiting for real time), checking
// every frame. A benchmark, not a test: it prints figures, and exits non-zero
// when a check failed. `node bench/soak.js --help` gives its options; `./ch14 soak` passes them on.
//
// Every frame: no NaN or Infinity anywhere in the reading (and in the model's
// own variables); every segment's length, pivot to pivot, kept within a twip
// per axis; the ball's centre on the stage, and a flying ball within the walls
// (its radius from each); the arm still playing: the longest run of frames
// without a hit (ch14_08), a catch and a basket (basketball), a pass
// (two_arms_play_catch) must stay within DROUGHT_LIMIT. In Ruffle every frame
// is also held against the model stepped from the previous frame (as the
// browser tests do), and the exercises' own invariants (model/exercise-checks.js).
import { performance } from "node:perf_hooks";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { EXAMPLES, step } from "../model/ik-model.js";
import { LENGTH_TOLERANCE, trackerFor } from "../model/exercise-checks.js";
import { FrameChecker } from "../model/frame-check.js";
import { readCommandLine, wholeNumber } from "../server/command-line.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const MOVIES = ["ch14_08", "basketball", "two_arms_play_catch"];
const STAGE = { width: 550, height: 400 };
const BALL_RADIUS = 20;
// The stated limits: how many frames a movie may go without its event. ch14_08's
// kicks are random, and a ball that comes to rest where the arm just misses it
// can roll a long while before a bounce brings it back (4021 frames, the
// longest in a million model frames); the exercises catch and throw on a
// rhythm of a few dozen frames. The longest seen is printed (see README.md).
const DROUGHT_LIMIT = { hit: 10000, catch: 1000, basket: 1000, pass: 1000 };
const BATCH = 500;
const PROGRESS_EVERY = 10000;
const LOAD_ATTEMPTS = 4;
const PLAYER = { width: 55, height: 40 };

const USAGE = "usage: node bench/soak.js [--model-frames 1000000] [--ruffle-frames 100000] [--only NAME] [--swf-dir swf]\n" +
  `  NAME: one of ${MOVIES.join(", ")}; ./ch14 soak passes these on`;
let args;
try {
  ({ values: args } = readCommandLine(process.argv.slice(2), {
    "model-frames": { type: "string", default: "1000000" },
    "ruffle-frames": { type: "string", default: "100000" },
    only: { type: "string" },
    "swf-dir": { type: "string", default: "swf" },
    help: { type: "boolean", short: "h" },
  }));
} catch (error) {
  console.error(`soak: ${error.message}\n${USAGE}`);
  process.exit(2);
}
if (args.help) {
  console.log(USAGE);
  process.exit(0);
}
const modelFrames = wholeNumber(args["model-frames"]);
const ruffleFrames = wholeNumber(args["ruffle-frames"]);
const movies = args.only ? [args.only] : MOVIES;
for (const name of movies) {
  if (!MOVIES.includes(name)) {
    console.error(`soak: --only takes one of ${MOVIES.join(", ")}, not "${name}"`);
    process.exit(2);
  }
}
for (const [flag, n] of [["--model-frames", modelFrames], ["--ruffle-frames", ruffleFrames]]) {
  if (!(n >= 0)) {
    console.error(`soak: ${flag} takes a whole number of frames, not "${args[flag.slice(2)]}"`);
    process.exit(2);
  }
}

// The movie's first frame as the stage file puts it (build/stage/<name>.json).
function stageState(name) {
  const file = path.join(ROOT, "build", "stage", `${name}.json`);
  if (!fs.existsSync(file)) throw new Error(`${file} is missing: run ./ch14 build first`);
  const instances = JSON.parse(fs.readFileSync(file, "utf8")).instances;
  const segments = instances
    .filter((i) => /^seg\d+$/.test(i.name))
    .sort((a, b) => Number(a.name.slice(3)) - Number(b.name.slice(3)))
    .map((i) => ({ x: i.x, y: i.y, rotation: i.rotation }));
  const ball = instances.find((i) => i.name === "ball");
  const p = EXAMPLES[name].params;
  return { segments, ball: { x: ball.x, y: ball.y, vx: p.vx, vy: p.vy } };
}

// A fixed-seed generator standing in for ch14_08's Math.random in the model.
function seededKick(seed = 8) {
  let state = seed >>> 0;
  return (vx) => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return vx + (state / 2 ** 32) * 2 - 1;
  };
}

// The arms' pivots: arm k is seg(2k) on seg(2k+1) for the exercises, the chain seg0..seg(n-1) for ch14_08.
function pivotPairs(name, count) {
  if (name === "two_arms_play_catch") return [[0, 1], [2, 3]];
  return Array.from({ length: count - 1 }, (_, i) => [i, i + 1]);
}

// The per-frame checks both runs share. Returns a function(observed, events, memory) → problems.
function frameChecks(name) {
  const segLength = EXAMPLES[name].params.segLength;
  return (observed, memory) => {
    const problems = [];
    const numbers = [
      ...observed.segments.flatMap((s) => [s.x, s.y, s.rotation]),
      observed.ball.x, observed.ball.y, observed.ball.vx, observed.ball.vy,
      ...Object.values(memory ?? {}).filter((v) => typeof v === "number"),
    ];
    if (!numbers.every(Number.isFinite)) problems.push(`a value is not finite: ${JSON.stringify(observed)} ${JSON.stringify(memory ?? {})}`);
    for (const [a, b] of pivotPairs(name, observed.segments.length)) {
      const sa = observed.segments[a];
      const sb = observed.segments[b];
      const length = Math.hypot(sa.x - sb.x, sa.y - sb.y);
      if (!(Math.abs(length - segLength) <= LENGTH_TOLERANCE)) problems.push(`seg${b} to seg${a}: length ${length}, not ${segLength}`);
    }
    const { ball } = observed;
    if (!(ball.x >= 0 && ball.x <= STAGE.width && ball.y >= 0 && ball.y <= STAGE.height)) problems.push(`ball off the stage at ${ball.x},${ball.y}`);
    const flying = ball.vx !== 0 || ball.vy !== 0;
    const inWalls = ball.x >= BALL_RADIUS && ball.x <= STAGE.width - BALL_RADIUS && ball.y >= BALL_RADIUS && ball.y <= STAGE.height - BALL_RADIUS;
    if (flying && !inWalls) problems.push(`flying ball outside the walls at ${ball.x},${ball.y}`);
    return problems;
  };
}

// Counts events and the longest run of frames without each.
class Droughts {
  constructor(kinds) {
    this.kinds = kinds;
    this.count = Object.fromEntries(kinds.map((k) => [k, 0]));
    this.last = Object.fromEntries(kinds.map((k) => [k, 0]));
    this.longest = Object.fromEntries(kinds.map((k) => [k, 0]));
  }
  frame(frame, happened) {
    for (const kind of this.kinds) {
      if (happened[kind]) {
        this.count[kind]++;
        this.longest[kind] = Math.max(this.longest[kind], frame - this.last[kind]);
        this.last[kind] = frame;
      }
    }
  }
  finish(frames) {
    for (const kind of this.kinds) this.longest[kind] = Math.max(this.longest[kind], frames - this.last[kind]);
    return this;
  }
  summary() {
    return this.kinds.map((k) => `${this.count[k]} ${k}${/(s|ch)$/.test(k) ? "es" : "s"}`).join(", ") +
      `; longest drought ${this.kinds.map((k) => `${this.longest[k]} frames without a ${k}`).join(", ")}`;
  }
  problems() {
    return this.kinds.filter((k) => this.longest[k] > DROUGHT_LIMIT[k])
      .map((k) => `${this.longest[k]} frames without a ${k} (the limit is ${DROUGHT_LIMIT[k]})`);
  }
}

const EVENT_KINDS = { ch14_08: ["hit"], basketball: ["catch", "basket"], two_arms_play_catch: ["pass"] };

function modelEvents(name, events) {
  if (name === "ch14_08") return { hit: events.hit };
  if (name === "basketball") return { catch: events.caught, basket: events.basket };
  return { pass: events.pass };
}

function report(label, name, frames, seconds, droughts, problems, extra = "") {
  const fps = Math.round(frames / seconds);
  console.log(`${label} ${name}: ${frames} frames in ${seconds.toFixed(1)} s (${fps} frames/s); ${droughts.summary()}${extra}; ${problems.count} problems`);
  for (const line of problems.first) console.log(`  ${line}`);
}

function problemLog() {
  return {
    count: 0,
    first: [],
    add(frame, list) {
      for (const p of list) {
        this.count++;
        if (this.first.length < 10) this.first.push(`frame ${frame}: ${p}`);
      }
    },
  };
}

function soakModel(name) {
  const check = frameChecks(name);
  const droughts = new Droughts(EVENT_KINDS[name]);
  const problems = problemLog();
  const kick = seededKick();
  let state = stageState(name);
  const started = performance.now();
  for (let frame = 1; frame <= modelFrames; frame++) {
    state = step(name, state, { x: 0, y: 0 }, { kick });
    problems.add(frame, check(state, state.memory));
    droughts.frame(frame, modelEvents(name, state.events));
  }
  const seconds = (performance.now() - started) / 1000;
  droughts.finish(modelFrames);
  problems.add(modelFrames, droughts.problems());
  report("model ", name, modelFrames, seconds, droughts, problems);
  return problems.count;
}

async function soakRuffle(browser, baseUrl, name) {
  const page = await browser.newPage({ viewport: { width: 700, height: 560 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error" && !/favicon/.test(m.text())) errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(e.message));
  // A small player: the movie runs the same (its Stage is 550 x 400 whatever the
  // player's size, and these movies ignore the mouse), and Ruffle draws less.
  // On a busy machine Ruffle may miss the player's start-up time limit: try again.
  for (let attempt = 1; ; attempt++) {
    await page.goto(`${baseUrl}web/test-harness.html?swf=${encodeURIComponent(`/swf/${name}.swf`)}&w=${PLAYER.width}&h=${PLAYER.height}`);
    const ready = await page.evaluate(() => window.harness.ready);
    if (ready.ok) break;
    if (attempt === LOAD_ATTEMPTS) throw new Error(`${name}: ${ready.error} (${LOAD_ATTEMPTS} attempts)`);
    console.log(`ruffle ${name}: ${ready.error}; trying again`);
  }
  errors.length = 0;
  let previous = await page.evaluate(() => window.harness.movie.readProbe());
  const params = EXAMPLES[name].params;
  const check = frameChecks(name);
  const checker = new FrameChecker(name, params);
  const tracker = trackerFor(name, params);
  tracker?.frame(previous, { x: previous.mouseX, y: previous.mouseY });
  const droughts = new Droughts(EVENT_KINDS[name]);
  const problems = problemLog();
  const started = performance.now();
  for (let done = 0; done < ruffleFrames; ) {
    const count = Math.min(BATCH, ruffleFrames - done);
    const batch = await page.evaluate((n) => {
      const out = [];
      for (let i = 0; i < n; i++) out.push(window.harness.movie.stepFrame());
      return out;
    }, count);
    for (const observed of batch) {
      const mouse = { x: observed.mouseX, y: observed.mouseY };
      const expected = checker.checkFrame(previous, observed, mouse, "soak");
      problems.add(observed.frame, check(observed, expected.memory));
      if (tracker) problems.add(observed.frame, tracker.frame(observed, mouse, expected));
      droughts.frame(observed.frame, modelEvents(name, expected.events));
      previous = expected.memory ? { ...observed, memory: expected.memory } : observed;
    }
    done += count;
    if (done % PROGRESS_EVERY === 0 && done < ruffleFrames) {
      const seconds = (performance.now() - started) / 1000;
      console.log(`ruffle ${name}: ${done} frames so far, ${Math.round(done / seconds)} frames/s, ${problems.count + checker.failureCount} problems`);
    }
  }
  const seconds = (performance.now() - started) / 1000;
  droughts.finish(ruffleFrames);
  problems.add(ruffleFrames, droughts.problems());
  problems.add(ruffleFrames, checker.failures);
  problems.count += Math.max(0, checker.failureCount - checker.failures.length);
  problems.add(ruffleFrames, errors.map((e) => `console: ${e}`));
  const s = checker.stats;
  const seen = tracker ? `; seen in the movie: ${Object.entries(tracker.counts).map(([k, v]) => `${v} ${k}`).join(", ")}` : "";
  report("ruffle", name, ruffleFrames, seconds, droughts, problems,
    `; against the model: ${s.segmentValues} segment values, ${checker.failureCount} differences${seen}`);
  await page.close();
  return problems.count;
}

async function main() {
  let failures = 0;
  if (modelFrames > 0) for (const name of movies) failures += soakModel(name);
  if (ruffleFrames > 0) {
    const { chromium } = await import("@playwright/test");
    const { startServer } = await import("../server/server.js");
    const server = await startServer({ port: 0, swfDir: path.resolve(ROOT, args["swf-dir"]) });
    const executablePath = fs.existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined;
    const browser = await chromium.launch({ executablePath, args: ["--no-sandbox", "--disable-gpu", "--no-first-run"] });
    try {
      for (const name of movies) failures += await soakRuffle(browser, server.url, name);
    } finally {
      await browser.close();
      await server.close();
    }
  }
  console.log(failures === 0 ? "soak: every frame passed its checks" : `soak: ${failures} problems`);
  process.exit(failures === 0 ? 0 : 1);
}

main().catch((error) => {
  console.error(`soak: ${error.message}`);
  process.exit(1);
});
