// The New movie page: a blank Flash 8 document (web/new-movie.js), an empty Frame 1 editor, the
// stage's instances chosen in a small form, Test Movie, the movie, its Output and its segments.

import { NEW_MOVIE, STAGE_CHOICES, findStageChoice } from "/web/new-movie.js";
import { FRAME_FILE } from "/web/frame-code.js";
import { shown } from "/web/parameters.js";
import { el, query } from "./dom.js";
import { createCodePanel } from "./code-panel.js";
import { createMovieControls } from "./controls.js";
import { createMovieView } from "./movie-view.js";
import { createOutput } from "./output.js";
import { editFromFragment } from "./share.js";
import { TESTED_SCRIPT_SECONDS, sayScriptTimeouts } from "./script-limit.js";
import { pageClock } from "./transport.js";

// The stage's overlays: joints only (the document knows nothing of what the code will do).
const DOCUMENT = { name: NEW_MOVIE.name, kind: "drag" };

function stageForm(container, selected, onChange) {
  const radios = STAGE_CHOICES.map((choice) => el("label", { class: "stage-choice" },
    el("input", { type: "radio", name: "stage", value: choice.id, checked: choice.id === selected.id,
      onchange: () => onChange(findStageChoice(choice.id)) }),
    choice.label));
  container.replaceChildren(el("fieldset", {},
    el("legend", { text: "On stage before frame 1 runs" }), radios,
    el("p", { class: "muted small", text: "Instances placed as in the example named; the next Test Movie uses the stage chosen." })));
}

async function main() {
  pageClock();
  const notices = [];
  const asked = query("stage");
  let stage = findStageChoice(asked ?? "empty");
  if (!stage) {
    notices.push(`stage ${JSON.stringify(shown(asked))} is not one of the page's (${STAGE_CHOICES.map((choice) => choice.id).join(", ")}): using empty`);
    stage = findStageChoice("empty");
  }
  const view = createMovieView(DOCUMENT, { tableContainer: document.getElementById("segment-table") });
  document.getElementById("stage-slot").replaceChildren(view.stage);
  view.say("Type frame 1's code and press Test Movie.");
  sayScriptTimeouts(view);
  const output = createOutput(document.getElementById("output-slot"));
  let testedUrl = null;
  let testedSwf = null;

  const { transport, controls } = createMovieControls(document.getElementById("controls"), view,
    { onRestart: () => testedUrl && load().catch(() => {}) });
  controls.setEnabled(false);

  async function load() {
    controls.setEnabled(false);
    output.clear();
    transport.play();
    try {
      await view.load({ url: testedUrl, data: testedSwf, maxExecutionSeconds: TESTED_SCRIPT_SECONDS, onTrace: (line) => output.append(line) });
      controls.setEnabled(true);
      controls.setPlaying(transport.playing);
      await transport.refreshAll();
    } catch (error) {
      controls.setFrame("not loaded");
      controls.setRetryOnly();
      throw error;
    }
  }

  async function playTested(swf) {
    const previous = testedUrl;
    testedUrl = URL.createObjectURL(new Blob([swf], { type: "application/x-shockwave-flash" }));
    testedSwf = swf;
    if (previous) URL.revokeObjectURL(previous);
    await load();
  }

  const frame = { id: "frame", label: "Frame 1", title: "Frame 1 of the main timeline", fileName: FRAME_FILE,
    downloadName: `${NEW_MOVIE.name}_frame1.as`, book: "", lineKinds: [], editKey: `${NEW_MOVIE.name}.frame1`,
    target: `new-movie/${stage.id}`, noBook: "your own code" };
  stageForm(document.getElementById("stage-form"), stage, (choice) => {
    stage = choice;
    frame.target = `new-movie/${choice.id}`;
    const search = new URLSearchParams(location.search);
    if (choice.id === "empty") search.delete("stage"); else search.set("stage", choice.id);
    history.replaceState(null, "", `${location.pathname}${search.size ? `?${search}` : ""}${location.hash}`);
  });

  window.teachAlong = { example: DOCUMENT, views: [view], transport, output };
  const linked = await editFromFragment(location.hash, ["frame"]);
  const code = await createCodePanel(document.getElementById("source"), {
    views: [frame], linked: linked?.error ? null : linked, swfName: NEW_MOVIE.name, resetLabel: "Clear",
    onMovie: playTested, onTestStart: () => output.clear() });
  window.teachAlong.code = code;
  for (const text of [...notices, ...(linked?.error ? [linked.error] : [])]) {
    document.getElementById("source").prepend(el("p", { class: "link-error", role: "alert", text }));
  }
}

// A link pasted into the page's own tab changes only the fragment: the page opens it as a new one.
window.addEventListener("hashchange", () => { if (location.hash) location.reload(); });

main();
