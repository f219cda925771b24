// Finds the lines of an AS2 file that are the book's listing, from `// book: begin` / `// book: end`
// comments, and the lines carried over from an earlier example, from `// from ch14_0N…: begin` /
// `// from ch14_0N: end`. Tolerant on purpose: spacing and case may vary, an unclosed begin runs to
// the end of the file, a stray end is ignored, and a file without markers has no marked lines.

const BOOK_MARKER = /^\s*\/\/\s*book\s*:\s*(begin|end)\b/i;
const FROM_MARKER = /^\s*\/\/\s*from\s+(\w+)[^:]*:\s*(begin|end)\b/i;

// → { region: "book" | "from", edge: "begin" | "end", source? } or null
export function markerOf(line) {
  const book = BOOK_MARKER.exec(line);
  if (book) return { region: "book", edge: book[1].toLowerCase() };
  const from = FROM_MARKER.exec(line);
  if (from) return { region: "from", edge: from[2].toLowerCase(), source: from[1] };
  return null;
}

// One entry per line: "marker" for a marker line, "book" or "from" inside a region, null outside.
export function classifyLines(lines) {
  let region = null;
  return lines.map((line) => {
    const marker = markerOf(line);
    if (marker?.edge === "begin") { region = marker.region; return "marker"; }
    if (marker?.edge === "end" && marker.region === region) { region = null; return "marker"; }
    return region;
  });
}

export function countLines(classes, kind) {
  return classes.filter((entry) => entry === kind).length;
}
