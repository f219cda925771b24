// The compiler's conformance suite, played in Ruffle at every SWF version as2c writes.
// For each tests/conformance/<name>/ (Main.as and/or frame code frameN.as, + expected.txt) and
// each version V in 6, 7, 8:
//   as2c -header 100:100:24 -version V -cp tests/conformance/<name> \
//     -out <tmp>/<name>.swfV.swf [-main Main.as] [-timeline N:tests/conformance/<name>/frameN.as ...]
// then play it and compare its trace() lines with the expected lines, line for line.
//
// Expected lines for version V: expected.swfV.txt when the player behaves differently at
// that version (see tests/conformance/README.md), else expected.txt.
// A program as2c must refuse at version V has refused.swfV.txt instead: the exact message
// as2c prints; the test checks exit status 1, that message alone, and that no SWF was written.
//
// Every case is compiled once, for every version, before the first test plays.
// Skipped, saying why, when as2c isn't built (the full build builds it first).
import { expect } from "@playwright/test";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { expectNoConsoleErrors, openInHarness, test } from "./helpers.js";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
const AS2C = as2cPath();
const SUITE = path.join(ROOT, "tests/conformance");
const VERSIONS = [6, 7, 8];
const FRAME_MS = 1000 / 24;
// Most cases trace on frame 1; some wait for onEnterFrame or intervals.
const MAX_FRAMES = 48;
const QUIET_FRAMES = 6;

// as2c where cargo put it: AS2C when set (ant test sets it), else cargo's target directory
// (CARGO_TARGET_DIR and .cargo/config.toml count), else target/.
function as2cPath() {
  if (process.env.AS2C) return process.env.AS2C;
  const metadata = spawnSync("cargo", ["metadata", "--format-version", "1", "--no-deps"], { cwd: ROOT, encoding: "utf8" });
  const targetDir = metadata.status === 0 ? JSON.parse(metadata.stdout).target_directory : path.join(ROOT, "target");
  return path.join(targetDir, "release", "as2c");
}

function listCases() {
  if (!fs.existsSync(SUITE)) return [];
  return fs
    .readdirSync(SUITE, { withFileTypes: true })
    .filter((d) => d.isDirectory() && ["Main.as", "frame1.as"].some((f) => fs.existsSync(path.join(SUITE, d.name, f))))
    .map((d) => d.name)
    .sort();
}

function splitLines(text) {
  const unix = text.replace(/\r\n/g, "\n");
  return unix.endsWith("\n") ? unix.slice(0, -1).split("\n") : unix.split("\n");
}

function readLines(file) {
  return splitLines(fs.readFileSync(file, "utf8"));
}

// The file of a case that holds what version `version` must give, preferring the
// version's own file: `<stem>.swf<version>.txt`, else `<stem>.txt` (when `fallback`).
function caseFile(name, stem, version, { fallback }) {
  const own = path.join(SUITE, name, `${stem}.swf${version}.txt`);
  if (fs.existsSync(own)) return own;
  return fallback ? path.join(SUITE, name, `${stem}.txt`) : null;
}

function expectedLines(name, version) {
  return readLines(caseFile(name, "expected", version, { fallback: true }));
}

function refusalFile(name, version) {
  return caseFile(name, "refused", version, { fallback: false });
}

// What a case compiles: Main.as with -main; frameN.as (frame code) with -timeline N:frameN.as.
function sourceArgs(classPath) {
  const dir = path.join(ROOT, classPath);
  const args = fs.existsSync(path.join(dir, "Main.as")) ? ["-main", "Main.as"] : [];
  for (const file of fs.readdirSync(dir).sort()) {
    const frame = /^frame([1-9][0-9]*)\.as$/.exec(file);
    if (frame) args.push("-timeline", `${frame[1]}:${path.join(classPath, file)}`);
  }
  return args;
}

// Runs as2c once; never throws, so one bad case doesn't stop the others compiling.
function compile(name, version, outDir, classPath = path.join("tests/conformance", name)) {
  const out = path.join(outDir, `${name}.swf${version}.swf`);
  const args = ["-header", "100:100:24", "-version", String(version), "-cp", classPath, "-out", out, ...sourceArgs(classPath)];
  const run = spawnSync(AS2C, args, { cwd: ROOT, encoding: "utf8", timeout: 60_000 });
  return { out, status: run.status, stderr: (run.stderr || "") + (run.error ? run.error.message : ""), wrote: fs.existsSync(out) };
}

// Plays frames until the traces stop coming (or MAX_FRAMES), in the page; the page's event loop
// runs a task between frames.
function collectTraces(page, wanted) {
  return page.evaluate(async ({ wanted, maxFrames, quietFrames, frameMs }) => {
    const { movie, traces } = window.harness;
    const nextTask = () => new Promise((resolve) => {
      const channel = new MessageChannel();
      channel.port1.onmessage = resolve;
      channel.port2.postMessage(null);
    });
    let quiet = 0;
    let count = 0;
    for (let frame = 0; frame < maxFrames && quiet < quietFrames; frame++) {
      movie.stepTime(frameMs + 1e-6);
      await nextTask();
      const now = traces.length;
      quiet = now === count && now >= wanted ? quiet + 1 : 0;
      count = now;
    }
    return traces.slice();
  }, { wanted, maxFrames: MAX_FRAMES, quietFrames: QUIET_FRAMES, frameMs: FRAME_MS });
}

// Plays a compiled SWF as a fresh movie in the worker's one harness page (helpers.js
// openInHarness) and returns its traces once they stop coming.
async function playCompiled(harness, name, version, compiled, wanted, where) {
  if (compiled.status !== 0) throw new Error(`as2c failed on ${where}:\n${compiled.stderr}`);
  const body = fs.readFileSync(compiled.out);
  const url = `/conformance/${name}.swf${version}.swf`;
  const pattern = `**${url}`;
  await harness.page.route(pattern, (route) =>
    route.fulfill({ status: 200, contentType: "application/x-shockwave-flash", body }),
  );
  try {
    await openInHarness(harness, url, { probe: false, width: 100, height: 100 });
    return await collectTraces(harness.page, wanted);
  } finally {
    await harness.page.unroute(pattern);
  }
}

async function playAndCompare(harness, name, version, compiled) {
  const where = `tests/conformance/${name} at -version ${version}`;
  const wanted = expectedLines(name, version);
  const got = await playCompiled(harness, name, version, compiled, wanted.length, where);
  expect(got, `trace output of ${where}`).toEqual(wanted);
  expectNoConsoleErrors(harness.errors);
}

function expectRefused(name, version, compiled, file) {
  const where = `tests/conformance/${name} at -version ${version}`;
  expect(compiled.status, `exit status of as2c on ${where}`).toBe(1);
  expect(splitLines(compiled.stderr), `as2c's message on ${where}`).toEqual(readLines(file));
  expect(compiled.wrote, `as2c wrote no SWF for ${where}`).toBe(false);
}

const cases = listCases();
const haveCompiler = fs.existsSync(AS2C);

// The cases share one page per worker, one movie after another: a movie that leaves behind all it
// can (tests/fixtures/movie-after-movie/leave: a global, a variable on _root, a flushed
// SharedObject, an interval, Mouse and Key listeners) and one that looks for it (look/) after it.
test("one page, one movie after another: the next movie sees nothing of the one before", async ({ harness }, testInfo) => {
  test.skip(!haveCompiler, `${AS2C} is not built (cargo build --release --locked -p as2c)`);
  const fixtures = "tests/fixtures/movie-after-movie";
  const outDir = testInfo.outputDir;
  fs.mkdirSync(outDir, { recursive: true });
  const compiled = (name) => compile(name, 8, outDir, path.join(fixtures, name));
  const move = () => harness.page.evaluate(() => [10, 20, 30].forEach((x) => window.harness.pointer.move(50 + x, 50 + x)));

  const left = await playCompiled(harness, "leave", 8, compiled("leave"), 2, `${fixtures}/leave`);
  await move();
  const leftAfterMoves = await collectTraces(harness.page, 0);
  expect(left[0]).toBe("left");
  expect(left, "the interval ran").toContain("the interval of the movie before");
  expect(leftAfterMoves, "the mouse listener ran").toContain("the mouse listener of the movie before");

  const looked = await playCompiled(harness, "look", 8, compiled("look"), 4, `${fixtures}/look`);
  await move();
  const afterMoves = await collectTraces(harness.page, 4);
  expect(looked, "what the next movie saw").toEqual(["undefined", "undefined", "undefined", "looked"]);
  expect(afterMoves, "what the next movie traced while the pointer moved").toEqual(looked);
  expectNoConsoleErrors(harness.errors);
});

test.describe("conformance suite in Ruffle", () => {
  let outDir;
  const compiled = new Map();
  test.beforeAll(() => {
    if (!haveCompiler) return;
    outDir = fs.mkdtempSync(path.join(os.tmpdir(), "as2c-conformance-"));
    for (const version of VERSIONS) {
      for (const name of cases) compiled.set(`${name}@${version}`, compile(name, version, outDir));
    }
  });
  test.afterAll(() => {
    if (outDir) fs.rmSync(outDir, { recursive: true, force: true });
  });

  if (cases.length === 0) {
    test("tests/conformance", () => test.skip(true, "tests/conformance/ has no cases yet"));
  }
  for (const version of VERSIONS) {
    for (const name of cases) {
      const refusal = refusalFile(name, version);
      const title = refusal ? `${name} (SWF ${version}, refused)` : `${name} (SWF ${version})`;
      test(title, async ({ harness }) => {
        test.skip(!haveCompiler, `${AS2C} is not built (cargo build --release --locked -p as2c)`);
        const result = compiled.get(`${name}@${version}`);
        if (refusal) expectRefused(name, version, result, refusal);
        else await playAndCompare(harness, name, version, result);
      });
    }
  }
});
