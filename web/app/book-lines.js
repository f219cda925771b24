// Finds the lines of an AS2 file that are the book's listing, from `// book: begin` / `// book: end`
// comments. Tolerant on purpose: spacing and case may vary, an unclosed begin runs to the end of the
// file, a stray end is ignored, and a file without markers simply has no marked lines.

const MARKER = /^\s*\/\/\s*book\s*:\s*(begin|end)\b/i;

export function markerOf(line) {
  const match = MARKER.exec(line);
  return match ? match[1].toLowerCase() : null;
}

// Returns one entry per line: "begin" / "end" for marker lines, "book" inside a block, null outside.
export function classifyLines(lines) {
  let inside = false;
  return lines.map((line) => {
    const marker = markerOf(line);
    if (marker === "begin") { inside = true; return "begin"; }
    if (marker === "end") { const was = inside; inside = false; return was ? "end" : null; }
    return inside ? "book" : null;
  });
}

export function countBookLines(classes) {
  return classes.filter((kind) => kind === "book").length;
}
