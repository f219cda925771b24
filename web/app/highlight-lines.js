// Splits highlighted HTML into one HTML string per source line. A highlighter's spans may run across
// line breaks (block comments, strings), so every line reopens the spans still open at its start and
// closes them at its end; each line is then well-formed on its own.

const TAG = /<\/?span[^>]*>/g;

export function splitHighlightedLines(html) {
  const lines = [];
  const open = [];
  let current = "";
  let last = 0;
  const pushText = (text) => {
    const parts = text.split("\n");
    parts.forEach((part, index) => {
      if (index > 0) {
        lines.push(current + "</span>".repeat(open.length));
        current = open.join("");
      }
      current += part;
    });
  };
  for (const match of html.matchAll(TAG)) {
    pushText(html.slice(last, match.index));
    const tag = match[0];
    if (tag.startsWith("</")) open.pop(); else open.push(tag);
    current += tag;
    last = match.index + tag.length;
  }
  pushText(html.slice(last));
  lines.push(current + "</span>".repeat(open.length));
  return lines;
}
