// The code panel: one view of an example's code (example-views.js: the class file, or Frame 1, the
// listing as the book prints it), highlighted as ActionScript, the book's lines marked.

import { el, showFailure } from "./dom.js";
import { loadHighlighter } from "./hljs.js";
import { countLines } from "./book-lines.js";
import { splitHighlightedLines } from "./highlight-lines.js";
import { exampleViews, sourceUrl } from "./example-views.js";

function escapeHtml(text) {
  return text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

// The listing scrolls sideways in its own box: reachable by keyboard, named for a screen reader.
function renderLines(htmlLines, classes, name) {
  const rows = htmlLines.map((html, index) => {
    const kind = classes[index];
    const code = el("code");
    code.innerHTML = html || " ";
    return el("div", {
      class: `line${kind ? ` line-${kind}` : ""}`,
      "data-line": index + 1,
    }, el("span", { class: "ln", "aria-hidden": "true", text: index + 1 }), code);
  });
  return el("pre", { class: "hljs source-lines", tabindex: "0", role: "region", "aria-label": name }, rows);
}

// Opens the panel on the book's lines rather than on the file's header comment.
function scrollToFirstMarked(container) {
  const first = container.querySelector(".line-book, .line-from");
  const head = container.querySelector(".source-head");
  if (!first) return;
  const lineHeight = first.getBoundingClientRect().height || 20;
  container.scrollTop = Math.max(0, first.offsetTop - (head?.offsetHeight ?? 0) - 3 * lineHeight);
}

// viewId: "class" (the file as as2/ has it) or "frame" (its Frame 1).
export async function showSource(container, example, viewId = "class") {
  const url = sourceUrl(example.className);
  container.replaceChildren(el("p", { class: "muted", text: `Loading ${url.slice(1)}…` }));
  try {
    // Without the highlighter the code is still worth showing, plain.
    const [views, hljs] = await Promise.all([exampleViews(example), loadHighlighter().catch(() => null)]);
    const view = views.find((each) => each.id === viewId);
    const frame = view.id === "frame";
    const normalized = view.book.replace(/\n$/, "");
    const value = hljs ? hljs.highlight(normalized, { language: "actionscript" }).value : escapeHtml(normalized);
    const classes = view.lineKinds;
    const name = frame ? `${view.fileName} (Frame 1 of ${example.className})` : view.fileName;
    const bookLines = countLines(classes, "book");
    const carried = countLines(classes, "from");
    const note = bookLines > 0 ? `${bookLines} lines of the book's listing` : view.noBook;
    container.replaceChildren(
      el("div", { class: "source-head" },
        frame ? "Frame 1, from " : null, el("a", { href: url, text: url.slice(1) }),
        el("span", { class: "legend" },
          el("span", { class: "swatch book" }), note,
          carried > 0 ? [el("span", { class: "swatch from" }), "carried over from an earlier file"] : null)),
      renderLines(splitHighlightedLines(value), classes, name),
    );
    container.dataset.bookLines = String(bookLines);
    scrollToFirstMarked(container);
    container.dataset.carriedLines = String(carried);
  } catch (error) {
    showFailure(container, `Could not show ${url.slice(1)}`, error.message);
  }
}
