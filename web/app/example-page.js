// The teach-along page for one example: movie, controls, overlays, parameters, live table, code.

import { EXAMPLES, bookSegLength, exampleIndex, exampleTitle, exampleUrl, figureLabel, findExample } from "/web/examples.js";
import { el, query, showFailure } from "./dom.js";
import { createMovieControls } from "./controls.js";
import { overlaysFor } from "./geometry.js";
import { STYLE } from "./overlay.js";
import { createMovieView } from "./movie-view.js";
import { createParamsForm, flashvarsFor, searchWith } from "./params.js";
import { checkQuery, checkValue, shown } from "/web/parameters.js";
import { DEFAULT_TIMEOUT_MS } from "./stage.js";
import { createCodePanel } from "./code-panel.js";
import { VIEW_IDS, exampleViews } from "./example-views.js";
import { editFromFragment } from "./share.js";
import { TESTED_SCRIPT_SECONDS, sayScriptTimeouts } from "./script-limit.js";
import { createOutput } from "./output.js";
import { pageClock } from "./transport.js";

// The page's own options in its URL, beside name= and the example's parameters.
const PAGE_KEYS = ["name", "paused", "timeout", "view"];
// The code's view shown first: ?view=frame or ?view=class, else the one the reader chose last.
const DEFAULT_VIEW = "frame";
const VIEW_KEY = "ch14.view";
// ?timeout=ms: how long a load (the movie, the class's source) may take before the page says it
// failed (the tests shorten it).
const TIMEOUT_OPTION = { name: "timeout", kind: "integer", min: 100, max: 120000, default: DEFAULT_TIMEOUT_MS,
  defaultOf: "the page's" };

const OVERLAY_LAYERS = [
  { name: "joints", label: "joints", color: STYLE.joint },
  { name: "targets", label: "target points (tx, ty)", color: STYLE.target },
  { name: "circle", label: "reach circle of the base", color: STYLE.circle },
  { name: "pointer", label: "pointer as the movie sees it", color: STYLE.pointer },
];

function renderHeader(example) {
  const index = exampleIndex(example.name);
  const previous = EXAMPLES[index - 1];
  const next = EXAMPLES[index + 1];
  document.title = `${exampleTitle(example)} · ${example.name} · Chapter 14`;
  document.getElementById("nav").replaceChildren(
    previous ? el("a", { href: exampleUrl(previous.name), rel: "prev", text: `← ${previous.name}` }) : el("span"),
    el("span", { class: "muted", text: `${index + 1} / ${EXAMPLES.length}` }),
    next ? el("a", { href: exampleUrl(next.name), rel: "next", text: `${next.name} →` }) : el("span"),
  );
  document.getElementById("heading").replaceChildren(
    el("h1", {}, exampleTitle(example)),
    el("p", { class: "meta" },
      el("span", { class: "tag", text: example.name }), " ",
      el("span", { text: example.beyond
        ? `${example.part} · this project's answer, not the book's code`
        : `${example.part} · ${example.figure ? figureLabel(example) : "no figure in the book"}` })),
    el("p", { class: "description", text: example.description }),
    ...(example.explanation ?? []).map((text) => el("p", { class: "explanation", text })),
  );
}

function renderOverlayToggles(container, example, view) {
  const meaningful = overlaysFor(example.kind);
  const boxes = OVERLAY_LAYERS.map(({ name, label: plain, color }) => {
    const label = name === "targets" && example.kind === "cosines" ? "target point and side c" : plain;
    const available = meaningful[name] ?? true;
    const box = el("input", { type: "checkbox", id: `overlay-${name}`, "data-layer": name,
      checked: available && view.overlay.layers[name], disabled: !available });
    view.overlay.setLayer(name, box.checked);
    box.addEventListener("change", () => view.overlay.setLayer(name, box.checked));
    return el("label", { class: available ? "" : "unavailable",
      title: available ? "" : example.kind === "drag" ? "a dragged chain has no fixed base and no tx, ty" : "not drawn for this movie" },
    box, el("span", { class: "dot", style: `background:${color}` }), label);
  });
  container.replaceChildren(el("span", { class: "group-label", text: "Overlays" }), ...boxes);
}

// The segment length the movie runs with, for the overlays: the FlashVar when the reader set one,
// else the class's own (as the tested class declares it, after Test Movie), else the book's.
function lengthFor(example, values, classLength) {
  const book = bookSegLength(example);
  if (values.segLength !== undefined && values.segLength !== book) return values.segLength;
  return classLength ?? book;
}

// The example's parameters and the page's timeout from the URL, with a notice for each value not
// taken as given. sourceTimeoutMs is set only when the URL asks: else the source keeps its own.
function readUrl(example) {
  const { values, notices } = checkQuery(example.params, location.search, { pageKeys: PAGE_KEYS, owner: example.name });
  const timeoutText = query("timeout");
  const timeout = timeoutText === null ? { value: TIMEOUT_OPTION.default, notice: null } : checkValue(TIMEOUT_OPTION, timeoutText);
  return { values, timeoutMs: timeout.value, sourceTimeoutMs: timeoutText === null ? undefined : timeout.value,
    notices: timeout.notice ? [...notices, timeout.notice] : notices };
}

// While Test Movie compiles, the movie playing holds still, so the page's one thread is free for the
// answer; it plays on if no new movie comes.
function holdWhileCompiling(transport) {
  if (!transport.playing) return () => {};
  pageClock().pause();
  return () => transport.play();
}

function storedView() {
  try { return localStorage.getItem(VIEW_KEY); } catch { return null; }
}

function storeView(id) {
  try { localStorage.setItem(VIEW_KEY, id); } catch { /* the choice lives until the page closes */ }
}

// The view to show first, with a notice when the URL names none of them.
function firstView(notices) {
  const asked = query("view");
  if (asked !== null && !VIEW_IDS.includes(asked)) {
    notices.push(`view ${JSON.stringify(shown(asked))} is not a view of the code (it has ${VIEW_IDS.join(", ")}): ignored`);
  }
  return [asked, storedView(), DEFAULT_VIEW].find((id) => VIEW_IDS.includes(id));
}

// The values the playing movie uses for the example's parameters, or null when it cannot tell.
function playingValues(view, params) {
  const names = params.map((param) => param.name);
  const found = names.length ? view.movie?.readValues?.(names) : null;
  return found ? Object.fromEntries(names.map((name, i) => [name, found[i]])) : null;
}

async function main() {
  const example = findExample(query("name"));
  const app = document.getElementById("app");
  if (!example) {
    const names = EXAMPLES.map((entry) => entry.name).join(", ");
    showFailure(app, `No example named ${JSON.stringify(shown(query("name") ?? ""))}`, `Known examples: ${names}.`);
    return;
  }
  pageClock();
  renderHeader(example);
  const view = createMovieView(example, { tableContainer: document.getElementById("segment-table") });
  document.getElementById("stage-slot").replaceChildren(view.stage);
  sayScriptTimeouts(view);
  renderOverlayToggles(document.getElementById("overlay-toggles"), example, view);
  const output = createOutput(document.getElementById("output-slot"));
  // The movie Test Movie made last (a blob: URL), played instead of swf/<name>.swf from then on.
  let testedUrl = null;
  let testedSwf = null;
  let testedSegLength = null;

  const url = readUrl(example);
  let values = url.values;
  const { transport, controls } = createMovieControls(document.getElementById("controls"), view, { onRestart: () => start() });

  // Loads the movie (the tested one once there is one); rejects when it does not start, which Test
  // Movie tells the reader.
  async function load(playing) {
    controls.setEnabled(false);
    controls.setFrame("frame –");
    output.clear();
    if (playing) transport.play(); else await transport.pause();
    try {
      await view.load({ flashvars: flashvarsFor(example.params, values), timeoutMs: url.timeoutMs,
        length: lengthFor(example, values, testedSegLength), url: testedUrl ?? undefined, data: testedSwf,
        maxExecutionSeconds: testedSwf ? TESTED_SCRIPT_SECONDS : undefined, onTrace: (line) => output.append(line) });
      controls.setEnabled(true);
      controls.setPlaying(transport.playing);
      await transport.refreshAll();
      showPlaying();
    } catch (error) {
      controls.setFrame("not loaded");
      controls.setRetryOnly();
      throw error;
    }
  }
  // Restarting keeps the movie playing or paused as it was; ?paused=1 opens it paused on its first frame.
  // The stage itself shows why a movie did not start.
  const start = (playing = transport.playing) => load(playing).catch(() => {});

  // Test Movie: the new SWF replaces the movie, played as Flash 8 played a tested movie, from its start.
  async function playTested(swf, { segLength = null } = {}) {
    const previous = testedUrl;
    testedSegLength = segLength;
    testedUrl = URL.createObjectURL(new Blob([swf], { type: "application/x-shockwave-flash" }));
    testedSwf = swf;
    if (previous) URL.revokeObjectURL(previous);
    await load(true);
  }

  // The form shows what the movie uses, and says so when a value applied was not taken.
  let applied = null;
  function showPlaying() {
    const found = playingValues(view, example.params);
    form.showPlaying(found);
    if (!found || !applied) return;
    form.say(example.params.filter((param) => applied[param.name] !== param.default && found[param.name] !== applied[param.name])
      .map((param) => `${param.name}: the movie uses ${found[param.name]}, not the ${applied[param.name]} applied (its code sets it after FlashVars arrive)`));
    applied = null;
  }
  const view0 = firstView(url.notices);
  const form = createParamsForm(document.getElementById("params-slot"), example.params, values, url.notices, (next) => {
    values = next;
    applied = next;
    history.replaceState(null, "", searchWith(example.params, values, location.search) + location.hash);
    start();
  });
  // A handle for the browser console and the page's tests: the live views and the transport.
  window.teachAlong = { example, views: [view], transport, output };
  openCode(example, { selected: view0, fetchTimeoutMs: url.sourceTimeoutMs, onMovie: playTested,
    onTestStart: () => { output.clear(); return holdWhileCompiling(transport); } })
    .then((code) => { window.teachAlong.code = code; });
  await start(!["1", "true", "yes"].includes(query("paused") ?? ""));
}

// The code column: both views of the example's code, and an edit from the link's fragment.
async function openCode(example, { selected, fetchTimeoutMs, onMovie, onTestStart }) {
  const container = document.getElementById("source");
  const url = `as2/${example.className}.as`;
  container.replaceChildren(el("p", { class: "muted", text: `Loading ${url}…` }));
  let views;
  try {
    views = await exampleViews(example, fetchTimeoutMs);
  } catch (error) {
    showFailure(container, `Could not show ${url}`, error.message);
    return null;
  }
  const linked = await editFromFragment(location.hash, VIEW_IDS);
  const code = await createCodePanel(container, { views, selected, linked: linked?.error ? null : linked, swfName: example.name,
    tabsLabel: "Views of the code", onMovie, onTestStart, onView: storeView });
  if (linked?.error) container.prepend(el("p", { class: "link-error", id: "link-error", role: "alert", text: linked.error }));
  return code;
}

// A link pasted into the page's own tab changes only the fragment: the page opens it as a new one.
window.addEventListener("hashchange", () => { if (location.hash) location.reload(); });

main();
