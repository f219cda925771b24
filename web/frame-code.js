// Frame 1 as the book prints it, derived from an example's class file (as2/<Class>.as): the class's
// members unwrapped to the timeline, as the reader typed them on frame 1 of a Flash 8 document.
//
// - The class line, its braces and the header comment go; each member loses one level (4 spaces)
//   of indentation, so the book's lines stand at the book's indentation.
// - The instances the FLA puts on stage (`var seg0:MovieClip;`, no value) go with the comment
//   above them: on the timeline they are the stage's, not variables.
// - `static function main` goes with its comment. What it does besides making the timeline an
//   instance of the class and starting the probe (`mc.init();`) becomes a statement at the end of
//   the frame (`init();`): the probe itself comes with the compile (-main), not in the listing.
// - The `// book:` and `// from …:` marker lines go; which lines were the book's and which were
//   carried over is kept beside the text, one kind a line.
// For the book's examples what is left is the book's lines and the lines carried over from an
// earlier listing, nothing else (tests/unit/frame-code.test.js checks it, and checks them against
// the chapter's text at its indentation).

import { classifyLines, markerOf } from "./app/book-lines.js";

// The name frame code has in as2c's messages, the editor's markers and the server's folder.
export const FRAME_FILE = "frame1.as";
const INDENT = "    ";
const CLASS_LINE = /^\s*(?:dynamic\s+)?class\s+(\w+)/;
const STAGE_INSTANCE = /^\s*var\s+\w+\s*:\s*MovieClip\s*;\s*$/;
const MAIN = /^\s*static\s+function\s+main\s*\(\s*(\w+)/;
const COMMENT = /^\s*(\/\/|\/\*|\*)/;

export class FrameCodeError extends Error {
  name = "FrameCodeError";
}

// → { text, kinds }: kinds[i] is "book", "from" or null for line i of text.
export function frameCodeOf(classText, fileName = "the class") {
  const lines = classText.replace(/\r\n?/g, "\n").split("\n");
  const kinds = classifyLines(lines);
  const classAt = lines.findIndex((line) => CLASS_LINE.test(line));
  if (classAt < 0) throw new FrameCodeError(`${fileName}: no class line`);
  const open = lines.findIndex((line, i) => i >= classAt && line.includes("{"));
  let close = lines.length - 1;
  while (close > open && lines[close].trim() !== "}") close--;
  if (open < 0 || close <= open) throw new FrameCodeError(`${fileName}:${classAt + 1}: the class has no body in braces`);

  const kept = [];
  const calls = [];
  for (let i = open + 1; i < close; i++) {
    const line = lines[i];
    const main = MAIN.exec(line);
    if (main) {
      dropCommentAbove(kept);
      const end = mainEnd(lines, i, fileName);
      calls.push(...statementsOfMain(lines, main[1], i, end, fileName));
      i = end;
      continue;
    }
    if (markerOf(line)) continue;
    if (kinds[i] === null && STAGE_INSTANCE.test(line)) {
      dropCommentAbove(kept);
      continue;
    }
    kept.push({ text: dedent(line), kind: kinds[i] === "marker" ? null : kinds[i] });
  }
  if (calls.length) kept.push({ text: "", kind: null }, ...calls.map((text) => ({ text, kind: null })));
  const tidy = collapseBlankLines(kept);
  return { text: `${tidy.map((line) => line.text).join("\n")}\n`, kinds: tidy.map((line) => line.kind) };
}

function dedent(line) {
  return line.startsWith(INDENT) ? line.slice(INDENT.length) : line.trimStart();
}

// The comment lines right above a dropped declaration go with it.
function dropCommentAbove(kept) {
  while (kept.length && kept.at(-1).kind === null && COMMENT.test(kept.at(-1).text)) kept.pop();
}

// The line of main's closing brace: the first line after it at main's own indentation that is "}".
function mainEnd(lines, start, fileName) {
  const indent = /^\s*/.exec(lines[start])[0];
  for (let i = start + 1; i < lines.length; i++) if (lines[i] === `${indent}}`) return i;
  throw new FrameCodeError(`${fileName}:${start + 1}: main has no closing brace`);
}

// What main does beyond `mc.__proto__ = C.prototype;` and `IkProbe.watch(mc);`, as the timeline
// says it: `mc.init();` and `C(mc).init();` are `init();`.
function statementsOfMain(lines, param, start, end, fileName) {
  const own = new RegExp(`^(?:\\w+\\(${param}\\)|${param})\\.(\\w+\\(.*\\);)$`);
  const statements = [];
  for (let i = start + 1; i < end; i++) {
    const statement = lines[i].trim();
    if (statement === "" || statement === "{" || statement.startsWith("//")) continue;
    if (statement.startsWith(`${param}.__proto__ =`) || statement === `IkProbe.watch(${param});`) continue;
    const call = own.exec(statement);
    if (!call) throw new FrameCodeError(`${fileName}:${i + 1}: main does something the timeline cannot say: ${statement}`);
    statements.push(call[1]);
  }
  return statements;
}

function collapseBlankLines(lines) {
  const out = [];
  for (const line of lines) {
    const blank = line.text.trim() === "";
    if (blank && (out.length === 0 || out.at(-1).text === "")) continue;
    out.push(blank ? { text: "", kind: null } : line);
  }
  while (out.length && out.at(-1).text === "") out.pop();
  return out;
}
