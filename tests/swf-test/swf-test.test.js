// The SWF regression runner (./ch14 swf-test, swftest/) on the folders tests/swf-test/build.js
// makes: every conformance program at SWF 6, 7 and 8 must pass, and each of the runner's own
// fixtures must get the verdict and the message written below. Then --record, on a copy.
// Runs Chromium (PW_PORT, WORKERS as for the browser suite); about 20 s of a quiet machine.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import { build, OUT } from "./build.js";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
// tests/ant/targets.test.js runs `ant test` in a clone with Playwright stood in for: no browser there.
const skip = process.env.CH14_INSIDE_ANT_TEST ? "the clone's own ant test, where the browser parts are stood in for" : false;
// The never-ending fixture takes the whole of it; the hanging one (a 3 s watchdog, then the
// player's 1 s script timeout) must finish within it.
const TIMEOUT_S = 6;

// What each fixture must come to, and a piece of the first line the runner says of it.
const FIXTURES = {
  pass: ["passed"],
  trace_failure: ["failed: trace", 'line 3: expected "THREE", got "three"'],
  known_failure: ["known failure"],
  now_passes: ["now passes", "now passes successfully"],
  approximations: ["passed"],
  click_and_key: ["passed"],
  image_inside_tolerance: ["passed"],
  image_outside_tolerance: ["failed: image", "Number of outliers (1600) is bigger than allowed limit of 0 (tolerance 8). Max difference is 55"],
  hang: ["passed"],
  never_ends: ["failed: error", `did not finish within ${TIMEOUT_S} s`],
  malformed_toml: ["failed: error", "test.toml: not TOML: line 1, column 13"],
  unknown_key: ["failed: error", "test.toml: num_tiks: not a key Ruffle's runner knows"],
  not_a_swf: ["failed: error", 'test.swf is not a SWF (it starts with "Thi")'],
  no_swf: ["failed: error", "no test.swf in the folder"],
  child_swf: ["passed"],
  fscommand_quit: ["passed"],
  tick_rate: ["passed"],
  ignored: ["skipped"],
  skipped_option: ["skipped"],
};

function swfTest(args) {
  return spawnSync(process.execPath, ["swftest/cli.js", ...args], { cwd: ROOT, encoding: "utf8", timeout: 600_000 });
}

// Every file under dir, with its size and time, to see that a run writes nothing there.
function listing(dir) {
  return fs.readdirSync(dir, { recursive: true }).sort().map((f) => {
    const stat = fs.statSync(path.join(dir, f));
    return `${f} ${stat.size} ${stat.mtimeMs}`;
  });
}

test("the conformance programs pass and each fixture gets its verdict; nothing is written into the folders", { skip }, () => {
  const { conformance, fixtures } = build();
  const before = listing(OUT);
  const results = path.join(os.tmpdir(), `swf-test-results-${process.pid}.json`);
  const run = swfTest(["--timeout", String(TIMEOUT_S), "--reporter", "dot", "--results", results, conformance, fixtures]);
  assert.equal(run.status, 1, `exit status (failures are expected among the fixtures):\n${run.stdout}\n${run.stderr}`);
  const outcomes = JSON.parse(fs.readFileSync(results, "utf8"));
  fs.rmSync(results);
  const programs = Object.entries(outcomes).filter(([name]) => name.startsWith("conformance/"));
  assert.equal(programs.length, fs.readdirSync(conformance).length, "one test per conformance folder");
  for (const [name, { outcome, message }] of programs) assert.equal(outcome, "passed", `${name}: ${message}`);
  for (const [fixture, [outcome, said]] of Object.entries(FIXTURES)) {
    const got = outcomes[`fixtures/${fixture}`];
    assert.ok(got, `fixtures/${fixture} was run`);
    assert.equal(got.outcome, outcome, `fixtures/${fixture}: ${got.message}`);
    if (said) assert.ok(got.message?.includes(said), `fixtures/${fixture} says ${JSON.stringify(said)}; it said ${JSON.stringify(got.message)}`);
  }
  const count = (kind) => Object.values(FIXTURES).filter(([o]) => o.startsWith(kind)).length;
  assert.match(run.stdout, new RegExp(`^swf-test: ${programs.length + count("passed")} passed, ${count("failed")} failed, ` +
    `${count("known failure")} known failures, ${count("now passes")} now pass, ${count("skipped")} skipped$`, "m"));
  assert.deepEqual(listing(OUT), before, "the run wrote nothing into the tested folders");
});

test("--record writes a missing output.txt, keeps an existing one, and makes a test folder of a bare SWF", { skip }, () => {
  const { fixtures } = build();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "swf-test-record-"));
  try {
    fs.cpSync(path.join(fixtures, "pass"), path.join(dir, "unrecorded"), { recursive: true });
    fs.rmSync(path.join(dir, "unrecorded/output.txt"));
    fs.cpSync(path.join(fixtures, "trace_failure"), path.join(dir, "recorded"), { recursive: true });
    fs.copyFileSync(path.join(fixtures, "pass/test.swf"), path.join(dir, "bare.swf"));
    const run = swfTest(["--record", "--reporter", "dot", dir]);
    assert.match(run.stdout, /made \S*bare\/ \(num_ticks = 1\)/);
    assert.equal(fs.readFileSync(path.join(dir, "unrecorded/output.txt"), "utf8"), "hello\n2\n");
    assert.equal(fs.readFileSync(path.join(dir, "recorded/output.txt"), "utf8"), "one\ntwo\nTHREE\nfour\n", "an existing output.txt is kept");
    assert.equal(fs.readFileSync(path.join(dir, "bare/output.txt"), "utf8"), "hello\n2\n");
    assert.match(fs.readFileSync(path.join(dir, "bare/test.toml"), "utf8"), /^num_ticks = 1$/m);
    assert.equal(run.status, 1, "the recorded folder that still fails fails the run");
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
