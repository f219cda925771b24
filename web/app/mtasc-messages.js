// Reads MTASC's message lines, which as2c prints the same way:
//   Ch14_07.as:27: characters 12-13 : type error Unknown variable segLen
//   Ch14_07.as:12: lines 12-15 : parse error …          (a range over several lines)
//   Ch14_07.as:28: characters 12-13 : Warning Local variable i used outside of the block declaring it
// Characters count from 0 at the line's start, the end excluded. A line in no such form is kept
// whole, as a message without a place.

const POSITIONED = /^(.+?):(\d+): (?:characters (\d+)-(\d+)|lines (\d+)-(\d+)) : (.*)$/;

// → { text, file, line, endLine, from, to, severity: "error" | "warning", message } (file … to are
//   null for a line without a place)
export function parseMessage(text) {
  const match = POSITIONED.exec(text);
  if (!match) return { text, file: null, line: null, endLine: null, from: null, to: null, severity: "error", message: text };
  const [, file, line, from, to, startLine, endLine, message] = match;
  const severity = /^Warning\b/.test(message) ? "warning" : "error";
  if (from !== undefined) {
    return { text, file, line: Number(line), endLine: Number(line), from: Number(from), to: Number(to), severity, message };
  }
  return { text, file, line: Number(startLine), endLine: Number(endLine), from: null, to: null, severity, message };
}

// The editor range a message marks in a document of lines (1-based line numbers); the whole line
// when the message gives lines rather than characters; null when it names another file or no place.
export function rangeOf(parsed, fileName, lines) {
  if (parsed.line === null || parsed.file.replace(/^.*\//, "") !== fileName) return null;
  const clampLine = (n) => Math.min(Math.max(n, 1), lines.length);
  const offsetOf = (n) => lines.slice(0, clampLine(n) - 1).reduce((sum, line) => sum + line.length + 1, 0);
  const startLine = clampLine(parsed.line);
  const start = offsetOf(startLine);
  if (parsed.from === null) {
    const endLine = clampLine(parsed.endLine);
    return { from: start, to: offsetOf(endLine) + lines[endLine - 1].length, line: startLine };
  }
  const length = lines[startLine - 1].length;
  const from = start + Math.min(parsed.from, length);
  const to = start + Math.min(Math.max(parsed.to, parsed.from), length);
  return { from, to: Math.max(to, from), line: startLine };
}
