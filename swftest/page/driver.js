// The runner's side in the page: added as a module to web/test-harness.html (which installs the
// manual clock and the pointer), it plays one test at a time in the worker's one page, as Ruffle's
// runner plays it (ruffle-rs/ruffle tests/framework/src/runner.rs TestRunner::tick): a tick, then
// the fscommands the movie sent in it, then that tick's events of input.json, then the captures due.
//
//   await swfTest.open({ url, width, height, config, timeoutMs })  -> { ok, error, stage }
//   swfTest.run({ ticks, tickMs, batches, captureTicks, budgetMs })
//     -> { state: "capture", captures: [{name | tick, pixels}] }  a picture is due: compare, then run again
//     -> { state: "running" }                                    budgetMs used up: run again
//     -> { state: "done", output, ticks, quit, errors }
// startMovie, not loadMovie: the runner has read test.swf already, and a second fetch would only cost.
import { startMovie } from "/web/lib/movie.js";

const { clock, pointer } = window.harness;
const stageElement = document.getElementById("stage");
// A tick is given a hair more than its time, as movie.js stepTime is: Ruffle runs a frame once the
// time given adds up to a frame (core/src/player.rs Player::tick), and the clock's sums of
// fractional milliseconds may land a rounding error short of it. 1e-6 ms a tick would need a
// million ticks to add up to one millisecond.
const TICK_MARGIN_MS = 1e-6;

let test = null;

// Ruffle's runner is built with core's `deterministic` feature (core/src/locale.rs): the date is
// always 2001-02-03 04:05:06 in Nepal (UTC+5:45, no summer time). The page's time zone is set to
// Nepal's by browser-pool.js; here the date the movie reads (chrono's Utc::now, which is `new Date()` in the
// browser) is that moment. The runner's own waits keep the real time.
const RealDate = Date;
const realNow = RealDate.now;
const MOCK_DATE_MS = RealDate.UTC(2001, 1, 2, 22, 20, 6);
window.Date = class extends RealDate {
  constructor(...args) {
    if (args.length) super(...args);
    else super(MOCK_DATE_MS);
  }
  static now() {
    return MOCK_DATE_MS;
  }
};

// Ruffle stops a script that runs longer than maxExecutionDuration by the clock the page gives it,
// which the manual clock holds still for the whole tick: a script that never ends would never be
// stopped. Once a tick has taken WATCHDOG_MS of real time, the time it takes goes on the clock (and
// stays there for the rest of the movie), so Ruffle's own timeout stops it; a tick quicker than that,
// every tick of a movie that does not hang, sees the manual clock alone.
const WATCHDOG_MS = 3000;
const manualNow = performance.now;
let tickStarted = null;
let lost = 0;
performance.now = () => {
  if (tickStarted !== null) {
    const spent = realNow() - tickStarted;
    if (spent > WATCHDOG_MS) lost = Math.max(lost, spent);
  }
  return manualNow() + lost;
};

// Ruffle's runner finishes the movie's loads after every tick (runner.rs: executor.run()); the web
// player's loads are fetches, answered between tasks. The fetches under way are counted, so that a
// tick with one waits for it (and for Ruffle to take the answer) before the next tick.
let fetching = 0;
const realFetch = window.fetch.bind(window);
window.fetch = (...args) => {
  fetching += 1;
  const done = () => { fetching -= 1; };
  return realFetch(...args).then((response) => {
    response.clone().arrayBuffer().then(done, done);
    return response;
  }, (error) => {
    done();
    throw error;
  });
};
// A task through a message port: setTimeout's would wait 4 ms once nested.
const nextTask = () => new Promise((resolve) => {
  const channel = new MessageChannel();
  channel.port1.onmessage = resolve;
  channel.port2.postMessage(null);
});
async function settleLoads(deadline) {
  // Ruffle starts a load from a future of its own, a few microtasks after the tick.
  for (let i = 0; i < 4; i++) await null;
  if (!fetching) return;
  while (fetching && realNow() < deadline) await nextTask();
  // Ruffle takes the answer in futures of its own: a few tasks more.
  for (let i = 0; i < 4; i++) await nextTask();
}

// Ruffle's canvas (inside the player's shadow root): where its pointer listeners are, and what a
// capture reads.
function canvasOf(player) {
  return player.shadowRoot?.querySelector("canvas") ?? null;
}

async function open({ url, width, height, config, timeoutMs }) {
  // As harness.open does: the movie before removed, the clock at 0, the storage empty.
  test?.movie.destroy();
  window.harness.movie?.destroy();
  window.harness.movie = null;
  test = null;
  localStorage.clear();
  sessionStorage.clear();
  lost = 0;
  clock.pause();
  clock.reset();
  pointer.reset();
  const output = [];
  const fsCommands = [];
  try {
    // Relative URLs from the movie's own folder, as Ruffle's runner resolves them (a browser
    // plugin would resolve them from the page).
    const base = new URL(".", new URL(url, location.href)).href;
    const movie = await startMovie(stageElement, url, {
      width: width ?? 550, height: height ?? 400, waitForProbe: false, timeoutMs, config: { base, ...config },
      onTrace: (line) => output.push(line),
    });
    const ruffle = movie.player.ruffle();
    ruffle.addFSCommandHandler((command, args) => {
      fsCommands.push({ command: String(command), args: String(args ?? "") });
    });
    const metadata = ruffle.metadata ?? {};
    // player_options.viewport_dimensions, else the movie's own stage size (options/player.rs).
    if (width === undefined) {
      movie.player.style.width = `${metadata.width}px`;
      movie.player.style.height = `${metadata.height}px`;
    }
    test = {
      movie, output, fsCommands, tick: 0, quit: false, batch: 0,
      input: { clipboard: "", modifiers: { shiftKey: false, ctrlKey: false, altKey: false }, buttons: 0, at: { x: 0, y: 0 } },
    };
    return {
      ok: true,
      stage: { width: metadata.width, height: metadata.height, frameRate: metadata.frameRate, swfVersion: metadata.swfVersion, isActionScript3: metadata.isActionScript3 },
      renderer: rendererName(movie.player),
    };
  } catch (error) {
    return { ok: false, error: error.message };
  }
}

function rendererName(player) {
  const canvas = canvasOf(player);
  if (!canvas) return "unknown";
  // A canvas that already has a context answers only for that kind.
  if (canvas.getContext("2d")) return "canvas";
  if (canvas.getContext("webgl2") || canvas.getContext("webgl")) return "webgl";
  return "webgpu";
}

// One tick's worth of input.json events (the input-format injector's next(): up to a Wait).
function inject(events) {
  for (const event of events) injectOne(event);
}

function stagePoint([x, y]) {
  const rect = canvasOf(test.movie.player).getBoundingClientRect();
  return { clientX: rect.left + x, clientY: rect.top + y };
}

const BUTTONS = { Left: [0, 1], Middle: [1, 4], Right: [2, 2] };

function pointerEvent(type, at, button) {
  const canvas = canvasOf(test.movie.player);
  const { ctrlKey, shiftKey, altKey } = test.input.modifiers;
  canvas.dispatchEvent(new PointerEvent(type, {
    pointerId: 1, pointerType: "mouse", isPrimary: true, button, buttons: test.input.buttons,
    ...at, ctrlKey, shiftKey, altKey, bubbles: true, cancelable: true, composed: true, view: window,
  }));
}

function keyEvent(type, key, extra = {}) {
  const { ctrlKey, shiftKey, altKey } = test.input.modifiers;
  window.dispatchEvent(new KeyboardEvent(type, { ...key, ctrlKey, shiftKey, altKey, ...extra, bubbles: true, cancelable: true }));
}

// The player takes keys only while it has focus (web/src/lib.rs: keydown checks has_focus).
function focusPlayer() {
  if (!test.movie.player.contains(document.activeElement) && document.activeElement !== test.movie.player) {
    test.movie.player.focus();
  }
}

const MODIFIERS = { LeftShift: "shiftKey", RightShift: "shiftKey", LeftControl: "ctrlKey", RightControl: "ctrlKey", LeftAlt: "altKey" };

function injectOne(event) {
  const { input } = test;
  switch (event.type) {
    case "MouseMove": {
      const at = stagePoint(event.pos);
      input.at = at;
      pointer.move(at.clientX, at.clientY);
      if (event.assert_cursor) {
        const cursor = cursorName(getComputedStyle(canvasOf(test.movie.player)).cursor);
        if (cursor !== event.assert_cursor) {
          throw new Error(`Mouse cursor assertion failed at position [${event.pos}]: expected ${event.assert_cursor}, actual ${cursor}`);
        }
      }
      return;
    }
    case "MouseDown": {
      const [button, bit] = BUTTONS[event.btn];
      input.buttons |= bit;
      pointerEvent("pointerdown", stagePoint(event.pos), button);
      return;
    }
    case "MouseUp": {
      const [button, bit] = BUTTONS[event.btn];
      input.buttons &= ~bit;
      pointerEvent("pointerup", stagePoint(event.pos), button);
      return;
    }
    case "MouseWheel": {
      // web/src/lib.rs: Lines(-deltaY) for DOM_DELTA_LINE, Pixels(-deltaY) for DOM_DELTA_PIXEL.
      const lines = event.lines !== undefined && event.lines !== null;
      canvasOf(test.movie.player).dispatchEvent(new WheelEvent("wheel", {
        deltaY: -(lines ? event.lines : event.pixels), deltaMode: lines ? WheelEvent.DOM_DELTA_LINE : WheelEvent.DOM_DELTA_PIXEL,
        ...input.at, bubbles: true, cancelable: true, composed: true,
      }));
      return;
    }
    case "KeyDown":
      focusPlayer();
      keyEvent("keydown", event.web);
      if (MODIFIERS[event.key]) input.modifiers[MODIFIERS[event.key]] = true;
      return;
    case "KeyUp":
      focusPlayer();
      if (MODIFIERS[event.key]) input.modifiers[MODIFIERS[event.key]] = false;
      keyEvent("keyup", event.web);
      return;
    case "TextInput":
    case "TextControl":
      focusPlayer();
      if (event.web.paste) {
        const clipboardData = new DataTransfer();
        clipboardData.setData("text/plain", input.clipboard);
        window.dispatchEvent(new ClipboardEvent("paste", { clipboardData, bubbles: true, cancelable: true }));
      } else {
        keyEvent("keydown", event.web, event.web.modifiers);
        keyEvent("keyup", event.web, event.web.modifiers);
      }
      return;
    case "SetClipboardText":
      input.clipboard = event.text;
      return;
    case "FocusGained":
      test.movie.player.focus();
      return;
    case "FocusLost":
      test.movie.player.blur();
      document.activeElement?.blur?.();
      return;
    default:
      throw new Error(`input.json: ${event.type} is not played on the web`);
  }
}

function cursorName(css) {
  return { pointer: "Hand", text: "IBeam", grab: "Grab" }[css] ?? "Arrow";
}

// The picture on Ruffle's canvas, as RGBA bytes in base64, read in the task that drew it (a WebGL
// canvas keeps its drawing buffer only until the page is composited).
function capture() {
  const canvas = canvasOf(test.movie.player);
  const copy = new OffscreenCanvas(canvas.width, canvas.height);
  const context = copy.getContext("2d");
  context.drawImage(canvas, 0, 0);
  const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
  let text = "";
  for (let i = 0; i < data.length; i += 0x8000) text += String.fromCharCode(...data.subarray(i, i + 0x8000));
  return { width: canvas.width, height: canvas.height, rgba: btoa(text) };
}

async function run({ ticks, tickMs, batches, captureTicks, budgetMs }) {
  // Real time (performance.now is the manual clock's).
  const began = realNow();
  const captures = [];
  while (test.tick < ticks && !test.quit) {
    tickStarted = realNow();
    clock.advance(tickMs + TICK_MARGIN_MS);
    tickStarted = null;
    test.tick += 1;
    await settleLoads(began + budgetMs);
    // runner.rs test(): the fscommands first ("quit" ends the run after this tick) ...
    for (const { command, args } of test.fsCommands.splice(0)) {
      if (command === "quit") test.quit = true;
      else if (command === "captureImage") captures.push({ name: args, picture: capture() });
    }
    // ... then this tick's input, then a render (Ruffle's runner renders after every tick; here the
    // player renders from the next animation frame, which a tick of no time gives) ...
    const events = batches[test.batch] ?? [];
    test.batch += 1;
    if (events.length) {
      inject(events);
      clock.advance(0);
    }
    // ... then the picture for this tick number.
    if (captureTicks.includes(test.tick)) captures.push({ tick: test.tick, picture: capture() });
    if (captures.length) return { state: "capture", captures, tick: test.tick };
    if (realNow() - began > budgetMs) return { state: "running", tick: test.tick };
  }
  return { state: "done", output: test.output.slice(), ticks: test.tick, quit: test.quit, picture: null };
}

function lastPicture() {
  return capture();
}

window.swfTest = { open, run, lastPicture };
