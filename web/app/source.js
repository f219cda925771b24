// The code panel: fetches as2/<Class>.as, highlights it as ActionScript and marks the book's lines.

import { el, showFailure } from "./dom.js";
import { loadHighlighter } from "./hljs.js";
import { classifyLines, countBookLines } from "./book-lines.js";
import { splitHighlightedLines } from "./highlight-lines.js";

export function sourceUrl(className) {
  return `/as2/${className}.as`;
}

async function fetchSource(url) {
  let response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new Error(`${url}: ${error.message}`);
  }
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`.trim());
  return response.text();
}

function renderLines(htmlLines, classes) {
  const rows = htmlLines.map((html, index) => {
    const kind = classes[index];
    const code = el("code");
    code.innerHTML = html || " ";
    return el("div", {
      class: `line${kind ? ` line-${kind}` : ""}`,
      "data-line": index + 1,
    }, el("span", { class: "ln", "aria-hidden": "true", text: index + 1 }), code);
  });
  return el("pre", { class: "hljs source-lines" }, rows);
}

export async function showSource(container, className) {
  const url = sourceUrl(className);
  container.replaceChildren(el("p", { class: "muted", text: `Loading ${url.slice(1)}…` }));
  try {
    const [text, hljs] = await Promise.all([fetchSource(url), loadHighlighter()]);
    const normalized = text.replace(/\r\n?/g, "\n").replace(/\n$/, "");
    const { value } = hljs.highlight(normalized, { language: "actionscript" });
    const classes = classifyLines(normalized.split("\n"));
    const bookLines = countBookLines(classes);
    const note = bookLines > 0
      ? `${bookLines} lines marked as the book's listing`
      : "no book markers in this file: nothing marked";
    container.replaceChildren(
      el("div", { class: "source-head" },
        el("a", { href: url, text: url.slice(1) }),
        el("span", { class: "muted", text: note })),
      renderLines(splitHighlightedLines(value), classes),
    );
    container.dataset.bookLines = String(bookLines);
  } catch (error) {
    showFailure(container, `Could not show ${url.slice(1)}`, error.message);
  }
}
