// The SWF regression runner's reading of Ruffle's formats (swftest/): test.toml as Ruffle's runner
// reads it, input.json split into ticks, trace output judged exactly and approximately. The
// expected values come from Ruffle's tests/framework and tests/input-format sources, named in
// swftest/'s comments; the runner itself is tested on real folders by tests/swf-test/.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readTestToml, evaluateFilter } from "../../swftest/test-toml.js";
import { readInput } from "../../swftest/input.js";
import { compareOutput, outputText, compareImages } from "../../swftest/compare.js";

const options = (text) => readTestToml(text)[0].options;

test("test.toml: Ruffle's defaults, and each mistake one line naming the key", () => {
  const read = options("num_ticks = 3");
  assert.equal(read.num_ticks, 3);
  assert.equal(read.output_path, "output.txt");
  assert.equal(read.log_warnings, true);
  assert.deepEqual(read.known_failure, { kind: "none" });
  assert.deepEqual(options("num_frames = 1\nknown_failure = true").known_failure, { kind: "trace", ruffleCheck: true });
  assert.deepEqual(options("num_frames = 1\nknown_failure.panic = 'boom'").known_failure, { kind: "panic", message: "boom" });
  for (const [text, message] of [
    ["num_tiks = 1", "num_tiks: not a key Ruffle's runner knows"],
    ["num_ticks = 1\n[player_options]\nwith_default_fonts = true", "player_options.with_default_fonts: not a key Ruffle's runner knows"],
    ["num_ticks = -1", "num_ticks: must be a whole number from 0 to 4294967295, not -1"],
    ["ignore = true", "must specify at least one of num_frames or num_ticks"],
    ["num_ticks = 1\n[approximations]\nepsilon = 0.1", "approximations with `bare_numbers = false` should have at least one explicit number pattern"],
    ["num_ticks = 1\n[player_options]\nviewport_dimensions = { width = 10, height = 10 }", "player_options.viewport_dimensions: needs scale_factor"],
    ["num_ticks = 1\n[image_comparisons.a]\n[image_comparisons.b]", "Multiple captures are set to trigger last_frame. This likely isn't intended!"],
    ["num_ticks = 1\n[subtests.only]\nnum_ticks = 2", "If present, the [subtests] table must have at least two entries."],
  ]) assert.throws(() => readTestToml(text), { message }, text);
  assert.throws(() => readTestToml("num_ticks = = 1"), /^Error: not TOML: line 1, column 13: /);
});

test("test.toml: [subtests] merge into the base, table by table", () => {
  const tests = readTestToml("num_ticks = 1\n[player_options]\nversion = 9\nwith_audio = true\n[subtests.a]\noutput_path = 'a.txt'\n[subtests.b.player_options]\nversion = 10\n");
  assert.deepEqual(tests.map((t) => [t.subtest, t.options.output_path, t.options.player_options.version, t.options.player_options.with_audio]),
    [["a", "a.txt", 9, true], ["b", "output.txt", 10, true]]);
});

test("filter: cfg expressions over os, arch and family", () => {
  assert.equal(evaluateFilter('family = "unix"'), process.platform !== "win32");
  assert.equal(evaluateFilter('not(os = "nowhere")'), true);
  assert.equal(evaluateFilter('all(os = "nowhere", family = "unix")'), false);
  assert.throws(() => evaluateFilter('colour = "red"'), { message: "filter: Unknown predicate used in expression: colour" });
});

test("input.json: one batch per tick, split at Wait; a KeyDown and the TextInput it types are one keydown", () => {
  const { batches, unsupported } = readInput(JSON.stringify([
    { type: "MouseMove", pos: [1, 2] }, { type: "Wait" },
    { type: "KeyDown", key: { Char: "a" } }, { type: "TextInput", codepoint: "a" }, { type: "KeyUp", key: { Char: "a" } },
    { type: "Wait" }, { type: "KeyDown", key: "LeftShift" }, { type: "TextControl", code: "SelectAll" },
  ]));
  assert.deepEqual(unsupported, []);
  assert.deepEqual(batches.map((b) => b.map((e) => e.type)), [["MouseMove"], ["KeyDown", "KeyUp"], ["KeyDown", "TextControl"]]);
  assert.deepEqual(batches[1][0].web, { key: "a", code: "KeyA", location: 0 });
  assert.deepEqual(batches[2][0].web, { key: "Shift", code: "ShiftLeft", location: 1 });
  assert.deepEqual(batches[2][1].web, { code: "KeyA", key: "a", modifiers: { ctrlKey: true, shiftKey: false } });
  assert.deepEqual(readInput('[{"type": "ImeCommit", "text": "x"}]').unsupported, ["ImeCommit (the web player takes IME text only from the browser's own composition)"]);
  assert.throws(() => readInput('[{"type": "MouseWheel"}]'), { message: "input.json event 1: MouseWheel: expected only one of 'lines' or 'pixels'" });
  assert.throws(() => readInput('[{"type": "Jump"}]'), { message: 'input.json event 1: unknown variant "Jump"' });
  assert.throws(() => readInput("{"), /^Error: input.json is not JSON/);
});

test("trace output: exact, else the first differing line with its neighbours", () => {
  assert.equal(outputText(["a", "b\0c"]), "a\nbc\n");
  assert.equal(compareOutput("a\nb\n", "a\nb\n", null, "output.txt"), null);
  const diff = compareOutput("a\nb\nc\n", "a\nB\nc\n", null, "output.txt");
  assert.equal(diff.first, 'line 2: expected "B", got "b"');
  assert.equal(diff.context, '    1  a\n-   2  "B"\n+   2  "b"\n    3  c');
  assert.equal(compareOutput("a\n", "a\nb\n", null, "output.txt").first, 'line 2: expected "b", got no more lines');
});

test("approximations: approx's relative_eq on bare numbers and on a pattern's captures; the rest exact", () => {
  const approx = readTestToml("num_ticks = 1\n[approximations]\nbare_numbers = true\nnumber_patterns = ['x=([-\\d.e]+)']\nepsilon = 0.001").at(0).options.approximations;
  assert.equal(compareOutput("3.1415926\nNaN\nx=1.0001 px\n", "3.1416\nNaN\nx=1 px\n", approx, "output.txt"), null);
  assert.match(compareOutput("3.2\n", "3.1416\n", approx, "output.txt").summary, /^output expected 3.1416, found 3.2/);
  assert.match(compareOutput("x=1 cm\n", "x=1 px\n", approx, "output.txt").summary, /differs outside the approximated numbers/);
  assert.match(compareOutput("1\n2\n", "1\n", approx, "output.txt").summary, /has 2 lines where 1 were expected/);
  // max_relative alone: |a - b| <= max(|a|, |b|) * max_relative, epsilon f64::EPSILON.
  const relative = readTestToml("num_ticks = 1\n[approximations]\nbare_numbers = true\nmax_relative = 0.01").at(0).options.approximations;
  assert.equal(compareOutput("1000\n", "1009\n", relative, "o"), null);
  assert.notEqual(compareOutput("1000\n", "1011\n", relative, "o"), null);
});

test("images: outliers are channels beyond the tolerance, more than max_outliers fails", () => {
  const picture = (rgba) => ({ width: 2, height: 1, rgba: Buffer.from(rgba) });
  const a = picture([10, 10, 10, 255, 0, 0, 0, 255]);
  const b = picture([13, 10, 10, 255, 0, 0, 9, 255]);
  assert.equal(compareImages(a, b, [{ tolerance: 9, max_outliers: 0 }]).failed, null);
  const judged = compareImages(a, b, [{ tolerance: 3, max_outliers: 0 }]);
  assert.deepEqual([judged.outliers, judged.maxDifference], [1, 9]);
  assert.equal(compareImages(a, b, [{ tolerance: 2, max_outliers: 2 }]).failed, null);
  assert.match(compareImages(a, { width: 1, height: 1, rgba: Buffer.from([0, 0, 0, 255]) }, []).error, /Expected = 1x1, actual = 2x1/);
});
