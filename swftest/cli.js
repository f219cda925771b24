// ./ch14 swf-test DIR... : runs every Ruffle-format test folder under the folders given (see
// swftest/README.md) as one Playwright test each, and ends with one line:
//   swf-test: N passed, N failed, N known failures, N now pass, N skipped
// exiting 1 when a test failed or now passes, 2 for a command line it cannot take.
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";
import { fileURLToPath } from "node:url";
import { readCommandLine, wholeNumber } from "../server/command-line.js";
import { discover } from "./discover.js";

const ROOT = fileURLToPath(new URL("..", import.meta.url));
const RENDERERS = ["canvas", "webgl", "wgpu-webgl", "webgpu"];
const REPORTERS = ["list", "line", "dot", "html", "junit", "json", "github"];

const USAGE = `usage: ./ch14 swf-test [options] DIR...     (or: ant swf-test -Ddir=DIR)

Runs every folder under DIR that holds a test.toml (Ruffle's regression-test format: test.swf,
test.toml, output.txt, maybe input.json and NAME.expected.png) in Chromium, in Ruffle's web player.

  --record          writes what is missing from this Ruffle: output.txt, the expected images a
                    test.toml asks for, and for each SWF under DIR with no test.toml beside it a
                    test folder NAME/ (test.swf, a test.toml of its frame count, output.txt)
  --ruffle DIR      plays with the Ruffle in DIR (an unpacked @ruffle-rs/ruffle, or a self-hosted
                    build folder holding ruffle.js) instead of the project's own
  --compare DIR     runs the tests with the Ruffle of --ruffle (or the project's), then with the one
                    in DIR, and lists the tests whose outcome or output differs
  --timeout S       seconds a test may take (default 60)
  --renderer NAME   canvas (default), webgl, wgpu-webgl or webgpu
  --reporter NAME   Playwright's reporter: list (default), line, dot, html (into playwright-report/),
                    junit (PLAYWRIGHT_JUNIT_OUTPUT_NAME=FILE to write it to a file), json
  -g, --grep TEXT   only the tests whose name matches (Playwright's --grep)
  --shard I/N       the I-th of N parts (Playwright's --shard)
  --retries N       Playwright's retries
  --results FILE    writes each test's outcome, first message and output as JSON
  WORKERS=N         browsers at once (default 2); PW_PORT=N the harness server's port
  --help            this text`;

function usageError(message) {
  console.error(`swf-test: ${message}`);
  console.error("(./ch14 swf-test --help for the usage)");
  process.exit(2);
}

function readArguments(argv) {
  let parsed;
  try {
    parsed = readCommandLine(argv, {
      record: { type: "boolean" },
      ruffle: { type: "string" },
      compare: { type: "string" },
      timeout: { type: "string" },
      renderer: { type: "string" },
      reporter: { type: "string" },
      grep: { type: "string", short: "g" },
      shard: { type: "string" },
      retries: { type: "string" },
      results: { type: "string" },
      help: { type: "boolean", short: "h" },
    }, { allowPositionals: true });
  } catch (error) {
    usageError(error.message.split("\n")[0].split(". To specify")[0]);
  }
  const { values, positionals } = parsed;
  if (values.help) {
    console.log(USAGE);
    process.exit(0);
  }
  if (!positionals.length) usageError("no folder given: ./ch14 swf-test DIR...");
  for (const dir of positionals) if (!fs.statSync(dir, { throwIfNoEntry: false })?.isDirectory()) usageError(`${dir} is not a folder`);
  const timeoutS = values.timeout === undefined ? 60 : wholeNumber(values.timeout);
  if (!(timeoutS >= 1 && timeoutS <= 3600)) usageError(`--timeout must be a whole number of seconds from 1 to 3600, not ${JSON.stringify(values.timeout)}`);
  if (values.renderer !== undefined && !RENDERERS.includes(values.renderer)) usageError(`--renderer must be one of ${RENDERERS.join(", ")}, not ${JSON.stringify(values.renderer)}`);
  if (values.reporter !== undefined && !REPORTERS.includes(values.reporter)) usageError(`--reporter must be one of ${REPORTERS.join(", ")}, not ${JSON.stringify(values.reporter)}`);
  if (values.shard !== undefined && !/^\d+\/\d+$/.test(values.shard)) usageError(`--shard must be I/N, not ${JSON.stringify(values.shard)}`);
  if (values.retries !== undefined && !(wholeNumber(values.retries) >= 0)) usageError(`--retries must be a whole number, not ${JSON.stringify(values.retries)}`);
  for (const option of ["ruffle", "compare"]) if (values[option] !== undefined) ruffleFolder(values[option], `--${option}`);
  if (values.compare !== undefined && values.record) usageError("--record and --compare do not go together: record with one Ruffle, then compare");
  return { dirs: positionals.map((d) => path.resolve(d)), ...values, timeoutS };
}

// A Ruffle build folder: ruffle.js beside its wasm. Its version, from package.json when it has one.
function ruffleFolder(dir, option) {
  if (!fs.existsSync(path.join(dir, "ruffle.js"))) usageError(`${option} ${dir}: no ruffle.js in that folder (an unpacked @ruffle-rs/ruffle has it in package/)`);
  return path.resolve(dir);
}

function ruffleVersion(dir) {
  try {
    return JSON.parse(fs.readFileSync(path.join(dir, "package.json"), "utf8")).version;
  } catch {
    return "unknown";
  }
}

// The frame count in a SWF's header (uncompressed or zlib), or null (LZMA, or not a SWF).
function frameCount(bytes) {
  const signature = bytes.subarray(0, 3).toString("latin1");
  let body;
  if (signature === "FWS") body = bytes.subarray(8);
  else if (signature === "CWS") {
    try {
      body = zlib.inflateSync(bytes.subarray(8), { finishFlush: zlib.constants.Z_SYNC_FLUSH });
    } catch {
      return null;
    }
  } else return null;
  const bits = body[0] >> 3;
  const rectBytes = Math.ceil((5 + 4 * bits) / 8);
  return body.readUInt16LE(rectBytes + 2);
}

// --record on a folder of bare SWFs: NAME.swf becomes NAME/test.swf with a test.toml, the SWF kept.
function makeTestFolders(bareSwfs) {
  for (const swf of bareSwfs) {
    const folder = swf.replace(/\.swf$/i, "");
    if (fs.existsSync(folder)) {
      console.log(`swf-test: ${path.relative(process.cwd(), swf)}: not made into a test folder, ${path.basename(folder)}/ is already there`);
      continue;
    }
    const bytes = fs.readFileSync(swf);
    const frames = frameCount(bytes);
    if (frames === null && !bytes.subarray(0, 3).toString("latin1").startsWith("ZWS")) {
      console.log(`swf-test: ${path.relative(process.cwd(), swf)}: not a SWF, left as it is`);
      continue;
    }
    const ticks = Math.min(Math.max(frames ?? 1, 1), 1000);
    fs.mkdirSync(folder);
    fs.copyFileSync(swf, path.join(folder, "test.swf"));
    fs.writeFileSync(path.join(folder, "test.toml"),
      `# Made by ./ch14 swf-test --record from ${path.basename(swf)}: its ${frames ?? "unknown"} frame(s), once.\nnum_ticks = ${ticks}\n`);
    console.log(`swf-test: made ${path.relative(process.cwd(), folder)}/ (num_ticks = ${ticks})`);
  }
}

function runPlaywright(settings, args) {
  const cli = path.join(ROOT, "node_modules/@playwright/test/cli.js");
  const run = spawnSync(process.execPath, [cli, "test", "--config", path.join(ROOT, "swftest/playwright.config.js"), ...args], {
    // The HTML report is written, not served at the end (which would wait for Ctrl-C).
    cwd: ROOT, stdio: "inherit", env: { PW_TEST_HTML_REPORT_OPEN: "never", ...process.env, SWFTEST_SETTINGS: JSON.stringify(settings) },
  });
  return run.status ?? 1;
}

function playwrightArgs(options) {
  const args = [];
  if (options.grep !== undefined) args.push("--grep", options.grep);
  if (options.shard !== undefined) args.push("--shard", options.shard);
  if (options.retries !== undefined) args.push("--retries", options.retries);
  return args;
}

// The tests whose outcome or output differs between two runs' results.
function compareRuns(before, after, labels) {
  const names = [...new Set([...Object.keys(before), ...Object.keys(after)])].sort();
  const changed = [];
  for (const name of names) {
    const a = before[name], b = after[name];
    if (!a || !b) continue;
    if (a.outcome !== b.outcome) changed.push(`${name}: ${a.outcome} with ${labels[0]}, ${b.outcome} with ${labels[1]}`);
    else if (a.output !== null && b.output !== null && a.output !== b.output) {
      const x = a.output.split("\n"), y = b.output.split("\n");
      let line = 0;
      while (x[line] === y[line]) line++;
      changed.push(`${name}: ${a.outcome} with both, output differs at line ${line + 1}: ${JSON.stringify(x[line] ?? "(end)")} with ${labels[0]}, ${JSON.stringify(y[line] ?? "(end)")} with ${labels[1]}`);
    }
  }
  return changed;
}

function main() {
  const options = readArguments(process.argv.slice(2));
  const { tests, bareSwfs } = discover(options.dirs);
  if (options.record && bareSwfs.length) {
    makeTestFolders(bareSwfs);
    return main2(options);
  }
  if (bareSwfs.length) console.log(`swf-test: ${bareSwfs.length} SWF(s) with no test.toml beside them, not tested (--record makes test folders of them)`);
  if (!tests.length) {
    console.log(`swf-test: no test.toml under ${options.dirs.join(", ")}`);
    console.log("swf-test: 0 passed, 0 failed, 0 known failures, 0 now pass, 0 skipped");
    process.exit(1);
  }
  return main2(options);
}

function main2(options) {
  const base = {
    dirs: options.dirs, record: Boolean(options.record), timeoutS: options.timeoutS,
    renderer: options.renderer ?? "canvas", reporter: options.reporter,
    resultsFile: options.results ? path.resolve(options.results) : undefined,
  };
  const ownRuffle = path.join(ROOT, "node_modules/@ruffle-rs/ruffle");
  const first = options.ruffle ? path.resolve(options.ruffle) : null;
  if (options.compare === undefined) {
    console.log(`swf-test: Ruffle ${ruffleVersion(first ?? ownRuffle)} (${first ?? "the project's"}), renderer ${base.renderer}`);
    process.exit(runPlaywright({ ...base, ruffleDir: first }, playwrightArgs(options)) === 0 ? 0 : 1);
  }
  const second = path.resolve(options.compare);
  const labels = [`Ruffle ${ruffleVersion(first ?? ownRuffle)}`, `Ruffle ${ruffleVersion(second)}`];
  if (labels[0] === labels[1]) labels.push(labels.pop() + ` (${second})`);
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "swf-test-compare-"));
  const results = [];
  for (const [i, ruffleDir] of [first, second].entries()) {
    const resultsFile = path.join(tmp, `run${i}.json`);
    console.log(`swf-test: run ${i + 1} of 2, with ${labels[i]}`);
    // Each run's results in a folder of its own: Playwright empties its output folder as it starts.
    const outputDir = path.join(ROOT, "build/swf-test-results", `compare-${i + 1}`);
    runPlaywright({ ...base, ruffleDir, resultsFile, outputDir }, playwrightArgs(options));
    results.push(fs.existsSync(resultsFile) ? JSON.parse(fs.readFileSync(resultsFile, "utf8")) : {});
  }
  fs.rmSync(tmp, { recursive: true, force: true });
  const changed = compareRuns(results[0], results[1], labels);
  console.log(`\nswf-test --compare: ${changed.length} of ${Object.keys(results[1]).length} tests changed from ${labels[0]} to ${labels[1]}`);
  for (const line of changed) console.log(`  ${line}`);
  process.exit(changed.length ? 1 : 0);
}

main();
