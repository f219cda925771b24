// The project's command lines, as a user tries them: --help prints the usage (exit 0); an
// unknown option, a stray argument, a missing or wrong value is one line naming it, then the usage
// (exit 2), never a stack trace. Nothing is measured or served: each run ends while reading its
// arguments.
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { join } from "node:path";
import { assertNoStackTrace } from "../stack-trace.js";
import { readCommandLine, wholeNumber } from "../../server/command-line.js";

const ROOT = new URL("../..", import.meta.url).pathname;

function run(script, args) {
  const result = spawnSync(process.execPath, [join(ROOT, script.includes("/") ? script : join("bench", script)), ...args],
    { encoding: "utf8", timeout: 20_000 });
  return { status: result.status, stdout: result.stdout, stderr: result.stderr };
}

test("a value starting with '-' is the value of the option before it; an option followed by an option has none", () => {
  const options = { port: { type: "string" }, root: { type: "string" }, help: { type: "boolean", short: "h" } };
  assert.deepEqual({ ...readCommandLine(["--port", "-1"], options).values }, { port: "-1" });
  assert.deepEqual({ ...readCommandLine(["--port=-1", "--root", "-dir"], options).values }, { port: "-1", root: "-dir" });
  assert.throws(() => readCommandLine(["--port", "--root", "x"], options), { message: "--port needs a value" });
  assert.throws(() => readCommandLine(["--port", "-h"], options), { message: "--port needs a value" });
  assert.throws(() => readCommandLine(["--port", "--"], options), { message: "--port needs a value" });
  // After "--" nothing is joined: the arguments are positionals, passed on as they are.
  const rest = readCommandLine(["--", "--port", "-1"], options, { allowPositionals: true });
  assert.deepEqual(rest.positionals, ["--port", "-1"]);
  assert.deepEqual({ ...rest.values }, {});
});

test("a whole number is written as one; a blank text is none", () => {
  for (const [text, value] of [["8080", 8080], ["0", 0], ["1e6", 1e6], ["-3", -3]]) assert.equal(wholeNumber(text), value, text);
  for (const text of ["", " ", "1.5", "abc", "NaN", "Infinity", "8080x", undefined]) assert.ok(Number.isNaN(wholeNumber(text)), `${JSON.stringify(text)} is no whole number`);
});

test("server/server.js: a port that is negative, blank or missing its value is one line and the usage", () => {
  const usage = "usage: node server/server.js [--port N] [--root DIR] [--swf-dir DIR]\n";
  for (const [args, line] of [
    [["--port", "-1"], 'server/server.js: --port needs a number from 0 to 65535, got "-1"'],
    [["--port="], 'server/server.js: --port needs a number from 0 to 65535, got ""'],
    [["--port", "--root", "."], "server/server.js: --port needs a value"],
  ]) {
    const result = run("server/server.js", args);
    assert.equal(result.status, 2, `server/server.js ${args.join(" ")}`);
    assert.equal(result.stderr, `${line}\n${usage}`, `server/server.js ${args.join(" ")}`);
  }
});

for (const [script, name] of [["soak.js", "soak"], ["suite-cpu.js", "bench/suite-cpu.js"]]) {
  test(`bench/${script}: --help prints the usage; an unknown option is one line and the usage`, () => {
    const help = run(script, ["--help"]);
    assert.equal(help.status, 0, help.stderr);
    assert.match(help.stdout, new RegExp(`^usage: node bench/${script.replace(".", "\\.")} `));

    const unknown = run(script, ["--bogus"]);
    assert.equal(unknown.status, 2);
    assertNoStackTrace(unknown.stderr, `bench/${script} --bogus`);
    const [first, second] = unknown.stderr.split("\n");
    assert.match(first, new RegExp(`^${name.replace(/[./]/g, "\\$&")}: Unknown option '--bogus'`));
    assert.match(second, new RegExp(`^usage: node bench/${script.replace(".", "\\.")} `));
  });
}

test("bench/soak.js: a stray argument and a frame count that is not a whole number are refused", () => {
  const stray = run("soak.js", ["overnight"]);
  assert.equal(stray.status, 2);
  assert.match(stray.stderr, /^soak: Unexpected argument 'overnight'/);
  for (const [args, value] of [[["--ruffle-frames", "1e3.5"], "1e3.5"], [["--model-frames", "-5"], "-5"], [["--model-frames="], ""]]) {
    const frames = run("soak.js", args);
    assert.equal(frames.status, 2, args.join(" "));
    assert.equal(frames.stderr, `soak: --${args[0].slice(2).split("=")[0]} takes a whole number of frames, not "${value}"\n`);
  }
});

test("bench/suite-cpu.js: a run count that is negative or blank is refused before anything runs", () => {
  for (const [args, value] of [[["--runs", "-1"], "-1"], [["--runs="], ""]]) {
    const result = run("suite-cpu.js", args);
    assert.equal(result.status, 2, args.join(" "));
    assert.equal(result.stderr.split("\n")[0], `bench/suite-cpu.js: --runs must be a whole number from 1 to 20, not "${value}"`);
  }
});

test("swftest/cli.js (./ch14 swf-test): --help prints the usage; each mistake is one line and where the usage is", () => {
  const help = run("swftest/cli.js", ["--help"]);
  assert.equal(help.status, 0, help.stderr);
  assert.match(help.stdout, /^usage: \.\/ch14 swf-test \[options\] DIR\.\.\./);
  for (const [args, line] of [
    [[], "swf-test: no folder given: ./ch14 swf-test DIR..."],
    [["--bogus", "."], "swf-test: Unknown option '--bogus'"],
    [["/nowhere/at/all"], "swf-test: /nowhere/at/all is not a folder"],
    [["--timeout", "0", "."], 'swf-test: --timeout must be a whole number of seconds from 1 to 3600, not "0"'],
    [["--renderer", "opengl", "."], 'swf-test: --renderer must be one of canvas, webgl, wgpu-webgl, webgpu, not "opengl"'],
    [["--ruffle", "/tmp", "."], "swf-test: --ruffle /tmp: no ruffle.js in that folder (an unpacked @ruffle-rs/ruffle has it in package/)"],
    [["--record", "--compare", "node_modules/@ruffle-rs/ruffle", "."], "swf-test: --record and --compare do not go together: record with one Ruffle, then compare"],
  ]) {
    const result = run("swftest/cli.js", args);
    assert.equal(result.status, 2, `swf-test ${args.join(" ")}`);
    assertNoStackTrace(result.stderr, `swf-test ${args.join(" ")}`);
    assert.equal(result.stderr, `${line}\n(./ch14 swf-test --help for the usage)\n`, `swf-test ${args.join(" ")}`);
  }
});
