// The code column, as Flash 8's Actions panel with Test Movie: the code in an editor, one tab a
// view of it (an example's Frame 1 and its class file), Test Movie (button, Ctrl/Cmd+Enter), the
// compiler's messages, Book's code, the reader's edit of each view kept in the browser with an
// "edited" marker and a view of what changed against the book, Copy link, the downloads, and the
// compile time and size of the last tested movie.

import { el } from "./dom.js";
import { countLines } from "./book-lines.js";
import { download } from "./downloads.js";
import { createEditor } from "./editor.js";
import { loadEdit, saveEdit } from "./edits.js";
import { parseMessage, rangeOf } from "./mtasc-messages.js";
import { ShareError, fragmentOf } from "./share.js";
import { createTabs } from "./tabs.js";
import { NEEDS_PLAY, testMovie, testMovieAvailable } from "./test-movie.js";

// The value the code gives segLength (`var segLength:Number = 100;`), which the overlays draw with.
function declaredSegLength(text) {
  const match = /^\s*var\s+segLength\s*(?::\s*Number\s*)?=\s*(\d+(?:\.\d+)?)\s*;/m.exec(text);
  return match ? Number(match[1]) : null;
}

const kilobytes = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;

function legendOf(view) {
  const book = countLines(view.lineKinds, "book");
  const carried = countLines(view.lineKinds, "from");
  return [
    book > 0 ? [el("span", { class: "swatch book" }), `${book} lines of the book's listing`] : view.noBook,
    carried > 0 ? [el("span", { class: "swatch from" }), "carried over from an earlier file"] : null,
  ];
}

// views: [{ id, label, title, fileName (in as2c's messages), downloadName, book (its text as the
//   book has it), lineKinds (book, from or null a line), editKey (where its edit is kept),
//   target (what Test Movie compiles it as: "ch14_07", "ch14_07/frame"), href?, noBook }]
// selected: the view shown first. linked: { view, text } opened from a link (kept only when the
// reader says so). swfName: the name Download SWF gives the tested movie. resetLabel: the button
// that puts the code back.
// onMovie(swfBytes, { segLength }) loads a compiled movie and resolves once it plays; onTestStart()
// may return a function to call when no new movie comes (the page may hold the movie meanwhile);
// runs as the reader presses Test Movie; onView(id) when the reader picks another view.
export async function createCodePanel(container, { views, selected = views[0].id, linked = null, swfName, tabsLabel,
  resetLabel = "Book's code", onMovie, onTestStart = () => {}, onView = () => {} }) {
  const canCompile = await testMovieAvailable();
  const byId = Object.fromEntries(views.map((view) => [view.id, view]));
  let current = byId[linked?.view] ?? byId[selected] ?? views[0];
  let fromLink = linked && byId[linked.view] ? linked.view : null;
  let lastSwf = null;

  const testButton = el("button", { type: "button", id: "test-movie", class: "primary", text: "Test Movie",
    title: "Compile this code and play it (Ctrl+Enter, ⌘+Enter on a Mac)", disabled: !canCompile, onclick: () => run() });
  const bookButton = el("button", { type: "button", id: "book-code", text: resetLabel, title: "Put back the code as committed",
    onclick: () => { editorOf(current).setText(current.book); showMessages([]); editorOf(current).focus(); } });
  const changesButton = el("button", { type: "button", id: "show-changes", text: "Changes against the book", "aria-pressed": "false",
    onclick: () => {
      const shown = changesButton.getAttribute("aria-pressed") !== "true";
      changesButton.setAttribute("aria-pressed", String(shown));
      editorOf(current).showChanges(shown);
    } });
  const linkButton = el("button", { type: "button", id: "copy-link", text: "Copy link", title: "A link that opens this edit", onclick: () => copyLink() });
  const swfButton = el("button", { type: "button", id: "download-swf", text: "Download SWF", disabled: true,
    title: "Save the movie Test Movie made last", onclick: () => lastSwf && download(`${swfName}.swf`, lastSwf, "application/x-shockwave-flash") });
  const asButton = el("button", { type: "button", id: "download-as", text: "Download .as", title: "Save the code shown",
    onclick: () => download(current.downloadName, editorOf(current).text(), "text/plain;charset=utf-8") });
  const edited = el("span", { class: "edited-marker", id: "edited-marker", text: "edited", title: "This code differs from the book's; your edit is kept in this browser" });
  const fileLink = el("a");
  const legend = el("span", { class: "legend" });
  const status = el("output", { class: "test-status", id: "test-status", "aria-live": "polite",
    text: canCompile ? "" : NEEDS_PLAY });
  const shareStatus = el("p", { class: "share-status", id: "share-status", role: "status" });
  const keepButton = el("button", { type: "button", id: "keep-edit", text: "Keep this edit", onclick: () => keepLinked() });
  const linkNotice = el("p", { class: "link-notice", id: "link-notice", hidden: true },
    "Opened from a link: this edit is not kept in this browser, and your own is left as it was, until you ", keepButton, ".");
  const messageList = el("ul", { class: "compiler-messages" });
  const alert = el("div", { class: "compiler-alert", id: "compiler-messages", role: "alert" }, messageList);
  const panelId = "code-view";
  const editorSlot = el("div", { class: "editor-slot", id: panelId, role: views.length > 1 ? "tabpanel" : null });
  const tabs = views.length > 1
    ? createTabs(views.map(({ id, label, title }) => ({ id, label, title })), { label: tabsLabel, panelId, selected: current.id, onSelect: (id) => show(byId[id]) })
    : null;

  container.replaceChildren(...[
    tabs?.list,
    el("div", { class: "source-head" }, el("span", { class: "file" }, fileLink, " ", edited), legend),
    el("div", { class: "editor-bar" }, testButton, bookButton, changesButton, status),
    el("div", { class: "editor-bar share-bar" }, linkButton, swfButton, asButton, shareStatus),
    linkNotice,
    alert,
    editorSlot].filter(Boolean));

  // One editor a view, made when it is first shown: each keeps its own text and undo history.
  const editors = new Map();
  function editorOf(view) {
    if (!editors.has(view.id)) {
      const slot = el("div", { class: "editor-view", "data-view": view.id });
      editorSlot.append(slot);
      const initial = fromLink === view.id ? linked.text : loadEdit(view.editKey) ?? view.book;
      editors.set(view.id, { slot, editor: createEditor(slot, {
        doc: initial, original: view.book, lineKinds: view.lineKinds, label: `ActionScript source: ${view.label}`,
        onChange: (text) => { markEdited(view, text); if (fromLink !== view.id) saveEdit(view.editKey, text, view.book); },
        onTestMovie: () => run(),
      }) });
      if (view.scrollToLine) editors.get(view.id).editor.scrollToLine(view.scrollToLine);
    }
    return editors.get(view.id).editor;
  }

  function markEdited(view, text) {
    if (view !== current) return;
    edited.hidden = text === view.book;
    container.dataset.edited = String(text !== view.book);
  }

  function show(view) {
    current = view;
    const editor = editorOf(view);
    for (const [id, { slot }] of editors) slot.hidden = id !== view.id;
    tabs?.select(view.id);
    container.dataset.view = view.id;
    if (view.href) Object.assign(fileLink, { href: view.href, textContent: view.href.slice(1) });
    else fileLink.replaceChildren(el("span", { class: "file-name", text: view.fileName }));
    legend.replaceChildren(...legendOf(view).flat().filter(Boolean));
    container.dataset.bookLines = String(countLines(view.lineKinds, "book"));
    container.dataset.carriedLines = String(countLines(view.lineKinds, "from"));
    changesButton.setAttribute("aria-pressed", "false");
    linkNotice.hidden = fromLink !== view.id;
    markEdited(view, editor.text());
    showMessages([]);
    onView(view.id);
  }

  function showMessages(lines) {
    const parsed = lines.map(parseMessage);
    messageList.replaceChildren(...parsed.map((entry) => el("li", { class: entry.severity, text: entry.text })));
    const editor = editorOf(current);
    const docLines = editor.text().split("\n");
    editor.showDiagnostics(parsed.flatMap((entry) => {
      const range = rangeOf(entry, current.fileName, docLines);
      return range ? [{ from: range.from, to: range.to, severity: entry.severity, message: entry.message }] : [];
    }));
  }

  function keepLinked() {
    const view = byId[fromLink];
    fromLink = null;
    linkNotice.hidden = true;
    saveEdit(view.editKey, editorOf(view).text(), view.book);
    shareStatus.textContent = "The link's edit is kept in this browser.";
    history.replaceState(null, "", location.pathname + location.search);
  }

  async function copyLink() {
    let url;
    try {
      url = `${location.origin}${location.pathname}${location.search}${await fragmentOf(current.id, editorOf(current).text())}`;
    } catch (error) {
      shareStatus.textContent = error instanceof ShareError ? `Not copied: ${error.message}.` : `Not copied: ${error.message}`;
      container.dataset.link = "";
      return;
    }
    container.dataset.link = url;
    try {
      await navigator.clipboard.writeText(url);
      shareStatus.textContent = `Link copied (${url.length} characters).`;
    } catch {
      shareStatus.replaceChildren("The browser did not let the page copy; copy the link by hand: ",
        el("input", { type: "text", readonly: true, class: "link-text", value: url, "aria-label": "Link to this edit", onfocus: (event) => event.target.select() }));
    }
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
    // Date.now: the page's performance.now is the manual clock's (web/lib/clock.js).
    const pressed = Date.now();
    const view = current;
    const text = editorOf(view).text();
    status.textContent = "Compiling…";
    container.dataset.testState = "compiling";
    try {
      const resume = onTestStart() ?? (() => {});
      const result = await testMovie(view.target, text);
      if (result.error) {
        messageList.replaceChildren(el("li", { class: "error", text: `Test Movie: ${result.error}` }));
        status.textContent = "not compiled";
        container.dataset.testState = "failed";
        resume();
        return;
      }
      showMessages(result.messages ?? []);
      if (!result.ok) {
        status.textContent = `not compiled (${result.compileMs} ms): the movie before keeps playing`;
        container.dataset.testState = "rejected";
        resume();
        return;
      }
      await onMovie(result.swf, { segLength: declaredSegLength(text), view: view.id });
      const playingAt = Date.now();
      const playingMs = playingAt - pressed;
      lastSwf = result.swf;
      swfButton.disabled = false;
      status.textContent = `compiled in ${result.compileMs} ms · ${kilobytes(result.size)} SWF · playing ${playingMs} ms after Test Movie`;
      container.dataset.testState = "playing";
      window.teachAlong.lastTest = { compileMs: result.compileMs, size: result.size, playingMs, playingAt, view: view.id };
    } catch (error) {
      messageList.replaceChildren(el("li", { class: "error", text: `Test Movie: ${error.message}` }));
      status.textContent = "the tested movie did not start";
      container.dataset.testState = "failed";
    } finally {
      running = false;
      testButton.disabled = false;
    }
  }

  show(current);
  return { get editor() { return editorOf(current); }, run, get view() { return current.id; }, select: (id) => show(byId[id]), views: byId };
}
