// The two views of an example's code: Frame 1, the book's listing as printed (derived from the
// class by web/frame-code.js), and the class file as as2/ has it.

import { classifyLines } from "./book-lines.js";
import { FRAME_FILE, frameCodeOf } from "/web/frame-code.js";
import { fetchWithin } from "./dom.js";

export const VIEW_IDS = ["frame", "class"];

export function sourceUrl(className) {
  return `/as2/${className}.as`;
}

async function fetchSource(url, timeoutMs) {
  const response = await fetchWithin(url, timeoutMs);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`.trim());
  return response.text();
}

// The first line worth showing in a class: a few lines above its first book or carried line.
function firstMarkedLine(kinds) {
  const first = kinds.findIndex((kind) => kind === "book" || kind === "from");
  return first >= 0 ? Math.max(1, first + 1 - 3) : null;
}

export async function exampleViews(example, fetchTimeoutMs) {
  const url = sourceUrl(example.className);
  const classText = (await fetchSource(url, fetchTimeoutMs)).replace(/\r\n?/g, "\n");
  const frame = frameCodeOf(classText, `${example.className}.as`);
  const classKinds = classifyLines(classText.split("\n"));
  const noBook = example.beyond ? "this project's code, not the book's" : "no book listing for this file";
  return [
    { id: "frame", label: "Frame 1", title: "The code as the book prints it, typed on frame 1 of the main timeline",
      fileName: FRAME_FILE, downloadName: `${example.name}_frame1.as`, book: frame.text, lineKinds: frame.kinds,
      editKey: `${example.name}.frame1`, target: `${example.name}/frame`, noBook },
    { id: "class", label: "Class file", title: `${example.className}.as: the class the build compiles`, href: url,
      fileName: `${example.className}.as`, downloadName: `${example.className}.as`, book: classText, lineKinds: classKinds,
      editKey: example.name, target: example.name, noBook: "no book listing marked in this file", scrollToLine: firstMarkedLine(classKinds) },
  ];
}
