// Frame 1 (web/frame-code.js) is the book's listing as printed: derived from each class in as2/,
// never retyped, its book lines at the chapter's own indentation.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { EXAMPLES } from "../../web/examples.js";
import { FrameCodeError, frameCodeOf } from "../../web/frame-code.js";
import { classifyLines } from "../../web/app/book-lines.js";
import { rawListings, regionInBook, root, skip } from "./book-text.js";

const classText = (example) => readFileSync(join(root, "as2", `${example.className}.as`), "utf8");
const nonBlank = (lines) => lines.filter((line) => line.trim() !== "");
const dedent = (line) => line.replace(/^ {4}/, "");

// The class's book regions, each as its lines without the class's indentation.
function bookRegionsOf(text) {
  const lines = text.split("\n");
  const kinds = classifyLines(lines);
  const regions = [];
  kinds.forEach((kind, i) => {
    if (kind === "book" && kinds[i - 1] !== "book") regions.push({ line: i + 1, lines: [] });
    if (kind === "book") regions.at(-1).lines.push(dedent(lines[i]));
  });
  return regions;
}

// Listings whose second part, after a page break, the text gives without its indentation: both
// law-of-cosines listings go on at column 0 after "(-2 * a * b));". They are compared trimmed.
const INDENTATION_LOST = ["(-2 * a * b));"];
const lost = (listing) => INDENTATION_LOST.includes(listing.find((line) => line.trim() !== "").trim());

function listingsWithLoss() {
  const listings = rawListings().map(nonBlank);
  const lossy = new Set(listings.flatMap((listing, b) => (lost(listing) ? [b] : [])));
  const same = (b, line, regionLine) => (lossy.has(b) ? line.trim() === regionLine.trim() : line === regionLine);
  return { listings, lossy, same };
}

const BOOK_EXAMPLES = EXAMPLES.filter((example) => !example.beyond && example.name !== "ch14_05");

test("every example's Frame 1 derives from its class", () => {
  for (const example of EXAMPLES) {
    const { text, kinds } = frameCodeOf(classText(example), `${example.className}.as`);
    assert.ok(text.trim().length > 0, `${example.name}: Frame 1 is empty`);
    assert.equal(kinds.length, text.split("\n").length - 1, `${example.name}: one kind a line`);
    assert.doesNotMatch(text, /^\s*class\s|static function main|IkProbe|\/\/\s*(book|from)\b.*:\s*(begin|end)/m, `${example.name}: the wrapper is left in Frame 1`);
    assert.doesNotMatch(text, /^var seg\d+:MovieClip;$/m, `${example.name}: a stage instance is declared in Frame 1`);
  }
});

test("for the book's examples Frame 1 is the book's lines and those carried over, nothing else", () => {
  for (const example of BOOK_EXAMPLES) {
    const { text, kinds } = frameCodeOf(classText(example), `${example.className}.as`);
    const other = text.split("\n").filter((line, i) => line.trim() !== "" && kinds[i] === null);
    assert.deepEqual(other, [], `${example.name}: lines in Frame 1 that are neither the book's nor carried over`);
    const book = text.split("\n").filter((line, i) => kinds[i] === "book");
    assert.deepEqual(nonBlank(book), nonBlank(bookRegionsOf(classText(example)).flatMap((region) => region.lines)),
      `${example.name}: Frame 1's book lines are the class's, unwrapped, in its order`);
  }
});

test("ch14_05, for which the book prints no listing, calls its init() from the frame as its main did", () => {
  const ch14_05 = EXAMPLES.find((example) => example.name === "ch14_05");
  const { text } = frameCodeOf(classText(ch14_05), "Ch14_05.as");
  assert.match(text, /\n\ninit\(\);\n$/);
});

test("Frame 1's book lines stand in the chapter at its indentation", { skip }, () => {
  const { listings, same } = listingsWithLoss();
  for (const example of BOOK_EXAMPLES) {
    for (const region of bookRegionsOf(classText(example))) {
      assert.ok(regionInBook(nonBlank(region.lines), listings, same),
        `${example.className}.as:${region.line}: this region, unwrapped, is not in the book at the book's indentation`);
    }
  }
});

test("each listing compared without its indentation has lost it in the text", { skip }, () => {
  const { listings, lossy } = listingsWithLoss();
  assert.equal(lossy.size, 2, "the two law-of-cosines listings after their page break");
  for (const b of lossy) assert.ok(listings[b].some((line) => /^\S/.test(line) && line !== "}"), `listing ${b} keeps its indentation`);
});

test("the indentation check rejects a line moved left", { skip }, () => {
  const { listings, same } = listingsWithLoss();
  const [region] = bookRegionsOf(classText(EXAMPLES.find((example) => example.name === "ch14_03")));
  assert.ok(regionInBook(nonBlank(region.lines), listings, same));
  const moved = nonBlank(region.lines).map((line) => line.replace(/^ {4}drag\(seg1/, "drag(seg1"));
  assert.ok(!regionInBook(moved, listings, same));
});

test("a main that does what a timeline cannot say is an error naming its line", () => {
  const text = "class A extends MovieClip\n{\n    static function main(mc:MovieClip):Void\n    {\n        mc.__proto__ = A.prototype;\n        _root.x = 1;\n    }\n}\n";
  assert.throws(() => frameCodeOf(text, "A.as"), (error) => error instanceof FrameCodeError && error.message === "A.as:6: main does something the timeline cannot say: _root.x = 1;");
  assert.throws(() => frameCodeOf("var x = 1;\n", "B.as"), /^FrameCodeError: B.as: no class line$/);
});
