// The chapter's text and its listings, for the tests that hold as2/ to it. The text is not part
// of the repository; it sits beside the clone (../shared/book/), or wherever CH14_BOOK says.
// Without it those tests are skipped, saying why, except under CI, where the text is always laid
// beside the clone and its absence is a failure.
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";

export const root = new URL("../..", import.meta.url).pathname;
export const bookPath = process.env.CH14_BOOK || join(root, "..", "shared", "book", "chapter14-inverse-kinematics.txt");
export const skip = !existsSync(bookPath) && !process.env.CI
  ? `the chapter's text is not at ${bookPath} (set CH14_BOOK to its path)`
  : false;

// Each listing (a block between ``` fences) as its lines, trailing spaces cut; empty ones left out.
export function rawListings() {
  const text = readFileSync(bookPath, "utf8");
  const listings = [];
  let current = null;
  for (const line of text.split("\n")) {
    if (line.trim().startsWith("```")) {
      if (current) {
        listings.push(current);
        current = null;
      } else {
        current = [];
      }
    } else if (current) {
      current.push(line.trimEnd());
    }
  }
  return listings.filter((listing) => listing.some((line) => line !== ""));
}

// Does `region` read as listings[b] from line k onward, continuing into the next
// listings across page breaks? same(b, line, regionLine) compares a line of listings[b] with one of the region.
function matchesFrom(region, listings, b, k, same) {
  let r = 0;
  while (r < region.length) {
    if (b >= listings.length) return false;
    const listing = listings[b];
    if (k < listing.length && same(b, listing[k], region[r])) {
      r++;
      k++;
    } else if (k === listing.length - 1 && listing[k].trim() === "}") {
      k++; // the closing brace a page break repeats, end of the first part
    } else if (k >= listing.length) {
      b++;
      k = 0;
      if (b < listings.length && listings[b][0].trim() === "}" && region[r].trim() !== "}") k = 1;
    } else {
      return false;
    }
  }
  return true;
}

export function regionInBook(region, listings, same = (b, line, regionLine) => line === regionLine) {
  for (let b = 0; b < listings.length; b++)
    for (let k = 0; k < listings[b].length; k++) if (matchesFrom(region, listings, b, k, same)) return true;
  return false;
}
