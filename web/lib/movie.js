// Loads a SWF into a self-hosted Ruffle player and reads the IkProbe that
// every chapter-14 movie carries (as2/IkProbe.as).
//
// API (kept stable; the teach-along page and the tests depend on it):
//
//   import { loadMovie, parseProbe } from "/web/lib/movie.js";
//   (loadMovie is checkSwf(url), then startMovie(container, url, options): a page that reports
//   the two steps apart calls them itself; either way the file is looked at once before Ruffle.)
//   const movie = await loadMovie(container, "/swf/ch14_01.swf", {
//     width: 550, height: 400,        // player size: CSS pixels, or a CSS length ("100%": the
//                                     // container's; Ruffle scales the movie to it)
//     flashvars: { numSegments: 5 },  // object or "a=1&b=2"; values reach _root as strings
//     renderer: "canvas",             // Ruffle's preferredRenderer ("canvas" unless told)
//     waitForProbe: true,             // false for SWFs without IkProbe
//     timeoutMs: 15000,               // how long Ruffle may take to start it, and the probe to register
//     config: {},                     // more of Ruffle's load options, over the ones below
//                                     // (e.g. {playerVersion: 9}; the SWF regression runner's)
//     onTrace: (line) => {},          // optional; set as soon as Ruffle allows, so
//                                     // frame 1's traces are seen too
//     data: bytes,                    // optional: the SWF itself (a Uint8Array), not fetched;
//                                     // url then only names it in messages
//     player: movie.player,           // optional: a player on the page to load it into (Ruffle
//                                     // starts a new instance in it; the element is kept)
//     maxExecutionSeconds: 15,        // how long a script may run before the player stops it
//                                     // (onScriptTimeout(listener) hears of it)
//   });
//   movie.player        the <ruffle-player> element
//   movie.frameRate     the SWF's frame rate
//   movie.hasProbe()    true once IkProbe has registered its callback
//   movie.readProbe()   snapshot {frame, mouseX, mouseY,
//                                 segments: [{x, y, rotation}, ...],
//                                 ball: {x, y, vx, vy} | null}
//   movie.readValues(names)  the timeline's value of each name, a Number each (NaN for one it
//                       has not): IkProbe's "ikProbeValues"; null for a movie built without it
//   movie.readFrame()   the snapshot's frame alone, much cheaper: IkProbe's "ikProbeFrame"
//                       (a snapshot's frame for a movie built without it)
//   movie.stepFrame(from)  (needs installManualClock() before loading) advances the
//                       manual clock until the probe's frame counter has moved by
//                       exactly one and returns the new snapshot; throws if it
//                       moved by more, or did not move after a bounded number of
//                       tries. from: the frame the movie holds, when the caller has
//                       just read it (saves a reading); read from the probe if not.
//   movie.stepTime(ms)  advances the manual clock without a probe (conformance
//                       SWFs); returns the number of animation callbacks run.
//   movie.onTrace(cb)   cb(line) for every trace() of the movie.
//   movie.destroy()     removes the player.
//
// loadMovie rejects with a message naming the file when the file can't be
// fetched or isn't a SWF (a SwfFileError, from checkSwf), or Ruffle doesn't start it in time.
//
// Probe array (IkProbe.snapshot, via ExternalInterface callback "ikProbe"):
//   [frame, _xmouse, _ymouse, n,
//    seg0._x, seg0._y, seg0._rotation, ..., seg(n-1)._x, seg(n-1)._y, seg(n-1)._rotation,
//    hasBall (0|1), ball._x, ball._y, vx, vy]           length 4 + 3n + 5

export const RUFFLE_URL = "/node_modules/@ruffle-rs/ruffle/ruffle.js";
export const PROBE_CALLBACK = "ikProbe";
export const FRAME_CALLBACK = "ikProbeFrame";
export const VALUES_CALLBACK = "ikProbeValues";

const LOAD_TIMEOUT_MS = 15000;
// Ruffle runs a frame once the time it was given adds up to one frame, and keeps less than a
// frame after every tick, so an advance shorter than a frame runs at most one frame. A step
// therefore gives its frame in two halves, not in one advance of a frame: the playing clock can
// leave the accumulator a rounding error short of a frame (a 60 Hz display meets 24 fps every
// 166.7 ms), and one whole frame more would then run two. The second half has a hair more
// (1e-6 ms, which would need millions of frames to add up to a frame) so that the halves land
// past the frame boundary despite rounding; a movie still short of it gets eighths of a frame.
const STEP_MARGIN_MS = 1e-6;
const STEP_NUDGES = 16;

// Calls Ruffle with no splash screen, overlays or menus: the page must show
// nothing but the movie, and tests must see every mouse event.
// maxExecutionDuration: the seconds a script may run before the player stops it (Flash's was 15).
function playerConfig(renderer, maxExecutionDuration = 15) {
  return {
    maxExecutionDuration,
    allowScriptAccess: true,
    autoplay: "on",
    unmuteOverlay: "hidden",
    splashScreen: false,
    contextMenu: "off",
    letterbox: "off",
    warnOnUnsupportedContent: false,
    showSwfDownload: false,
    preferredRenderer: renderer,
    logLevel: "warn",
  };
}

// Ruffle tells of a script it stopped for running too long only in its log (console.log, "A script
// in this movie has taken too long to execute and has been terminated."); a page that wants to say
// so listens here. → a function that stops listening.
const SCRIPT_TIMEOUT = /A script in this movie has taken too long to execute/;
const timeoutListeners = new Set();
let consoleWatched = false;
export function onScriptTimeout(listener) {
  if (!consoleWatched) {
    consoleWatched = true;
    const log = console.log.bind(console);
    console.log = (...args) => {
      log(...args);
      const said = typeof args[0] === "string" ? /A script in this movie[^%]*/.exec(args[0])?.[0].trim() : null;
      if (said && SCRIPT_TIMEOUT.test(said)) for (const each of timeoutListeners) each(said);
    };
  }
  timeoutListeners.add(listener);
  return () => timeoutListeners.delete(listener);
}

let ruffleScriptLoading = null;

export function loadRuffleScript(url = RUFFLE_URL) {
  if (window.RufflePlayer && typeof window.RufflePlayer.newest === "function") {
    return Promise.resolve(window.RufflePlayer);
  }
  if (!ruffleScriptLoading) {
    window.RufflePlayer = window.RufflePlayer || {};
    // Self-hosted: Ruffle fetches its wasm next to ruffle.js; never polyfill
    // <object>/<embed> tags behind our back.
    window.RufflePlayer.config = {
      ...(window.RufflePlayer.config || {}),
      publicPath: url.slice(0, url.lastIndexOf("/") + 1),
      polyfills: false,
    };
    ruffleScriptLoading = new Promise((resolve, reject) => {
      const script = document.createElement("script");
      script.src = url;
      script.onload = () => resolve(window.RufflePlayer);
      script.onerror = () => reject(new Error(`could not load Ruffle from ${url}`));
      document.head.appendChild(script);
    });
  }
  return ruffleScriptLoading;
}

// Ruffle reads its 14 MB wasm through a stream of its own, to report download progress, whenever
// the browser has ReadableStreamDefaultController. A response built that way has no entry in the
// HTTP cache, so the browser cannot keep the compiled code (V8's wasm code cache) and every page
// compiles Ruffle again. Hidden while Ruffle starts, the fetch response itself reaches
// WebAssembly.instantiateStreaming, and a page opened after the first starts from compiled code.
// (Nothing is lost from a local server: the progress bar would show for no visible time.)
let ruffleStarted = null;
function startRuffle(load) {
  if (ruffleStarted) return load();
  const hidden = Object.getOwnPropertyDescriptor(window, "ReadableStreamDefaultController");
  if (hidden) delete window.ReadableStreamDefaultController;
  ruffleStarted = load();
  const restore = () => { if (hidden) Object.defineProperty(window, "ReadableStreamDefaultController", hidden); };
  ruffleStarted.then(restore, restore);
  return ruffleStarted;
}

const cssLength = (size) => (typeof size === "number" ? `${size}px` : size);

function flashvarsToObject(flashvars) {
  if (!flashvars) return {};
  if (typeof flashvars === "string") {
    return Object.fromEntries(new URLSearchParams(flashvars));
  }
  return Object.fromEntries(Object.entries(flashvars).map(([k, v]) => [k, String(v)]));
}

// A file that cannot be fetched, or is not a SWF: detail says why, for a page to show beside the file.
export class SwfFileError extends Error {
  constructor(url, detail) {
    super(`${url}: ${detail}`);
    this.url = url;
    this.detail = detail;
  }
}

// The one look at the file before Ruffle fetches it: Ruffle's own failures are less specific.
// A server that does not answer within timeoutMs is said so (and the request dropped).
// data: the file's bytes when the page has them (a tested movie): only they are looked at.
function checkSignature(url, bytes) {
  const signature = String.fromCharCode(...bytes.slice(0, 3));
  if (!["FWS", "CWS", "ZWS"].includes(signature)) {
    throw new SwfFileError(url, `is not a SWF file (${bytes.length} bytes, starts with ${JSON.stringify(signature)})`);
  }
}

export async function checkSwf(url, { timeoutMs = LOAD_TIMEOUT_MS, data = null } = {}) {
  if (data) {
    checkSignature(url, data);
    return;
  }
  const abort = new AbortController();
  const timer = setTimeout(() => abort.abort(), timeoutMs);
  try {
    let response;
    let bytes;
    try {
      response = await fetch(url, { cache: "no-store", signal: abort.signal });
      if (response.ok) bytes = new Uint8Array(await response.arrayBuffer());
    } catch (error) {
      if (abort.signal.aborted) throw new SwfFileError(url, `no answer from the server in ${timeoutMs / 1000} s`);
      throw new SwfFileError(url, `could not be fetched (${error.message})`);
    }
    if (!response.ok) throw new SwfFileError(url, `HTTP ${response.status} ${response.statusText}`.trim());
    checkSignature(url, bytes);
  } finally {
    clearTimeout(timer);
  }
}

function waitForEvent(target, name, timeoutMs, what) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(what)), timeoutMs);
    target.addEventListener(
      name,
      () => {
        clearTimeout(timer);
        resolve();
      },
      { once: true },
    );
  });
}

const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));

export function parseProbe(values) {
  if (!Array.isArray(values) || values.length < 9) {
    throw new Error(`probe returned ${JSON.stringify(values)}, expected an array of at least 9 numbers`);
  }
  const [frame, mouseX, mouseY, count] = values;
  const expectedLength = 4 + 3 * count + 5;
  if (values.length !== expectedLength) {
    throw new Error(`probe array has ${values.length} values, expected ${expectedLength} for ${count} segments`);
  }
  const segments = [];
  for (let i = 0; i < count; i++) {
    const at = 4 + 3 * i;
    segments.push({ x: values[at], y: values[at + 1], rotation: values[at + 2] });
  }
  const tail = 4 + 3 * count;
  const ball = values[tail]
    ? { x: values[tail + 1], y: values[tail + 2], vx: values[tail + 3], vy: values[tail + 4] }
    : null;
  return { frame, mouseX, mouseY, segments, ball };
}

// A player already on the page, emptied of the movie before's ExternalInterface callbacks (the
// element keeps them, and they would answer for the new movie before it has registered its own).
function reusedPlayer(player) {
  for (const name of [PROBE_CALLBACK, FRAME_CALLBACK, VALUES_CALLBACK]) delete player[name];
  return player;
}

export async function loadMovie(container, url, options = {}) {
  await checkSwf(url, options);
  return startMovie(container, url, options);
}

// loadMovie after checkSwf: Ruffle fetches the file and starts it.
export async function startMovie(container, url, options = {}) {
  const { width = 550, height = 400, flashvars, renderer = "canvas", waitForProbe = true, onTrace,
    timeoutMs = LOAD_TIMEOUT_MS, config = {}, data = null, maxExecutionSeconds } = options;
  const RufflePlayer = await loadRuffleScript();
  let player;
  if (options.player?.isConnected) {
    player = reusedPlayer(options.player);
  } else {
    player = RufflePlayer.newest().createPlayer();
    player.style.width = cssLength(width);
    player.style.height = cssLength(height);
    player.style.display = "block";
    container.appendChild(player);
  }

  const metadataArrived = waitForEvent(
    player,
    "loadedmetadata",
    timeoutMs,
    `loadMovie: Ruffle did not start ${url} within ${timeoutMs} ms`,
  );
  const source = data ? { data, swfFileName: url.split("/").pop() } : { url };
  await startRuffle(() => player.ruffle().load({ ...source, parameters: flashvarsToObject(flashvars), ...playerConfig(renderer, maxExecutionSeconds), ...config }));
  // Ruffle keeps a trace observer only once load() has resolved.
  if (onTrace) player.ruffle().traceObserver = (line) => onTrace(String(line));
  await metadataArrived;

  const clock = window.__manualClock || null;
  const frameRate = player.ruffle().metadata?.frameRate || 24;
  // A header's frame rate is a signed 8.8 number, and a movie may give a negative one; Ruffle then
  // runs frames as fast as it may, and the clock keeps the frame time it had.
  if (clock && frameRate > 0) clock.setFrameRate(frameRate);

  const movie = makeMovie(player, url, clock, frameRate, timeoutMs);
  if (waitForProbe) await movie.waitForProbe();
  return movie;
}

function makeMovie(player, url, clock, frameRate, timeoutMs) {
  const hasProbe = () => typeof player[PROBE_CALLBACK] === "function";

  function readProbe() {
    if (!hasProbe()) throw new Error(`${url}: the movie has no IkProbe callback "${PROBE_CALLBACK}"`);
    return parseProbe(player[PROBE_CALLBACK]());
  }

  function readFrame() {
    if (typeof player[FRAME_CALLBACK] === "function") return player[FRAME_CALLBACK]();
    return readProbe().frame;
  }

  function readValues(names) {
    if (typeof player[VALUES_CALLBACK] !== "function") return null;
    const values = player[VALUES_CALLBACK](names);
    return Array.isArray(values) && values.length === names.length ? values : null;
  }

  function requireClock() {
    if (!clock) throw new Error("stepping needs installManualClock() before the movie loads");
    return clock;
  }

  // Runs frames until IkProbe has registered (it does so in frame 1).
  async function waitForProbe() {
    const started = Date.now();
    while (!hasProbe()) {
      if (Date.now() - started > timeoutMs) {
        throw new Error(`loadMovie: ${url} registered no IkProbe callback within ${timeoutMs} ms`);
      }
      // Playing, the clock would wait for the display's next frame and the movie's own frame
      // time before running frame 1; the movie then starts a frame's time ahead, unseen.
      if (clock) clock.advance(clock.frameMs / 4);
      await nextTask();
    }
  }

  function stepFrame(from) {
    const c = requireClock();
    const before = from ?? readFrame();
    const started = c.now();
    const pieces = [c.frameMs / 2, c.frameMs / 2 + STEP_MARGIN_MS, ...Array(STEP_NUDGES).fill(c.frameMs / 8)];
    let callbacks = 0;
    for (const [index, ms] of pieces.entries()) {
      callbacks += c.advance(ms);
      const frame = readFrame();
      if (frame === before + 1) return readProbe();
      if (frame !== before) {
        // What the step gave the player, for whoever has to find out why.
        throw new Error(`${url}: frame counter moved from ${before} to ${frame} in one step ` +
          `(${(c.now() - started).toFixed(3)} ms given in ${index + 1} advances, ${callbacks} animation callbacks run)`);
      }
    }
    throw new Error(`${url}: frame counter stuck at ${before} after ${(c.now() - started).toFixed(3)} ms in ${pieces.length} advances`);
  }

  function stepTime(ms) {
    return requireClock().advance(ms);
  }

  function onTrace(callback) {
    player.ruffle().traceObserver = (line) => callback(String(line));
  }

  function destroy() {
    player.remove();
  }

  return { player, url, frameRate, hasProbe, readProbe, readFrame, readValues, waitForProbe, stepFrame, stepTime, onTrace, destroy };
}
