// The benchmarks' command lines, as a user tries them: --help prints the usage (exit 0); an
// unknown option or a stray argument is one line naming it, then the usage (exit 2), never a
// stack trace. Nothing is measured: each run ends while reading its arguments.
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { join } from "node:path";
import { assertNoStackTrace } from "../stack-trace.js";

const ROOT = new URL("../..", import.meta.url).pathname;

function run(script, args) {
  const result = spawnSync(process.execPath, [join(ROOT, "bench", script), ...args], { encoding: "utf8", timeout: 20_000 });
  return { status: result.status, stdout: result.stdout, stderr: result.stderr };
}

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
  const frames = run("soak.js", ["--ruffle-frames", "1e3.5"]);
  assert.equal(frames.status, 2);
  assert.equal(frames.stderr, 'soak: --ruffle-frames takes a whole number of frames, not "1e3.5"\n');
});
