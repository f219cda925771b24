// Test Movie on the server: one example's class, as the reader edited it, compiled the way build.xml's
// `example` macro compiles it (a stage SWF from fla2swf, then as2c with the same flags), in a fresh
// temporary folder that is removed afterwards. Nothing is written into the repository.
//
// The folder, with every name chosen here:
//   <tmp>/stage/<name>.swf, <name>.json   fla2swf fla_equivalents/<name>.toml
//   <tmp>/as2/IkProbe.as                  the probe, copied from as2/
//   <tmp>/<Class>.as                      the reader's text
//   <tmp>/<name>.swf                      as2c -swf stage/<name>.swf -out <name>.swf -main -version 8 -cp as2 <Class>.as
// The class is found through MTASC's implicit current-directory class path, so its messages name it
// as the reader knows it: `Ch14_07.as:27: characters 12-13 : …`.

import { spawn } from "node:child_process";
import { copyFile, mkdir, mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";

export const DEFAULT_TIMEOUT_MS = 10_000;
const PROBE_CLASS = "IkProbe";

// Runs one tool; never rejects. → { code, signal, stdout, stderr, timedOut, error }
function run(file, args, { cwd, deadline }) {
  return new Promise((resolve) => {
    let child;
    try {
      child = spawn(file, args, { cwd, stdio: ["ignore", "pipe", "pipe"] });
    } catch (error) {
      resolve({ code: null, signal: null, stdout: "", stderr: "", timedOut: false, error });
      return;
    }
    const out = [];
    const err = [];
    let timedOut = false;
    let spawnError = null;
    child.stdout.on("data", (chunk) => out.push(chunk));
    child.stderr.on("data", (chunk) => err.push(chunk));
    const timer = setTimeout(() => { timedOut = true; child.kill("SIGKILL"); }, Math.max(0, deadline - Date.now()));
    child.on("error", (error) => { spawnError = error; });
    child.on("close", (code, signal) => {
      clearTimeout(timer);
      resolve({ code, signal, timedOut, error: spawnError,
        stdout: Buffer.concat(out).toString("utf8"), stderr: Buffer.concat(err).toString("utf8") });
    });
  });
}

const linesOf = (text) => text.split(/\r?\n/).filter((line) => line.trim() !== "");

// → { status: "compiled", swf, messages, compileMs }
//   { status: "rejected", messages, compileMs }            as2c refused the class (its messages)
//   { status: "timeout", error, compileMs }                a tool ran past the time limit and was killed
//   { status: "failed", error, compileMs }                 anything else (a tool missing, the stage broken)
export async function compileExample({ example, source, tools, repoRoot, timeoutMs = DEFAULT_TIMEOUT_MS, tempRoot = os.tmpdir() }) {
  const started = performance.now();
  const elapsed = () => Math.round((performance.now() - started) * 10) / 10;
  const deadline = Date.now() + timeoutMs;
  const dir = await mkdtemp(path.join(tempRoot, "ch14-test-movie-"));
  const stageSwf = `stage/${example.name}.swf`;
  const outSwf = `${example.name}.swf`;
  try {
    await mkdir(path.join(dir, "stage"));
    await mkdir(path.join(dir, "as2"));
    await copyFile(path.join(repoRoot, "as2", `${PROBE_CLASS}.as`), path.join(dir, "as2", `${PROBE_CLASS}.as`));
    await writeFile(path.join(dir, `${example.className}.as`), source);

    const stage = await run(tools.fla2swf, [
      path.join(repoRoot, "fla_equivalents", `${example.name}.toml`),
      "-o", stageSwf, "--manifest", `stage/${example.name}.json`,
    ], { cwd: dir, deadline });
    const stageProblem = problemOf("fla2swf", stage, timeoutMs);
    if (stageProblem) return { ...stageProblem, compileMs: elapsed() };
    if (stage.code !== 0) {
      return { status: "failed", error: `fla2swf could not build the stage of ${example.name}:\n${stage.stderr.trim()}`, compileMs: elapsed() };
    }

    const compiled = await run(tools.as2c, [
      "-swf", stageSwf, "-out", outSwf, "-main", "-version", "8", "-cp", "as2", `${example.className}.as`,
    ], { cwd: dir, deadline });
    const compileProblem = problemOf("as2c", compiled, timeoutMs);
    if (compileProblem) return { ...compileProblem, compileMs: elapsed() };
    const messages = linesOf(compiled.stderr + compiled.stdout);
    if (compiled.code !== 0) {
      if (messages.length === 0) messages.push(`as2c stopped with exit code ${compiled.code} and printed nothing`);
      return { status: "rejected", messages, compileMs: elapsed() };
    }
    let swf;
    try {
      swf = await readFile(path.join(dir, outSwf));
    } catch {
      return { status: "failed", error: `as2c exited 0 but wrote no ${outSwf}`, compileMs: elapsed() };
    }
    return { status: "compiled", swf, messages, compileMs: elapsed() };
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
}

function problemOf(tool, result, timeoutMs) {
  if (result.timedOut) {
    return { status: "timeout", error: `${tool} took longer than ${timeoutMs / 1000} s and was stopped` };
  }
  if (result.error) return { status: "failed", error: `${tool} could not be started: ${result.error.message}` };
  if (result.signal) return { status: "failed", error: `${tool} was ended by ${result.signal}` };
  return null;
}

// At most `running` compiles at once; up to `waiting` more wait their turn, any beyond are refused.
export class BusyError extends Error {}

export function createCompileQueue({ running = 2, waiting = 4 } = {}) {
  let active = 0;
  const queue = [];

  function release() {
    const next = queue.shift();
    if (next) next(); else active--;
  }

  async function schedule(task) {
    if (active >= running) {
      if (queue.length >= waiting) throw new BusyError(`${running} compiles are running and ${waiting} waiting`);
      await new Promise((resolve) => queue.push(resolve));
    } else {
      active++;
    }
    try {
      return await task();
    } finally {
      release();
    }
  }

  return { schedule, get active() { return active; }, get waiting() { return queue.length; } };
}
