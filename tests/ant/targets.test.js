// Ant's targets on their own, as a new user runs them: with CARGO_TARGET_DIR set, from a clone
// without node_modules, and without what they need. Each ends as it should (built movies, a
// page served, the suite's parts run in order) or in one line saying what to run, never a stack
// trace.
//
// Kept short: the other target directory is seeded by copying this one's release builds, so cargo
// finds them fresh. In the clone (another path, where cargo would compile the compiler again) cargo
// build and cargo test, npm ci and npx are stood in for by scripts that log their arguments; the
// first test runs the real cargo. Run by `ant test`; skipped inside the clone's own `ant test`.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { assertNoStackTrace } from "../stack-trace.js";

const ROOT = new URL("../..", import.meta.url).pathname;
const INSIDE = "CH14_INSIDE_ANT_TEST";
const BOOK = process.env.CH14_BOOK || path.join(ROOT, "..", "shared", "book", "chapter14-inverse-kinematics.txt");
const onPath = (name) => spawnSync("sh", ["-c", `command -v ${name}`]).status === 0;
const skip = process.env[INSIDE] ? "this is the clone's own ant test"
  : !onPath("ant") ? "ant is not installed"
  : !onPath("cargo") ? "cargo is not installed"
  : false;

let work;
let seed;

function run(command, args, { cwd = ROOT, env = {}, path: pathDirs } = {}) {
  // The clone sits elsewhere, so the chapter's text beside this checkout is named for its tests.
  const fullEnv = { CH14_BOOK: BOOK, ...process.env, ...env, [INSIDE]: "1" };
  // Set by node --test for its children; the clone's own node --test would then run no files.
  delete fullEnv.NODE_TEST_CONTEXT;
  for (const [name, value] of Object.entries(fullEnv)) if (value === undefined) delete fullEnv[name];
  if (pathDirs) fullEnv.PATH = pathDirs.join(":");
  const result = spawnSync(command, args, { cwd, env: fullEnv, encoding: "utf8", timeout: 600_000 });
  const output = `${result.stdout}${result.stderr}`;
  return { status: result.status, output };
}

// The one message of a failed build: the line after "BUILD FAILED" (build.xml:NN: message).
function failureLine(output) {
  const lines = output.split("\n");
  const at = lines.findIndex((line) => line.startsWith("BUILD FAILED"));
  assert.ok(at >= 0, `no BUILD FAILED in:\n${output}`);
  assert.equal(lines[at + 2]?.trim() ?? "", "", `more than one line after BUILD FAILED:\n${output}`);
  return lines[at + 1].replace(/^.*build\.xml:\d+: /, "");
}

function sameFiles(dirA, dirB) {
  const names = fs.readdirSync(dirA).filter((name) => name.endsWith(".swf")).sort();
  assert.deepEqual(fs.readdirSync(dirB).filter((name) => name.endsWith(".swf")).sort(), names);
  for (const name of names) {
    assert.ok(fs.readFileSync(path.join(dirA, name)).equals(fs.readFileSync(path.join(dirB, name))), `${name} differs`);
  }
}

// Scripts standing in for a command: each call appends "<name> <args>" to log; body runs after.
function standIn(dir, name, log, body = "exit 0") {
  fs.writeFileSync(path.join(dir, name), `#!/bin/sh\necho "${name} $*" >> "${log}"\n${body}\n`, { mode: 0o755 });
}

// A directory of links to every program of dirs but those named: a PATH without them.
function pathWithout(names, dirs = ["/usr/local/bin", "/usr/bin", "/bin"]) {
  const dir = fs.mkdtempSync(path.join(work, "bin-"));
  for (const from of dirs) {
    if (!fs.existsSync(from)) continue;
    for (const name of fs.readdirSync(from)) {
      if (names.includes(name) || fs.existsSync(path.join(dir, name))) continue;
      fs.symlinkSync(path.join(from, name), path.join(dir, name));
    }
  }
  return dir;
}

// The files of the working tree (tracked, or new and not ignored) as they are now, with their times,
// so that nothing is newer than the builds copied beside them.
function cloneWorkingTree(to) {
  fs.mkdirSync(to);
  const pack = spawnSync("sh", ["-c", `git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf - | tar -xf - -C "${to}"`], { cwd: ROOT });
  assert.equal(pack.status, 0, `copying the working tree: ${pack.stderr}`);
}

before(() => {
  if (skip) return;
  work = fs.mkdtempSync(path.join(os.tmpdir(), "ch14-ant-"));
  const metadata = JSON.parse(spawnSync("cargo", ["metadata", "--format-version", "1", "--no-deps"], { cwd: ROOT, encoding: "utf8" }).stdout);
  seed = path.join(work, "cargo-target");
  fs.mkdirSync(seed);
  // The suite's cargo part may be compiling into the same directory meanwhile: the files rustc
  // writes and deletes while it works (codegen units, temporary folders) are not copied.
  const transient = (file) => /\.rcgu\.o$|^(rmeta|rustc)[0-9A-Za-z]{6}$/.test(path.basename(file));
  fs.cpSync(path.join(metadata.target_directory, "release"), path.join(seed, "release"), {
    recursive: true,
    preserveTimestamps: true,
    verbatimSymlinks: true,
    filter: (source) => !transient(source),
  });
});

after(() => {
  if (work) fs.rmSync(work, { recursive: true, force: true });
});

test("ant build with CARGO_TARGET_DIR elsewhere builds the tools there and uses them", { skip }, () => {
  fs.rmSync(path.join(seed, "release", "as2c"));
  fs.rmSync(path.join(seed, "release", "fla2swf"));
  const out = path.join(work, "swf-a");
  const { status, output } = run("ant", ["build", `-Dswf.dir=${out}`, `-Dstage.dir=${path.join(work, "stage-a")}`], {
    env: { CARGO_TARGET_DIR: seed },
  });
  assertNoStackTrace(output, "ant build");
  assert.equal(status, 0, output);
  assert.match(output, new RegExp(`Compiling with ${path.join(seed, "release", "as2c")} \\(the project's own as2c\\)`));
  assert.ok(fs.existsSync(path.join(seed, "release", "as2c")) && fs.existsSync(path.join(seed, "release", "fla2swf")));
  sameFiles(path.join(ROOT, "swf"), out);
});

test("from a clone without node_modules: clean, build, play and test each set up what they need", { skip }, async () => {
  const clone = path.join(work, "clone");
  cloneWorkingTree(clone);
  const bin = fs.mkdtempSync(path.join(work, "stand-ins-"));
  const log = path.join(work, "calls.log");
  const realCargo = spawnSync("sh", ["-c", "command -v cargo"], { encoding: "utf8" }).stdout.trim();
  standIn(bin, "cargo", log, `[ "$1" = metadata ] && exec "${realCargo}" "$@"\nexit 0`);
  // npm ci: the packages of this clone, linked, and npm's record of them, newer than the lockfile.
  standIn(bin, "npm", log, [
    `mkdir -p node_modules && for p in "${ROOT}"node_modules/* "${ROOT}"node_modules/.bin; do ln -sfn "$p" node_modules/; done`,
    `cp "${ROOT}node_modules/.package-lock.json" node_modules/.package-lock.json`,
  ].join("\n"));
  standIn(bin, "npx", log);
  const env = { CARGO_TARGET_DIR: seed, PATH: `${bin}:${process.env.PATH}` };
  const calls = () => (fs.existsSync(log) ? fs.readFileSync(log, "utf8").trim().split("\n") : []);

  fs.mkdirSync(path.join(clone, "build", "stage"), { recursive: true });
  let result = run("ant", ["clean"], { cwd: clone, env });
  assertNoStackTrace(result.output, "ant clean");
  assert.equal(result.status, 0, result.output);
  assert.ok(!fs.existsSync(path.join(clone, "build")), "ant clean left build/");

  result = run("ant", ["build"], { cwd: clone, env });
  assertNoStackTrace(result.output, "ant build");
  assert.equal(result.status, 0, result.output);
  sameFiles(path.join(ROOT, "swf"), path.join(clone, "swf"));
  assert.deepEqual(calls(), ["cargo metadata --format-version 1 --no-deps", "cargo build --release --locked -p as2c -p fla2swf"]);

  // ant play: npm ci first (no node_modules), then the server answers.
  fs.rmSync(log);
  const served = await new Promise((resolve, reject) => {
    const play = spawn("ant", ["play", "-Dport=0"], { cwd: clone, env: { ...process.env, ...env }, detached: true });
    let output = "";
    const stop = (value) => {
      try { process.kill(-play.pid, "SIGTERM"); } catch { /* already gone */ }
      resolve(value);
    };
    const timer = setTimeout(() => stop({ output, page: null }), 300_000);
    const read = async (chunk) => {
      output += chunk;
      const url = /at (http:\/\/127\.0\.0\.1:\d+\/)/.exec(output)?.[1];
      if (!url || read.done) return;
      read.done = true;
      clearTimeout(timer);
      const response = await fetch(`${url}web/index.html`).catch((error) => ({ status: error.message }));
      stop({ output, page: response.status });
    };
    play.stdout.on("data", read);
    play.stderr.on("data", (chunk) => { output += chunk; });
    play.on("error", reject);
  });
  assertNoStackTrace(served.output, "ant play");
  assert.equal(served.page, 200, `ant play served no page:\n${served.output}`);
  assert.equal(calls().filter((line) => line.startsWith("npm")).join(), "npm ci --no-audit --no-fund");

  // ant test: npm ci again (node_modules gone), then each part of the suite in turn.
  fs.rmSync(path.join(clone, "node_modules"), { recursive: true });
  fs.rmSync(log);
  result = run("ant", ["test"], { cwd: clone, env });
  assertNoStackTrace(result.output, "ant test");
  assert.equal(result.status, 0, result.output);
  assert.deepEqual(calls().filter((line) => !line.startsWith("cargo metadata")), [
    "npm ci --no-audit --no-fund",
    "cargo build --release --locked -p as2c -p fla2swf",
    "cargo test --release --locked --workspace",
    "npx playwright test",
  ]);
  assert.match(result.output, /swf\/ is current/);
  assert.match(result.output, /# pass [1-9]/, "the unit tests ran");
});

test("a WORKERS or PW_PORT the browser suite cannot take: ant test says so in one line, before any part runs", { skip }, () => {
  for (const [name, value, bounds] of [
    ["WORKERS", "abc", "1 to 16"], ["WORKERS", "0", "1 to 16"], ["WORKERS", "1e9", "1 to 16"], ["PW_PORT", "80", "1024 to 65535"],
  ]) {
    const started = Date.now();
    const { status, output } = run("ant", ["test"], { env: { [name]: value } });
    assertNoStackTrace(output, `${name}=${value} ant test`);
    assert.notEqual(status, 0);
    assert.equal(failureLine(output), `playwright.config.js: ${name} must be a whole number from ${bounds}, not ${JSON.stringify(value)}`);
    assert.doesNotMatch(output, /check-swf:|Running side by side/, `${name}=${value}: a part of the suite ran first`);
    console.log(`${name}=${value}: told in ${Date.now() - started} ms`);
  }
});

test("without cargo and without built tools, ant build says in one line what to run", { skip }, () => {
  const empty = fs.mkdtempSync(path.join(work, "empty-target-"));
  const { status, output } = run("ant", ["build", `-Dswf.dir=${path.join(work, "swf-c")}`], {
    env: { CARGO_TARGET_DIR: empty }, path: [pathWithout(["cargo", "rustc"])],
  });
  assertNoStackTrace(output, "ant build");
  assert.notEqual(status, 0);
  assert.equal(failureLine(output),
    `fla2swf is not at ${empty}/release/fla2swf: build it with cargo build --release --locked -p as2c -p fla2swf (cargo is not installed: Rust is at https://rustup.rs)`);
});

test("without npm, ant play in a clone without node_modules says in one line what to run", { skip }, () => {
  const clone = path.join(work, "clone-no-npm");
  cloneWorkingTree(clone);
  const { status, output } = run("ant", ["npm"], { cwd: clone, path: [pathWithout(["npm", "npx"])] });
  assertNoStackTrace(output, "ant npm");
  assert.notEqual(status, 0);
  assert.equal(failureLine(output), "npm (Node.js 20 or newer) is needed: sudo apt-get install -y nodejs npm");
});

test("without Chromium and not root, the browser suite's set-up says in one line what to run", { skip }, () => {
  // Not root, and no Playwright browsers either (they would serve).
  const { status, output } = run("ant", ["chromium", `-Dchromium=${path.join(work, "no-chromium")}`, "-Duser.name=reader",
    `-Duser.home=${work}`], { env: { PLAYWRIGHT_BROWSERS_PATH: undefined } });
  assertNoStackTrace(output, "ant chromium");
  assert.notEqual(status, 0);
  assert.equal(failureLine(output), "Chromium is needed for the browser suite: sudo apt-get install -y chromium");
});
