// One page, one movie after another: the harness page's open() leaves nothing of a movie to the
// next (tests/fixtures/movie-after-movie: leave/ leaves all it can, look/ looks for it). The
// conformance programs and every SWF regression test rely on it: they share one page per worker.
//   as2c -header 100:100:24 -main -version 8 -cp tests/fixtures/movie-after-movie/<name> -out <tmp> Main.as
// Skipped, saying why, when as2c isn't built (the full build builds it first).
import { expect } from "@playwright/test";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { expectNoConsoleErrors, openInHarness, test } from "./helpers.js";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
const AS2C = as2cPath();
const FRAME_MS = 1000 / 24;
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

// Runs as2c once; never throws (a failure is told when the movie is played).
function compile(name, version, outDir, classPath) {
  const out = path.join(outDir, `${name}.swf${version}.swf`);
  const args = ["-header", "100:100:24", "-main", "-version", String(version), "-cp", classPath, "-out", out, "Main.as"];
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
  const url = `/movie-after-movie/${name}.swf${version}.swf`;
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

const haveCompiler = fs.existsSync(AS2C);

// A movie that leaves behind all it can (leave/: a global, a variable on _root, a flushed
// SharedObject, an interval, Mouse and Key listeners), and one that looks for it (look/) after it.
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
