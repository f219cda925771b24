// MTASC's message lines, read for the editor's marks (web/app/mtasc-messages.js).
import { test } from "node:test";
import assert from "node:assert/strict";
import { parseMessage, rangeOf } from "../../web/app/mtasc-messages.js";

const LINES = ["class A", "{", "    var x:Number = 60 +;", "}"];

test("an error with characters: its line, its columns (from 0, end excluded), an error", () => {
  const parsed = parseMessage("A.as:3: characters 23-24 : parse error Unexpected ;");
  assert.deepEqual(parsed, { text: "A.as:3: characters 23-24 : parse error Unexpected ;", file: "A.as", line: 3, endLine: 3,
    from: 23, to: 24, severity: "error", message: "parse error Unexpected ;" });
  const range = rangeOf(parsed, "A.as", LINES);
  const offset = "class A\n{\n".length;
  assert.deepEqual(range, { from: offset + 23, to: offset + 24, line: 3 });
  assert.equal(LINES.join("\n").slice(range.from, range.to), ";");
});

test("a warning is a warning", () => {
  assert.equal(parseMessage("A.as:3: characters 8-9 : Warning Local variable i used outside of the block declaring it").severity, "warning");
});

test("a range over lines marks those lines whole", () => {
  const parsed = parseMessage("src/A.as:2: lines 2-3 : type error x");
  assert.equal(parsed.file, "src/A.as");
  const range = rangeOf(parsed, "A.as", LINES);
  assert.equal(LINES.join("\n").slice(range.from, range.to), "{\n    var x:Number = 60 +;");
});

test("another file's message, or a line without a place, marks nothing and is kept whole", () => {
  assert.equal(rangeOf(parseMessage("IkProbe.as:3: characters 1-2 : type error x"), "A.as", LINES), null);
  const plain = parseMessage("as2c stopped with exit code 3 and printed nothing");
  assert.equal(plain.line, null);
  assert.equal(plain.text, "as2c stopped with exit code 3 and printed nothing");
  assert.equal(rangeOf(plain, "A.as", LINES), null);
});

test("positions past the end of the line or the file stay inside the document", () => {
  const range = rangeOf(parseMessage("A.as:9: characters 40-99 : parse error Unexpected end of file"), "A.as", LINES);
  assert.deepEqual(range, { from: LINES.join("\n").length, to: LINES.join("\n").length, line: 4 });
});
