// Two examples side by side, one pointer, one clock.

import { EXAMPLES, bookSegLength, compareUrl, exampleTitle, exampleUrl, figureLabel, findExample } from "/web/examples.js";
import { el, query, showFailure } from "./dom.js";
import { checkQuery, shown } from "/web/parameters.js";
import { createControls } from "./controls.js";
import { segmentEnd } from "./geometry.js";
import { createMovieView } from "./movie-view.js";
import { mirrorPointer } from "./pointer-mirror.js";
import { formatNumber } from "./segment-table.js";
import { showSource } from "./source.js";
import { createTransport, pageClock } from "./transport.js";

const DEFAULT_PAIR = { a: "ch14_07", b: "ch14_09" };

function picker(id, label, selected, onChange) {
  const select = el("select", { id, "aria-label": label }, EXAMPLES.map((example) =>
    el("option", { value: example.name, selected: example.name === selected }, `${example.name} — ${exampleTitle(example)}`)));
  select.addEventListener("change", () => onChange(select.value));
  return select;
}

// How close each chain's tip comes to the pointer: the number that tells the two methods apart.
function tipReadout(probe, length) {
  const first = probe?.segments?.[0];
  if (!first) return "";
  const tip = segmentEnd(first, length);
  const miss = Math.hypot(tip.x - probe.mouseX, tip.y - probe.mouseY);
  return `tip (${formatNumber(tip.x, 1)}, ${formatNumber(tip.y, 1)}) · ${formatNumber(miss, 1)} px from the pointer`;
}

function column(example, side) {
  const tableSlot = el("div", { class: "table-scroll", tabindex: "0", role: "region", "aria-label": `Segments of ${example.name}` });
  const view = createMovieView(example, { tableContainer: tableSlot, capturePointer: true, segLength: bookSegLength(example) });
  // Not live: it changes every frame (the table is announced on a pause or a step instead).
  const frame = el("output", { class: "frame", id: `frame-${side}`, "aria-live": "off", text: "frame –" });
  const tip = el("p", { class: "tip muted", id: `tip-${side}` });
  const node = el("section", { class: "compare-column", id: `column-${side}` },
    el("h2", {}, el("a", { href: exampleUrl(example.name) }, exampleTitle(example))),
    el("p", { class: "meta" }, el("span", { class: "tag", text: example.name }), ` ${example.figure ? figureLabel(example) : "no figure"} · `, frame),
    view.stage, tip,
    el("details", { class: "panel", open: true }, el("summary", { text: "Segments" }), tableSlot),
    ...sourcePanels(example));
  view.onProbe((probe) => {
    frame.textContent = `frame ${probe.frame}`;
    tip.textContent = tipReadout(probe, bookSegLength(example));
  });
  return { view, node };
}

// The code of an example, fetched and highlighted the first time the reader opens it: Frame 1,
// the listing as the book prints it, and the class file the build compiles.
function sourcePanels(example) {
  return [["frame", "Frame 1"], ["class", `${example.className}.as`]].map(([view, label]) => {
    const body = el("div", { class: "compare-source" });
    const panel = el("details", { class: "panel", "data-view": view }, el("summary", { text: label }), body);
    panel.addEventListener("toggle", () => {
      if (panel.open && !body.dataset.loaded) {
        body.dataset.loaded = "yes";
        showSource(body, example, view);
      }
    });
    return panel;
  });
}

function renderToggles(container, views) {
  const layers = [["joints", "joints"], ["targets", "targets"], ["circle", "reach circle"], ["pointer", "pointer"]];
  container.replaceChildren(el("span", { class: "group-label", text: "Overlays" }), ...layers.map(([name, label]) => {
    const box = el("input", { type: "checkbox", id: `overlay-${name}`, checked: name !== "targets" });
    const apply = () => views.forEach((view) => view.overlay.setLayer(name, box.checked));
    box.addEventListener("change", apply);
    apply();
    return el("label", {}, box, label);
  }));
}

async function main() {
  const names = { a: query("a") ?? DEFAULT_PAIR.a, b: query("b") ?? DEFAULT_PAIR.b };
  const examples = [findExample(names.a), findExample(names.b)];
  const app = document.getElementById("app");
  const unknown = [names.a, names.b].filter((name, index) => !examples[index]);
  if (unknown.length) {
    showFailure(app, `No example named ${unknown.map((name) => JSON.stringify(shown(name))).join(" or ")}`,
      `Known examples: ${EXAMPLES.map((example) => example.name).join(", ")}.`);
    return;
  }
  // The view takes no parameters: a name it does not read, or a or b given twice, is said above it.
  const { notices } = checkQuery([], location.search, { pageKeys: ["a", "b"], owner: "the side-by-side view", listed: ["a", "b"] });
  document.querySelector(".compare-bar").after(el("ul", { id: "page-notices", class: "notices", role: "status",
    hidden: notices.length === 0 }, notices.map((text) => el("li", { text }))));
  pageClock();
  document.title = `${names.a} ↔ ${names.b} · Chapter 14`;
  document.getElementById("pickers").replaceChildren(
    picker("pick-a", "First movie", names.a, (a) => { location.href = compareUrl(a, names.b); }),
    el("span", { text: "↔", "aria-hidden": "true" }),
    picker("pick-b", "Second movie", names.b, (b) => { location.href = compareUrl(names.a, b); }));
  const columns = [column(examples[0], "a"), column(examples[1], "b")];
  const views = columns.map(({ view }) => view);
  document.getElementById("columns").replaceChildren(...columns.map(({ node }) => node));
  renderToggles(document.getElementById("overlay-toggles"), views);
  mirrorPointer(views, () => { if (!transport.playing) transport.refreshAll(); });

  const transport = createTransport(views);
  const controls = createControls(document.getElementById("controls"), {
    // A screen reader hears the table's reading where the reader stopped: on a pause and each step.
    onToggle: async () => {
      const playing = await transport.toggle();
      controls.setPlaying(playing);
      if (!playing) views.forEach((shown) => shown.announce());
    },
    onStep: async () => { await transport.step(); controls.setPlaying(false); views.forEach((shown) => shown.announce()); },
    onRestart: () => start(),
  });
  const frameCounter = document.getElementById("frame-counter");
  frameCounter.hidden = true;

  async function start() {
    controls.setEnabled(false);
    transport.play();
    const results = await Promise.allSettled(views.map((view) => view.load()));
    if (results.some((result) => result.status === "fulfilled")) controls.setEnabled(true);
    else controls.setRetryOnly();
    controls.setPlaying(transport.playing);
  }
  window.teachAlong = { examples, views, transport };
  await start();
}

main();
