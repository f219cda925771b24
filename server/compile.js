// Test Movie on the server: the reader's code compiled the way build.xml's `example` macro compiles
// a class (a stage SWF from fla2swf, then as2c with the same flags), in a fresh temporary folder
// that is removed afterwards. Nothing is written into the repository.
//
// The folder, with every name chosen here:
//   <tmp>/stage/<name>.swf                the stage, built by fla2swf once per stage file's text
//                                         and fla2swf binary, and kept in memory from then on
//   <tmp>/as2/IkProbe.as                  the probe, as as2/ has it
//   <tmp>/<Class>.as                      a class: the reader's text
//     as2c -swf stage/<name>.swf -out <name>.swf -main -version 8 -cp as2 <Class>.as
//   <tmp>/IkTimeline.as, <tmp>/frame1.as  frame code: the probe's entry, and the reader's text
//     as2c -swf stage/<name>.swf -out <name>.swf -version 8 -cp as2 -main IkTimeline.as -timeline frame1.as
// The reader's file is found through MTASC's implicit current-directory class path, so its messages
// name it as the reader knows it: `Ch14_07.as:27: characters 12-13 : …`, `frame1.as:3: …`.

import { spawn } from "node:child_process";
import { createHash } from "node:crypto";
import { mkdir, mkdtemp, readFile, rm, stat, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { FRAME_FILE } from "../web/frame-code.js";

export const DEFAULT_TIMEOUT_MS = 10_000;
const PROBE_CLASS = "IkProbe";
const TIMELINE_ENTRY = "IkTimeline";
// Stages kept in memory: the fifteen examples' and the New movie's few, with room to spare.
const STAGES_KEPT = 64;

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

class ToolProblem extends Error {
  constructor(status, error) {
    super(error);
    this.status = status;
  }
}

function problemOf(tool, result, timeoutMs) {
  if (result.timedOut) return new ToolProblem("timeout", `${tool} took longer than ${timeoutMs / 1000} s and was stopped`);
  if (result.error) return new ToolProblem("failed", `${tool} could not be started: ${result.error.message}`);
  if (result.signal) return new ToolProblem("failed", `${tool} was ended by ${result.signal}`);
  return null;
}

// A file's text, read again only when its size or time changed (the probe, the stage files).
function createFileReader() {
  const known = new Map(); // file → { stamp, text }
  return async function read(file) {
    const info = await stat(file);
    const stamp = `${info.size}:${info.mtimeMs}`;
    const entry = known.get(file);
    if (entry?.stamp === stamp) return entry.text;
    const text = await readFile(file, "utf8");
    known.set(file, { stamp, text });
    return text;
  };
}

// What Test Movie compiles:
//   { kind: "class", example, source }                 the example's class, as the reader edited it
//   { kind: "frame", example, stageText?, source }     frame code onto the example's stage, or onto
//                                                      stageText (a stage file's text: the New movie)
// → compile(job): { status: "compiled", swf, messages, compileMs }
//                 { status: "rejected", messages, compileMs }   as2c refused the code (its messages)
//                 { status: "timeout", error, compileMs }        a tool ran past the time limit and was killed
//                 { status: "failed", error, compileMs }         anything else (a tool missing, the stage broken)
export function createCompiler({ tools, repoRoot, timeoutMs = DEFAULT_TIMEOUT_MS, tempRoot = os.tmpdir() }) {
  const read = createFileReader();
  const stages = new Map(); // content key → Promise of the stage SWF's bytes

  // The stage SWF of a stage file's text, built by fla2swf the first time that text (and that
  // fla2swf) is seen. A build that failed is not kept.
  async function stageOf(label, stageText, deadline) {
    const tool = await stat(tools.fla2swf).then((info) => `${info.size}:${info.mtimeMs}`, () => "missing");
    const key = createHash("sha256").update(`${tools.fla2swf}\0${tool}\0${stageText}`).digest("hex");
    if (!stages.has(key)) {
      const building = buildStage(label, stageText, deadline);
      stages.set(key, building);
      building.catch(() => stages.delete(key));
      if (stages.size > STAGES_KEPT) stages.delete(stages.keys().next().value);
    }
    return stages.get(key);
  }

  async function buildStage(label, stageText, deadline) {
    const dir = await mkdtemp(path.join(tempRoot, "ch14-stage-"));
    try {
      await writeFile(path.join(dir, `${label}.toml`), stageText);
      const built = await run(tools.fla2swf, [`${label}.toml`, "-o", `${label}.swf`], { cwd: dir, deadline });
      const problem = problemOf("fla2swf", built, timeoutMs);
      if (problem) throw problem;
      if (built.code !== 0) throw new ToolProblem("failed", `fla2swf could not build the stage of ${label}:\n${built.stderr.trim()}`);
      return await readFile(path.join(dir, `${label}.swf`)).catch(() => {
        throw new ToolProblem("failed", `fla2swf exited 0 but wrote no stage for ${label}`);
      });
    } finally {
      await rm(dir, { recursive: true, force: true });
    }
  }

  async function compile({ kind, example, stageText, source }) {
    const started = performance.now();
    const elapsed = () => Math.round((performance.now() - started) * 10) / 10;
    const deadline = Date.now() + timeoutMs;
    const asFile = (name) => path.join(repoRoot, "as2", `${name}.as`);
    let dir = null;
    try {
      const stage = await stageOf(example.name,
        stageText ?? await read(path.join(repoRoot, "fla_equivalents", `${example.name}.toml`)), deadline);
      dir = await mkdtemp(path.join(tempRoot, "ch14-test-movie-"));
      await mkdir(path.join(dir, "stage"));
      await mkdir(path.join(dir, "as2"));
      const stageSwf = `stage/${example.name}.swf`;
      const outSwf = `${example.name}.swf`;
      const common = ["-swf", stageSwf, "-out", outSwf];
      await Promise.all([
        writeFile(path.join(dir, stageSwf), stage),
        writeFile(path.join(dir, "as2", `${PROBE_CLASS}.as`), await read(asFile(PROBE_CLASS))),
      ]);
      let args;
      if (kind === "frame") {
        await writeFile(path.join(dir, `${TIMELINE_ENTRY}.as`), await read(asFile(TIMELINE_ENTRY)));
        await writeFile(path.join(dir, FRAME_FILE), source);
        args = [...common, "-version", "8", "-cp", "as2", "-main", `${TIMELINE_ENTRY}.as`, "-timeline", FRAME_FILE];
      } else {
        await writeFile(path.join(dir, `${example.className}.as`), source);
        args = [...common, "-main", "-version", "8", "-cp", "as2", `${example.className}.as`];
      }
      const compiled = await run(tools.as2c, args, { cwd: dir, deadline });
      const problem = problemOf("as2c", compiled, timeoutMs);
      if (problem) throw problem;
      const messages = linesOf(compiled.stderr + compiled.stdout);
      if (kind === "frame" && compiled.code !== 0 && /unknown option -timeline/.test(messages[0] ?? "")) {
        return { status: "failed", compileMs: elapsed(),
          error: "this as2c cannot compile frame code (it has no -timeline): build the current one (./ch14 build), or use the Class file" };
      }
      if (compiled.code !== 0) {
        if (messages.length === 0) messages.push(`as2c stopped with exit code ${compiled.code} and printed nothing`);
        return { status: "rejected", messages, compileMs: elapsed() };
      }
      const swf = await readFile(path.join(dir, outSwf)).catch(() => null);
      if (!swf) return { status: "failed", error: `as2c exited 0 but wrote no ${outSwf}`, compileMs: elapsed() };
      return { status: "compiled", swf, messages, compileMs: elapsed() };
    } catch (error) {
      if (error instanceof ToolProblem) return { status: error.status, error: error.message, compileMs: elapsed() };
      throw error;
    } finally {
      if (dir) await rm(dir, { recursive: true, force: true });
    }
  }

  return compile;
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
