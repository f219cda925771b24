// The book's code stands in as2/ word for word.
//
// Every region of an as2/ class between "// book: begin" and "// book: end" must be a
// run of the chapter's listings, line for line (indentation aside). A run may cross
// from one listing into the next, as the chapter's page breaks split some listings;
// at such a break one repeated closing brace on either side is dropped, as the text
// shows (moveBall). Every listing of the chapter must in turn be found in a region,
// unless it is one of the intermediate steps or illustrations named below.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { rawListings, regionInBook, root, skip } from "./book-text.js";

const normalize = (lines) => lines.map((l) => l.trim()).filter((l) => l !== "");

function bookListings() {
  return rawListings().map(normalize);
}

function bookRegions() {
  const dir = join(root, "as2");
  const regions = [];
  for (const file of readdirSync(dir).filter((f) => f.endsWith(".as")).sort()) {
    const lines = readFileSync(join(dir, file), "utf8").split("\n");
    let start = -1;
    lines.forEach((line, i) => {
      if (line.trim() === "// book: begin") start = i;
      if (line.trim() === "// book: end") {
        assert.ok(start >= 0, `${file}:${i + 1}: "book: end" without "book: begin"`);
        regions.push({ where: `${file}:${start + 1}`, lines: normalize(lines.slice(start + 1, i)) });
        start = -1;
      }
    });
    assert.equal(start, -1, `${file}: "book: begin" without "book: end"`);
  }
  return regions;
}

const containsRun = (hay, needle) => {
  for (let i = 0; i + needle.length <= hay.length; i++)
    if (needle.every((l, j) => hay[i + j] === l)) return true;
  return false;
};

function listingInRegions(listing, regions) {
  const trimmed = [listing];
  if (listing.at(-1) === "}") trimmed.push(listing.slice(0, -1));
  if (listing[0] === "}") trimmed.push(listing.slice(1));
  return trimmed.some((l) => regions.some((r) => containsRun(r.lines, l)));
}

// Listings that are steps on the way to a file, or illustrations, not a file's code:
// each is named by its first line and a line that tells it apart.
const NOT_A_FILE = [
  ["this.height += (this.targetHeight - this.height)/speed;", null, "Chapter 13's code on the opening page"],
  ["shape.onEnterFrame = function() {", null, "Chapter 13's code on the opening page"],
  ["var result:Object = new Object();", null, "what reach()'s return is the same as"],
  ["function onEnterFrame():Void", "var target = reach(seg0, _xmouse, _ymouse);", "ch14_08 before it reaches for the ball"],
  ["var dx:Number = tx - ball._x;", "// reaction goes here", "the start of checkHit, after the page break"],
  ["B = Math.acos((a * a + c * c - b * b) / (2 * a * c));", null, "the formula in ActionScript"],
  ["A = Math.acos((b * b + c * c - a * a) / (2 * b * c));", null, "the chapter's formula summary"],
];

const isNamedStep = (listing, [first, marker]) =>
  listing[0] === first && (marker === null || listing.includes(marker));

test("every book region in as2/ is the book's text, line for line", { skip }, () => {
  const listings = bookListings();
  const regions = bookRegions();
  assert.ok(regions.length >= 12, `expected at least 12 book regions, found ${regions.length}`);
  for (const region of regions) {
    assert.ok(regionInBook(region.lines, listings), `${region.where}: this region is not in the book as written`);
  }
});

test("every listing of the chapter stands in as2/, except the named steps", { skip }, () => {
  const listings = bookListings();
  const regions = bookRegions();
  const missing = [];
  for (const listing of listings) {
    if (listingInRegions(listing, regions)) continue;
    if (NOT_A_FILE.some((step) => isNamedStep(listing, step))) continue;
    missing.push(listing.slice(0, 3).join(" / "));
  }
  assert.deepEqual(missing, [], "listings of the book found in no as2/ class");
});

test("the checker rejects a changed statement", { skip }, () => {
  const listings = bookListings();
  const [region] = bookRegions().filter((r) => r.where.startsWith("Ch14_03.as"));
  const changed = region.lines.map((l) => l.replace("segLength;", "segLength * 1;"));
  assert.ok(regionInBook(region.lines, listings));
  assert.ok(!regionInBook(changed, listings));
});

test("each named step is a listing of the chapter that no file holds", { skip }, () => {
  const listings = bookListings();
  const regions = bookRegions();
  for (const step of NOT_A_FILE) {
    const unplaced = listings.filter((l) => isNamedStep(l, step) && !listingInRegions(l, regions));
    assert.ok(unplaced.length > 0, `named step "${step[0]}" (${step[2]}) names no listing left out of as2/`);
  }
});
