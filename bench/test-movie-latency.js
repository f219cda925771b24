// Test Movie's loop as a reader meets it: an example page in Chromium, Ctrl+Enter pressed in the
// editor --presses times, and for each press the time from the key's event to the new movie
// playing (its probe answering), as the page measures it, with the server's compile time within it.
// A benchmark, not a test: it prints the median, the quartiles and the extremes.
// `node bench/test-movie-latency.js --help` gives its usage.
import fs from "node:fs";
import { chromium } from "@playwright/test";
import { startServer } from "../server/server.js";
import { wholeNumber } from "../server/command-line.js";
import { benchCommandLine } from "./command-line.js";
import { findExample } from "../web/examples.js";

const USAGE = "usage: node bench/test-movie-latency.js [--presses N] [--example NAME] [--view frame|class]";

const { values, usage } = benchCommandLine("bench/test-movie-latency.js", USAGE, {
  presses: { type: "string", default: "20" }, example: { type: "string", default: "ch14_07" }, view: { type: "string", default: "class" } });
const presses = wholeNumber(values.presses);
if (!(presses >= 1 && presses <= 200)) usage(`--presses must be a whole number from 1 to 200, not ${JSON.stringify(values.presses)}`);
const example = findExample(values.example);
if (!example) usage(`no example named ${JSON.stringify(values.example)}`);
if (!["frame", "class"].includes(values.view)) usage(`--view is frame or class, not ${JSON.stringify(values.view)}`);

const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.round(q * (sorted.length - 1)))];

const server = await startServer({ port: 0 });
const executablePath = fs.existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined;
const browser = await chromium.launch({ executablePath, args: ["--no-sandbox", "--disable-gpu"] });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(`${server.url}web/example.html?name=${example.name}&view=${values.view}${process.env.BENCH_PAUSED ? "&paused=1" : ""}`);
  await page.waitForFunction(() => document.querySelector(".stage")?.dataset.state === "ready" && window.teachAlong?.code, null, { polling: 50, timeout: 60_000 });
  // The key's own event time, in ms since the epoch as Date.now() counts them (the page's
  // performance.now is its manual clock's; the event's timeStamp is not).
  await page.evaluate(() => document.addEventListener("keydown", (event) => { window.benchKeyAt = performance.timeOrigin + event.timeStamp; }, { capture: true }));
  const editor = page.getByLabel(/^ActionScript source/).locator("visible=true");
  await editor.click();
  const rows = [];
  for (let press = 0; press <= presses; press++) {
    await page.evaluate(() => { window.teachAlong.lastTest = null; });
    await page.keyboard.press("Control+Enter");
    const result = await page.waitForFunction(() => {
      const state = document.querySelector("#source").dataset.testState;
      if (state === "rejected" || state === "failed") return { failed: document.querySelector("#compiler-messages").textContent };
      const last = window.teachAlong.lastTest;
      return last && state === "playing" ? { ms: last.playingAt - window.benchKeyAt, compileMs: last.compileMs } : null;
    }, null, { polling: 5, timeout: 60_000 }).then((handle) => handle.jsonValue());
    if (result.failed) throw new Error(`Test Movie did not play: ${result.failed}`);
    // The first press warms the server's caches (the stage SWF) and the page's: not counted.
    if (press > 0) rows.push(result);
    await page.waitForTimeout(300);
  }
  const ms = rows.map((row) => row.ms).sort((a, b) => a - b);
  const compile = rows.map((row) => row.compileMs).sort((a, b) => a - b);
  const f = (value) => value.toFixed(0);
  console.log(`${example.name} (${values.view} view), ${rows.length} presses of Ctrl+Enter after one to warm up:`);
  console.log(`  key press to the new movie playing: median ${f(quantile(ms, 0.5))} ms ` +
    `(quartiles ${f(quantile(ms, 0.25))}–${f(quantile(ms, 0.75))}, ${f(ms[0])}–${f(ms.at(-1))})`);
  console.log(`  of which the server's compile: median ${f(quantile(compile, 0.5))} ms (${f(compile[0])}–${f(compile.at(-1))})`);
} finally {
  await browser.close();
  await server.close();
}
