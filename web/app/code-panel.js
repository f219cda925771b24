// The code column of an example page, as Flash 8's Actions panel with Test Movie: the class in an
// editor, Test Movie (button, Ctrl/Cmd+Enter), the compiler's messages, Book's code, the reader's edit
// kept in the browser with an "edited" marker and a view of what changed against the book, and the
// compile time and size of the last tested movie.

import { el, showFailure } from "./dom.js";
import { countLines, classifyLines } from "./book-lines.js";
import { createEditor } from "./editor.js";
import { loadEdit, saveEdit } from "./edits.js";
import { parseMessage, rangeOf } from "./mtasc-messages.js";
import { fetchSource, sourceUrl } from "./source.js";
import { NEEDS_PLAY, testMovie, testMovieAvailable } from "./test-movie.js";

function normalize(text) {
  return text.replace(/\r\n?/g, "\n");
}

// The value the class gives segLength (`var segLength:Number = 100;`), which the overlays draw with.
function declaredSegLength(text) {
  const match = /^\s*var\s+segLength\s*(?::\s*Number\s*)?=\s*(\d+(?:\.\d+)?)\s*;/m.exec(text);
  return match ? Number(match[1]) : null;
}

const kilobytes = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;

// onMovie(swfBytes, { segLength }) loads a compiled movie and resolves once it plays; onTestStart()
// runs as the reader presses Test Movie (the page clears its Output panel); fetchTimeoutMs, when
// given, is how long the class's source may take to arrive.
export async function createCodePanel(container, example, { onMovie, onTestStart = () => {}, fetchTimeoutMs }) {
  const url = sourceUrl(example.className);
  const fileName = `${example.className}.as`;
  container.replaceChildren(el("p", { class: "muted", text: `Loading ${url.slice(1)}…` }));
  let book;
  try {
    book = normalize(await fetchSource(url, fetchTimeoutMs));
  } catch (error) {
    showFailure(container, `Could not show ${url.slice(1)}`, error.message);
    return null;
  }
  const canCompile = await testMovieAvailable();

  const classes = classifyLines(book.split("\n"));
  const bookLines = countLines(classes, "book");
  const carried = countLines(classes, "from");
  const testButton = el("button", { type: "button", id: "test-movie", class: "primary", text: "Test Movie",
    title: "Compile this class and play it (Ctrl+Enter, ⌘+Enter on a Mac)", disabled: !canCompile, onclick: () => run() });
  const bookButton = el("button", { type: "button", id: "book-code", text: "Book's code", title: "Put back the listing as committed",
    onclick: () => { editor.setText(book); showMessages([]); editor.focus(); } });
  const changesButton = el("button", { type: "button", id: "show-changes", text: "Changes against the book", "aria-pressed": "false",
    onclick: () => {
      const shown = changesButton.getAttribute("aria-pressed") !== "true";
      changesButton.setAttribute("aria-pressed", String(shown));
      editor.showChanges(shown);
    } });
  const edited = el("span", { class: "edited-marker", id: "edited-marker", text: "edited", title: "This class differs from the book's; your edit is kept in this browser" });
  const status = el("output", { class: "test-status", id: "test-status", "aria-live": "polite",
    text: canCompile ? "" : NEEDS_PLAY });
  const messageList = el("ul", { class: "compiler-messages" });
  const alert = el("div", { class: "compiler-alert", id: "compiler-messages", role: "alert" }, messageList);
  const editorSlot = el("div", { class: "editor-slot" });

  container.replaceChildren(
    el("div", { class: "source-head" },
      el("span", { class: "file" }, el("a", { href: url, text: url.slice(1) }), " ", edited),
      el("span", { class: "legend" },
        el("span", { class: "swatch book" }), bookLines > 0 ? `${bookLines} lines of the book's listing` : "no book listing marked in this file",
        carried > 0 ? [el("span", { class: "swatch from" }), "carried over from an earlier file"] : null)),
    el("div", { class: "editor-bar" }, testButton, bookButton, changesButton, status),
    alert,
    editorSlot);
  container.dataset.bookLines = String(bookLines);
  container.dataset.carriedLines = String(carried);

  const markEdited = (text) => {
    edited.hidden = text === book;
    container.dataset.edited = String(text !== book);
  };
  const initial = loadEdit(example.name) ?? book;
  const editor = createEditor(editorSlot, {
    doc: initial,
    original: book,
    onChange: (text) => { markEdited(text); saveEdit(example.name, text, book); },
    onTestMovie: () => run(),
  });
  markEdited(initial);
  scrollToBook(editor, classes);

  function showMessages(lines) {
    const parsed = lines.map(parseMessage);
    messageList.replaceChildren(...parsed.map((entry) => el("li", { class: entry.severity, text: entry.text })));
    const docLines = editor.text().split("\n");
    editor.showDiagnostics(parsed.flatMap((entry) => {
      const range = rangeOf(entry, fileName, docLines);
      return range ? [{ from: range.from, to: range.to, severity: entry.severity, message: entry.message }] : [];
    }));
  }

  let running = false;
  async function run() {
    if (!canCompile) {
      messageList.replaceChildren(el("li", { class: "error", text: NEEDS_PLAY }));
      return;
    }
    if (running) return;
    running = true;
    testButton.disabled = true;
    const pressed = Date.now();
    status.textContent = "Compiling…";
    container.dataset.testState = "compiling";
    try {
      onTestStart();
      const result = await testMovie(example.name, editor.text());
      if (result.error) {
        messageList.replaceChildren(el("li", { class: "error", text: `Test Movie: ${result.error}` }));
        status.textContent = "not compiled";
        container.dataset.testState = "failed";
        return;
      }
      showMessages(result.messages ?? []);
      if (!result.ok) {
        status.textContent = `not compiled (${result.compileMs} ms): the movie before keeps playing`;
        container.dataset.testState = "rejected";
        return;
      }
      await onMovie(result.swf, { segLength: declaredSegLength(editor.text()) });
      const playingMs = Date.now() - pressed;
      status.textContent = `compiled in ${result.compileMs} ms · ${kilobytes(result.size)} SWF · playing ${playingMs} ms after Test Movie`;
      container.dataset.testState = "playing";
      window.teachAlong.lastTest = { compileMs: result.compileMs, size: result.size, playingMs };
    } catch (error) {
      messageList.replaceChildren(el("li", { class: "error", text: `Test Movie: ${error.message}` }));
      status.textContent = "the tested movie did not start";
      container.dataset.testState = "failed";
    } finally {
      running = false;
      testButton.disabled = false;
    }
  }

  return { editor, run, book };
}

// Opens the editor on the book's lines rather than on the file's header comment.
function scrollToBook(editor, classes) {
  const first = classes.findIndex((kind) => kind === "book" || kind === "from");
  if (first >= 0) editor.scrollToLine(Math.max(1, first + 1 - 3));
}
