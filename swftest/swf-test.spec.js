// Ruffle's SWF regression tests (a folder with test.swf, test.toml, output.txt, and maybe input.json
// and expected images; ruffle-rs/ruffle tests/README.md), each one Playwright test, played in
// Chromium by Ruffle's web player in the project's harness page with its manual clock. Run by
// swftest/cli.js (./ch14 swf-test DIR...), which passes the folders and options in SWFTEST_* variables.
// What each test.toml key means here, and what the web player cannot do, is in swftest/README.md.
import fs from "node:fs";
import path from "node:path";
import { test as base } from "@playwright/test";
import { connectToSlot } from "./browser-pool.js";
import { discover } from "./discover.js";
import { readInput } from "./input.js";
import { evaluateFilter } from "./test-toml.js";
import { compareImages, compareOutput, differencePictures, outputText, readPng, writePng } from "./compare.js";

const SETTINGS = JSON.parse(process.env.SWFTEST_SETTINGS || "{}");
const { dirs = [], record = false, ruffleDir = null, timeoutS = 60, renderer = "canvas" } = SETTINGS;
const DRIVER = fs.readFileSync(new URL("./page/driver.js", import.meta.url), "utf8");
const RUFFLE_PATH = "/node_modules/@ruffle-rs/ruffle/";
// Files of the project the harness page itself loads, before any test runs.
const HARNESS_FILES = /^\/web\/(test-harness\.html|lib\/[\w-]+\.js|parameters\.js)$/;
// Ruffle's runner allows 300 s (runner.rs); the web player's default, Flash Player's own, is 15 s.
const DEFAULT_SCRIPT_TIMEOUT_S = 15;
// How long the page runs ticks before it answers, so that a test's own deadline is kept from here.
const RUN_BUDGET_MS = 500;
const MIME = { ".wasm": "application/wasm", ".js": "text/javascript", ".swf": "application/x-shockwave-flash", ".xml": "text/xml", ".txt": "text/plain", ".png": "image/png", ".jpg": "image/jpeg", ".gif": "image/gif", ".mp3": "audio/mpeg", ".flv": "video/x-flv", ".json": "application/json" };

// A failure that is one line (or a few, for a diff): no stack, nothing of this file.
class TestFailure extends Error {
  constructor(message, kind) {
    super(message);
    this.stack = message;
    this.kind = kind;
  }
}
const fail = (kind, message) => { throw new TestFailure(message, kind); };

// The worker's harness page, with the runner's driver in it, and what it may load: the harness
// and Ruffle (from --ruffle DIR if given), then only the files of the folder of the test running.
// The page lives in the slot's browser (browser-pool.js) and outlives the worker: the next worker
// of the slot, after a failed test, finds it with Ruffle started and plays on in it.
const HARNESS_PAGE = "/web/test-harness.html";
const test = base.extend({
  swfPage: [
    async ({}, use, workerInfo) => {
      const { baseURL } = workerInfo.project.use;
      const context = await connectToSlot(workerInfo.parallelIndex);
      const state = { folder: null, folderName: null, errors: [], page: null, running: false };
      // On the context, so a window the movie opens is held to it too. A worker's routes end with it.
      await context.route("**/*", (route) => serve(route, state));
      // The harness page a worker of this slot left, with the driver in it (connectToSlot has
      // closed any page that did not answer).
      async function pageLeft() {
        const page = context.pages().find((p) => new URL(p.url(), baseURL).pathname === HARNESS_PAGE);
        const ready = await page?.evaluate(() => typeof window.swfTest?.open === "function").catch(() => false);
        if (ready) return page;
        await page?.close().catch(() => {});
        return null;
      }
      async function newPage() {
        const page = await context.newPage();
        state.running = false;
        await page.goto(new URL(HARNESS_PAGE, baseURL).href);
        await page.addScriptTag({ type: "module", content: DRIVER });
        await page.waitForFunction(() => window.swfTest, null, { polling: 20 });
        return page;
      }
      function usePage(page) {
        page.on("console", (message) => { if (message.type() === "error") state.errors.push(message.text()); });
        page.on("pageerror", (error) => state.errors.push(`page error: ${error.message}`));
        page.on("popup", (popup) => popup.close().catch(() => {}));
        state.page = page;
        state.running = true;
      }
      usePage((await pageLeft()) ?? (await newPage()));
      await use({
        state,
        get page() { return state.page; },
        async replace() {
          await state.page.close().catch(() => {});
          usePage(await newPage());
        },
      });
      // The page stays for the slot's next worker; the runner closes the browser at the end.
    },
    { scope: "worker" },
  ],
});

function serve(route, state) {
  const url = new URL(route.request().url());
  let pathname;
  try {
    pathname = decodeURIComponent(url.pathname);
  } catch {
    return route.fulfill({ status: 400, contentType: "text/plain", body: "not a path" });
  }
  if (ruffleDir && pathname.startsWith(RUFFLE_PATH)) return serveFile(route, ruffleDir, pathname.slice(RUFFLE_PATH.length));
  if (pathname.startsWith(RUFFLE_PATH) || (!state.running && HARNESS_FILES.test(pathname))) return route.continue();
  const prefix = `/swf-test/${state.folderName}/`;
  if (state.folder && pathname.startsWith(prefix)) return serveFile(route, state.folder, pathname.slice(prefix.length));
  return route.fulfill({ status: 404, contentType: "text/plain", body: "not in the test's folder" });
}

// A file inside `root`, never one outside it (no "..", no link leading out).
function serveFile(route, root, relative) {
  const file = path.resolve(root, relative);
  let real = null;
  try {
    real = fs.realpathSync(file);
  } catch {}
  const inside = real && (real + path.sep).startsWith(fs.realpathSync(root) + path.sep) && fs.statSync(real).isFile();
  if (!inside) return route.fulfill({ status: 404, contentType: "text/plain", body: "not found" });
  return route.fulfill({ status: 200, contentType: MIME[path.extname(file).toLowerCase()] ?? "application/octet-stream", body: fs.readFileSync(real) });
}

// Why the web player cannot run a test as Ruffle's runner would, or null.
function unsupportedOption(options) {
  const player = options.player_options;
  if (options.known_failure.kind === "panic") {
    return "known_failure.panic: Ruffle's runner runs panicking tests only with debug assertions, which the web build has not";
  }
  if (Object.keys(options.audio_assertions).length) return "audio_assertions: the web player gives no reading of its audio output";
  if (Object.keys(options.shared_objects).length) return "shared_objects: .sol assertions are not read from the web player's storage";
  if (Object.keys(options.fonts).length || Object.keys(options.font_sorts).length || Object.keys(options.default_fonts).length) {
    return "fonts, font_sorts or default_fonts: device fonts of the test's own are not given to the web player";
  }
  if (player.with_default_font) return "player_options.with_default_font: the web build has no default font (core's default_font feature is off)";
  // Ruffle's runner plays as the debugger player (options/player.rs), the web player as the release
  // one: every test meets that, so it is said once in swftest/README.md, not a reason to skip.
  if (player.viewport_dimensions && player.viewport_dimensions.scale_factor !== 1) {
    return "player_options.viewport_dimensions.scale_factor other than 1: the harness page runs at one device pixel a pixel";
  }
  if (options.log_fetch) return "log_fetch: the web player does not write its requests into the trace output";
  return null;
}

function rufflePlayerConfig(options) {
  const player = options.player_options;
  const config = {
    // The web player hands fscommands to the page only with script access (web/src/builder.rs), so
    // the movie also has an ExternalInterface, which Ruffle's runner does not give it. What the
    // page's script may then reach is only what the route below serves. Links are not followed.
    allowScriptAccess: true,
    openUrlMode: "deny",
    maxExecutionDuration: DEFAULT_SCRIPT_TIMEOUT_S,
  };
  if (player.max_execution_duration) {
    config.maxExecutionDuration = Number(player.max_execution_duration.secs) + Number(player.max_execution_duration.nanos) / 1e9;
  }
  if (player.version !== undefined) config.playerVersion = Number(player.version);
  if (player.runtime === "AIR") config.playerRuntime = "air";
  if (player.with_renderer?.quality) config.quality = player.with_renderer.quality;
  return config;
}

async function runTest(swfPage, entry, testInfo) {
  const note = (type, description) => testInfo.annotations.push({ type, description });
  if (entry.problem) fail("error", entry.problem);
  const { options, dir } = entry;
  // test.rs should_run: ignored, filtered out
  if (options.ignore) { note("swf-test", "skipped"); test.skip(true, "ignore = true"); }
  if (options.filter) {
    let holds;
    try {
      holds = evaluateFilter(options.filter);
    } catch (error) {
      fail("error", `test.toml: ${error.message}`);
    }
    if (!holds) { note("swf-test", "skipped"); test.skip(true, `filter ${options.filter} does not hold here`); }
  }
  const why = unsupportedOption(options);
  if (why) { note("swf-test", "skipped"); test.skip(true, why); }

  const swfFile = path.join(dir, "test.swf");
  if (!fs.existsSync(swfFile)) fail("error", "no test.swf in the folder");
  const signature = fs.readFileSync(swfFile).subarray(0, 3).toString("latin1");
  if (!["FWS", "CWS", "ZWS"].includes(signature)) fail("error", `test.swf is not a SWF (it starts with ${JSON.stringify(signature)})`);

  // Ruffle's runner answers the movie's sockets from socket.json (test.rs); the web player's go
  // through a WebSocket proxy.
  if (fs.existsSync(path.join(dir, "socket.json"))) {
    note("swf-test", "skipped");
    test.skip(true, "socket.json: the web player's sockets go to a WebSocket proxy, not to the test's socket.json");
  }

  let input = { batches: [], unsupported: [] };
  const inputFile = path.join(dir, "input.json");
  if (fs.existsSync(inputFile)) {
    try {
      input = readInput(fs.readFileSync(inputFile, "utf8"));
    } catch (error) {
      fail("error", error.message);
    }
    if (input.unsupported.length) { note("swf-test", "skipped"); test.skip(true, `input.json: ${input.unsupported[0]}`); }
  }

  const outputFile = path.resolve(dir, options.output_path);
  const expected = fs.existsSync(outputFile) ? fs.readFileSync(outputFile, "utf8").replace(/\r\n/g, "\n") : null;
  if (expected === null && !record) fail("error", `no ${options.output_path} to compare with (--record writes it from this Ruffle)`);

  // The test's folder is served while it runs, under its name (so the movie's URL, which it may
  // trace, is the same in every run).
  const { state } = swfPage;
  state.folder = dir;
  state.folderName = entry.subtest ? entry.title.slice(0, -(entry.subtest.length + 1)) : entry.title;
  state.errors.length = 0;
  const page = swfPage.page;
  const viewport = options.player_options.viewport_dimensions;
  const opened = await page.evaluate((o) => window.swfTest.open(o), {
    url: `/swf-test/${state.folderName.split("/").map(encodeURIComponent).join("/")}/test.swf`,
    width: viewport ? Number(viewport.width) : undefined,
    height: viewport ? Number(viewport.height) : undefined,
    config: { ...rufflePlayerConfig(options), preferredRenderer: renderer },
    timeoutMs: 30_000,
  });
  if (!opened.ok) fail("error", `the web player did not start test.swf: ${opened.error}`);
  note("renderer", `${opened.renderer} (Ruffle's web ${opened.renderer} renderer; Ruffle's own runner compares pictures from wgpu)`);

  // runner.rs: a tick is tick_rate ms, else one frame of the movie. num_frames runs one frame an
  // iteration whatever the time; here frames come only from time, so a tick_rate that is not the
  // movie's frame time cannot be honoured.
  const frameMs = 1000 / opened.stage.frameRate;
  if (!(frameMs > 0) && options.tick_rate === null) {
    note("swf-test", "skipped");
    test.skip(true, `the movie's frame rate is ${opened.stage.frameRate} (its header's, signed): the web player's clock cannot give a tick of that frame's time, and Ruffle then runs several frames a tick`);
  }
  const tickMs = options.tick_rate ?? frameMs;
  if (options.num_ticks === null && options.tick_rate !== null && Math.abs(options.tick_rate - frameMs) > 1e-9) {
    note("swf-test", "skipped");
    test.skip(true, `num_frames with a tick_rate of ${options.tick_rate} ms, not the movie's frame time (${frameMs} ms): the web player runs frames only as time passes`);
  }
  const ticks = options.num_frames ?? options.num_ticks;
  const deadline = Date.now() + timeoutS * 1000;

  // Pictures are taken only when the test asks for a renderer, as Ruffle's runner does (a test
  // without with_renderer has its image comparisons passed over: runner.rs, image_test.rs).
  const comparisons = options.player_options.with_renderer ? { ...options.image_comparisons } : {};
  const captureTicks = Object.values(comparisons).map((c) => c.trigger).filter((t) => typeof t === "number");
  const imageProblems = [];
  const take = (name) => { const c = comparisons[name]; delete comparisons[name]; return c; };

  let result;
  for (;;) {
    result = await page.evaluate((o) => window.swfTest.run(o), { ticks, tickMs, batches: input.batches, captureTicks, budgetMs: RUN_BUDGET_MS })
      .catch((error) => ({ state: "error", error: error.message.split("\n")[0] }));
    checkPanic(swfPage);
    if (result.state === "error") fail("error", result.error.replace(/^page\.evaluate: (Error: )?/, ""));
    if (result.state === "capture") {
      for (const capture of result.captures) {
        if (capture.name !== undefined) {
          // runner.rs: an fscommand captureImage needs a comparison of that name triggered by it.
          const comparison = options.image_comparisons[capture.name];
          if (!comparison) fail("error", `Encountered fscommand to capture and compare image '${capture.name}', but no [image_comparison] was set up for this.`);
          if (comparison.trigger !== "fs_command") fail("error", `Encountered fscommand to capture and compare image '${capture.name}', but the trigger was expected to be ${comparison.trigger}`);
          if (comparisons[capture.name]) imageProblems.push(judgeImage(capture.name, take(capture.name), capture.picture, entry, testInfo));
        } else {
          const name = Object.keys(comparisons).find((n) => comparisons[n].trigger === capture.tick);
          if (name) imageProblems.push(judgeImage(name, take(name), capture.picture, entry, testInfo));
        }
      }
    }
    if (result.state === "done") break;
    if (Date.now() > deadline) {
      fail("error", `did not finish within ${timeoutS} s (at tick ${result.tick} of ${ticks}; --timeout gives more)`);
    }
  }
  const lastName = Object.keys(comparisons).find((n) => comparisons[n].trigger === "last_frame");
  if (lastName) {
    const picture = await page.evaluate(() => window.swfTest.lastPicture());
    imageProblems.push(judgeImage(lastName, take(lastName), picture, entry, testInfo));
  }
  if (Object.keys(comparisons).length) imageProblems.push({ kind: "error", message: `Image comparisons didn't trigger: ${Object.keys(comparisons).join(", ")}` });

  const actual = outputText(result.output);
  // Kept as a file of the test's results (a reporter prints a text attachment whole).
  const outputCopy = testInfo.outputPath("output.txt");
  fs.writeFileSync(outputCopy, actual);
  testInfo.attachments.push({ name: "output", path: outputCopy, contentType: "text/plain" });
  if (record) recordOutput(entry, outputFile, expected, actual, note);
  const traceProblem = expected === null ? null : judgeTrace(entry, actual, expected, outputFile);
  finish(traceProblem, imageProblems.filter(Boolean), options, note);
}

function checkPanic(swfPage) {
  const panic = swfPage.state.errors.find((text) => /panicked at|RuntimeError: unreachable/.test(text));
  if (panic) {
    // A panic leaves Ruffle's shared state behind it: the next test gets a fresh page.
    swfPage.state.errors.length = 0;
    swfPage.needsReplacing = true;
    fail("error", `Ruffle panicked: ${panic.split("\n").slice(0, 2).join(" ")}`);
  }
}

// trace.rs compare_trace_output, with its known-failure rules: a known failure must still fail
// against output.txt, and match output.ruffle.txt when that file is there.
function judgeTrace(entry, actual, expected, outputFile) {
  const { options } = entry;
  const name = path.basename(outputFile);
  const ruffleFile = outputFile.replace(/(\.[^./]*)?$/, (ext) => `.ruffle${ext || ""}`);
  const hasRuffleFile = fs.existsSync(ruffleFile);
  const problem = compareOutput(actual, expected, options.approximations, name);
  const known = options.known_failure;
  if (known.kind !== "trace") {
    if (!problem && hasRuffleFile) return { kind: "error", message: `Unexpected \`${path.basename(ruffleFile)}\` file for passing check, please remove it!` };
    return problem ? { kind: "trace", message: `${problem.summary}: ${problem.first}\n${problem.context}` } : null;
  }
  if (!problem) return { kind: "now passes", message: "Trace output check was known to be failing, but now passes successfully (remove known_failure from test.toml)" };
  if (!known.ruffleCheck) return { kind: "known failure", message: `${problem.summary}: ${problem.first}` };
  if (!hasRuffleFile) return { kind: "known failure", message: `${problem.summary}: ${problem.first} (no ${path.basename(ruffleFile)} to check Ruffle's own output against)` };
  const ruffleProblem = compareOutput(actual, fs.readFileSync(ruffleFile, "utf8").replace(/\r\n/g, "\n"), options.approximations, path.basename(ruffleFile));
  if (ruffleProblem) return { kind: "trace", message: `known failure, but ${ruffleProblem.summary}: ${ruffleProblem.first}\n${ruffleProblem.context}` };
  return { kind: "known failure", message: `${problem.summary}: ${problem.first}` };
}

// image_test.rs capture_and_compare_image: against NAME.expected.png, or NAME.ruffle.png for a known
// failure; a failure keeps the picture and its difference (here in the test's results, never in the
// tested folder).
function judgeImage(name, comparison, picture, entry, testInfo) {
  const actual = { width: picture.width, height: picture.height, rgba: Buffer.from(picture.rgba, "base64") };
  const expectedFile = path.join(entry.dir, `${name}.expected.png`);
  const ruffleFile = path.join(entry.dir, `${name}.ruffle.png`);
  const env = `web-${renderer}`;
  const keep = (file, image) => {
    const out = testInfo.outputPath(file);
    fs.writeFileSync(out, writePng(image));
    testInfo.attachments.push({ name: file, path: out, contentType: "image/png" });
  };
  if (!fs.existsSync(expectedFile)) {
    if (record) {
      fs.writeFileSync(expectedFile, writePng(actual));
      return null;
    }
    return { kind: "image", message: `Image '${name}': No image to compare to! (${name}.expected.png; --record writes it from this Ruffle)` };
  }
  const checks = comparison.checks.filter((check) => !check.filter || evaluateFilter(check.filter));
  if (!checks.length) return { kind: "error", message: `Image '${name}' failed: No checks executed.` };
  let judged = compareImages(actual, readPng(fs.readFileSync(expectedFile)), checks);
  if (judged.error) return { kind: "image", message: `'${name}' ${judged.error}` };
  let failedName = name;
  if (!judged.failed) {
    if (comparison.known_failure) return { kind: "now passes", message: `Image '${name}': Check was known to be failing, but now passes successfully.` };
    if (fs.existsSync(ruffleFile)) return { kind: "error", message: `Unexpected \`${name}.ruffle.png\` file for passing check, please remove it!` };
    return null;
  }
  if (comparison.known_failure) {
    if (!fs.existsSync(ruffleFile)) return { kind: "known failure", message: `Image '${name}': known to fail (no ${name}.ruffle.png to check Ruffle's own picture against)` };
    judged = compareImages(actual, readPng(fs.readFileSync(ruffleFile)), checks);
    if (judged.error) return { kind: "image", message: `'${name}.ruffle' ${judged.error}` };
    if (!judged.failed) return { kind: "known failure", message: `Image '${name}': known to fail` };
    failedName = `${name}.ruffle`;
  }
  const pictures = differencePictures(actual, judged.difference, judged.alphaDiffers);
  keep(`${name}.actual-${env}.png`, actual);
  keep(`${failedName}.difference-color-${env}.png`, pictures.color);
  if (pictures.alpha) keep(`${failedName}.difference-alpha-${env}.png`, pictures.alpha);
  return {
    kind: "image",
    message: `${failedName} failed: Number of outliers (${judged.outliers}) is bigger than allowed limit of ${judged.failed.max_outliers} ` +
      `(tolerance ${judged.failed.tolerance}). Max difference is ${judged.maxDifference} (renderer: ${env}; the difference image is attached)`,
  };
}

// --record: the expected output from this Ruffle, only where there is none (an existing file, such
// as one recorded from Flash Player, is never replaced).
function recordOutput(entry, outputFile, expected, actual, note) {
  if (expected !== null) return;
  fs.writeFileSync(outputFile, actual);
  note("recorded", path.relative(entry.dir, outputFile));
}

// The verdict: an error, then a trace failure, then an image failure, fails the test; a known
// failure passes, with its annotation; one that now passes fails, as in Ruffle's runner.
function finish(traceProblem, imageProblems, options, note) {
  const problems = [traceProblem, ...imageProblems].filter(Boolean);
  const failing = ["error", "trace", "image", "now passes"];
  for (const kind of failing) {
    const found = problems.filter((p) => p.kind === kind);
    if (found.length) {
      note("swf-test", kind === "now passes" ? "now passes" : `failed: ${kind}`);
      fail(kind, found.map((p) => p.message).join("\n"));
    }
  }
  const known = problems.filter((p) => p.kind === "known failure");
  if (known.length) {
    note("swf-test", "known failure");
    note("known failure", known.map((p) => p.message).join("; "));
    return;
  }
  note("swf-test", "passed");
}

const { tests } = discover(dirs);
for (const entry of tests) {
  test(entry.title, async ({ swfPage }, testInfo) => {
    try {
      await runTest(swfPage, entry, testInfo);
    } catch (error) {
      if (error instanceof TestFailure && !testInfo.annotations.some((a) => a.type === "swf-test")) {
        testInfo.annotations.push({ type: "swf-test", description: `failed: ${error.kind}` });
      }
      throw error;
    } finally {
      if (swfPage.needsReplacing) {
        swfPage.needsReplacing = false;
        await swfPage.replace();
      }
    }
  });
}
