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
import { existsSync, readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";

const root = new URL("../..", import.meta.url).pathname;
// The chapter's text is not part of the repository; it sits beside it (../shared/book/),
// or wherever CH14_BOOK says. Without it these tests are skipped, saying why, except
// under CI, where the text is always laid beside the clone and its absence is a failure.
const bookPath = process.env.CH14_BOOK || join(root, "..", "shared", "book", "chapter14-inverse-kinematics.txt");
const skip = !existsSync(bookPath) && !process.env.CI
  ? `the chapter's text is not at ${bookPath} (set CH14_BOOK to its path)`
  : false;

const normalize = (lines) => lines.map((l) => l.trim()).filter((l) => l !== "");

function bookListings() {
  const text = readFileSync(bookPath, "utf8");
  const listings = [];
  let current = null;
  for (const line of text.split("\n")) {
    if (line.trim().startsWith("```")) {
      if (current) {
        listings.push(normalize(current));
        current = null;
      } else {
        current = [];
      }
    } else if (current) {
      current.push(line);
    }
  }
  return listings.filter((l) => l.length > 0);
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

// Does `region` read as listings[b] from line k onward, continuing into the next
// listings across page breaks?
function matchesFrom(region, listings, b, k) {
  let r = 0;
  while (r < region.length) {
    if (b >= listings.length) return false;
    const listing = listings[b];
    if (k < listing.length && listing[k] === region[r]) {
      r++;
      k++;
    } else if (k === listing.length - 1 && listing[k] === "}") {
      k++; // the closing brace a page break repeats, end of the first part
    } else if (k >= listing.length) {
      b++;
      k = 0;
      if (b < listings.length && listings[b][0] === "}" && region[r] !== "}") k = 1;
    } else {
      return false;
    }
  }
  return true;
}

function regionInBook(region, listings) {
  for (let b = 0; b < listings.length; b++)
    for (let k = 0; k < listings[b].length; k++) if (matchesFrom(region, listings, b, k)) return true;
  return false;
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
