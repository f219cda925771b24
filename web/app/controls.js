// Transport controls: play/pause, step one frame, restart, and the frame counter.

import { el, setText } from "./dom.js";
import { createTransport } from "./transport.js";

export function createControls(container, { onToggle, onStep, onRestart }) {
  const toggle = el("button", { type: "button", id: "play-pause", onclick: () => onToggle() });
  const step = el("button", { type: "button", id: "step", title: "Step one frame (→)", text: "Step ▸|", onclick: () => onStep() });
  const restart = el("button", { type: "button", id: "restart", title: "Restart (R)", text: "Restart ↺", onclick: () => onRestart() });
  const counter = el("output", { id: "frame-counter", "aria-live": "off", text: "frame –" });
  container.replaceChildren(toggle, step, restart, counter);

  document.addEventListener("keydown", (event) => {
    // Keys typed into a field or the code editor are the reader's text, not commands.
    if (event.target.closest?.("input, textarea, select, [contenteditable]")) return;
    // Space on a focused button or summary is that control's own (WCAG 2.1.1: Step by keyboard is
    // Tab to it and Space or Enter), not play/pause.
    if (event.key === " " && event.target.closest?.("button, summary")) return;
    if (event.key === " ") { event.preventDefault(); onToggle(); }
    else if (event.key === "ArrowRight") { event.preventDefault(); onStep(); }
    else if (event.key === "r" || event.key === "R") onRestart();
  });

  function setPlaying(playing) {
    toggle.textContent = playing ? "Pause ❚❚" : "Play ▶";
    toggle.title = "Play / pause (space)";
    toggle.setAttribute("aria-pressed", String(playing));
  }

  function setFrame(text) {
    setText(counter, text);
  }

  function setEnabled(enabled) {
    for (const button of [toggle, step, restart]) button.disabled = !enabled;
  }

  // After a failed load only a retry makes sense.
  function setRetryOnly() {
    setEnabled(false);
    restart.disabled = false;
  }

  setPlaying(false);
  return { setPlaying, setFrame, setEnabled, setRetryOnly };
}

// One movie's transport and its controls, as the example and New movie pages have them.
// → { transport, controls }
export function createMovieControls(container, view, { onRestart }) {
  const transport = createTransport([view], {
    onFrame: ([probe]) => { if (probe) controls.setFrame(`frame ${probe.frame}`); },
    onStepError: (error) => controls.setFrame(`step failed: ${error.message}`),
  });
  const controls = createControls(container, {
    // A screen reader hears the table's reading where the reader stopped: on a pause and each step.
    onToggle: async () => {
      const playing = await transport.toggle();
      controls.setPlaying(playing);
      if (!playing) view.announce();
    },
    onStep: async () => { await transport.step(); controls.setPlaying(false); view.announce(); },
    onRestart,
  });
  return { transport, controls };
}
