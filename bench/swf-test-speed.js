// How fast ./ch14 swf-test plays one-frame tests, and what a failed test costs: a folder of
// --tests copies of one conformance test (num_ticks = 1), every --fail-every-th with a wrong
// output.txt, run --runs times through swftest/cli.js with one worker. A benchmark, not a test: it
// prints, from Playwright's JSON report, the median time of a passing test, the gap between two
// passing tests, the tests a second that makes, and the median time from a failed test's end to the
// next test's start (Playwright ends a worker after every failed test and starts another).
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { wholeNumber } from "../server/command-line.js";
import { benchCommandLine } from "./command-line.js";

const ROOT = fileURLToPath(new URL("..", import.meta.url));
const SOURCE = path.join(ROOT, "build/swf-test/conformance/arithmetic.swf8");
const USAGE = "usage: node bench/swf-test-speed.js [--tests N] [--fail-every K] [--runs R]   (WORKERS=1 unless set)";

const { values, usage } = benchCommandLine("bench/swf-test-speed.js", USAGE, {
  tests: { type: "string", default: "60" }, "fail-every": { type: "string", default: "10" }, runs: { type: "string", default: "3" } });
const [tests, failEvery, runs] = ["tests", "fail-every", "runs"].map((name) => {
  const n = wholeNumber(values[name]);
  if (!(n >= 1 && n <= 10_000)) usage(`--${name} must be a whole number from 1 to 10000, not ${JSON.stringify(values[name])}`);
  return n;
});

if (!fs.existsSync(SOURCE)) {
  const built = spawnSync(process.execPath, [path.join(ROOT, "tests/swf-test/build.js")], { stdio: "inherit" });
  if (built.status !== 0) process.exit(1);
}
const work = fs.mkdtempSync(path.join(os.tmpdir(), "ch14-swf-test-speed-"));
const suite = path.join(work, "suite");
for (let i = 1; i <= tests; i++) {
  const dir = path.join(suite, `t${String(i).padStart(4, "0")}`);
  fs.cpSync(SOURCE, dir, { recursive: true });
  if (i % failEvery === 0) fs.writeFileSync(path.join(dir, "output.txt"), "not what it traces\n");
}

const median = (list) => {
  const sorted = [...list].sort((a, b) => a - b);
  return sorted.length ? sorted[sorted.length >> 1] : NaN;
};

function oneRun(run) {
  const report = path.join(work, `report-${run}.json`);
  const started = Date.now();
  spawnSync(process.execPath, [path.join(ROOT, "swftest/cli.js"), "--reporter", "json", suite], {
    cwd: ROOT, stdio: "ignore", env: { ...process.env, WORKERS: process.env.WORKERS ?? "1", PLAYWRIGHT_JSON_OUTPUT_NAME: report },
  });
  const wall = Date.now() - started;
  const results = [];
  const walk = (s) => {
    for (const child of s.suites ?? []) walk(child);
    for (const spec of s.specs ?? []) for (const t of spec.tests) for (const r of t.results) results.push({ start: Date.parse(r.startTime), duration: r.duration, status: r.status, slot: r.parallelIndex });
  };
  walk(JSON.parse(fs.readFileSync(report, "utf8")));
  results.sort((a, b) => a.start - b.start);
  const passing = [];
  const gaps = [];
  const afterFailure = [];
  for (let i = 1; i < results.length; i++) {
    const [before, after] = [results[i - 1], results[i]];
    if (before.slot !== after.slot) continue;
    const gap = after.start - before.start - before.duration;
    if (before.status === "failed") afterFailure.push(gap);
    else if (after.status === "passed") { passing.push(after.duration); gaps.push(gap); }
  }
  return { wall, count: results.length, passing: median(passing), gap: median(gaps), afterFailure: median(afterFailure) };
}

console.log(`swf-test speed: ${tests} one-frame tests, every ${failEvery}th failing, WORKERS=${process.env.WORKERS ?? 1}, ${os.cpus().length} cores, load average ${os.loadavg()[0].toFixed(1)}`);
const measured = [];
for (let run = 1; run <= runs; run++) {
  const m = oneRun(run);
  measured.push(m);
  console.log(`run ${run}: ${m.count} tests in ${(m.wall / 1000).toFixed(1)} s; a passing test ${m.passing} ms + ${m.gap} ms between tests; after a failed test ${m.afterFailure} ms`);
}
const pass = median(measured.map((m) => m.passing));
const gap = median(measured.map((m) => m.gap));
console.log(`median of ${runs} runs: a passing one-frame test ${pass} ms + ${gap} ms between tests = ${(1000 / (pass + gap)).toFixed(1)} tests a second a worker; ` +
  `a failed test's worker restart ${median(measured.map((m) => m.afterFailure))} ms; wall ${(median(measured.map((m) => m.wall)) / 1000).toFixed(1)} s`);
fs.rmSync(work, { recursive: true, force: true });
