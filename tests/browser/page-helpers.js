// Shared by the specs of the teach-along pages: open an example page, drive its transport, read
// its movie through the page's own probe connection, watch for errors and requests that leave the
// local server.
import { expect } from "@playwright/test";
import AxeBuilder from "@axe-core/playwright";
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

// The pages' tests run in the worker's profile, as the movies' do (helpers.js).
export { test } from "./helpers.js";
import { PROMPT, waitInPage } from "./helpers.js";

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), "..", "..");

// Console errors, uncaught exceptions and any request that leaves the local server.
export function watchProblems(page, { allowFailedLoads = false } = {}) {
  const problems = [];
  page.on("console", (message) => {
    if (message.type() !== "error") return;
    if (allowFailedLoads && /Failed to load resource/.test(message.text())) return;
    problems.push(`console error: ${message.text()}`);
  });
  page.on("pageerror", (error) => problems.push(`page error: ${error.message}`));
  page.on("request", (request) => {
    const url = new URL(request.url());
    if (!/^https?:$/.test(url.protocol)) return;
    if (!["127.0.0.1", "localhost", "[::1]"].includes(url.hostname)) problems.push(`network: ${request.url()}`);
  });
  return problems;
}

// The class file's view unless search names one (the page opens on Frame 1 by itself).
export async function openExample(page, name, search = "") {
  await page.goto(`/web/example.html?name=${name}${/[?&]view=/.test(search) ? "" : "&view=class"}${search}`);
  await stageState(page, "ready");
  await expect(page.locator("#frame-counter")).toHaveText(/^frame \d+$/);
}

// The page's one stage reaches state (data-state: loading, ready, failed).
export async function stageState(page, state, timeout = 30000) {
  await waitInPage(page, (wanted) => document.querySelector(".stage")?.dataset.state === wanted, state, timeout);
  await expect(page.locator(".stage")).toHaveAttribute("data-state", state, { timeout });
}

// count stages of the page (the side-by-side view has two) reach state ready.
export async function stagesReady(page, count, timeout = 30000) {
  await waitInPage(page, (n) => document.querySelectorAll(".stage[data-state=ready]").length === n, count, timeout);
  await expect(page.locator(".stage[data-state=ready]")).toHaveCount(count, { timeout });
}

export async function frameCount(page, selector = "#frame-counter") {
  const text = await page.locator(selector).textContent();
  const match = /frame (\d+)/.exec(text);
  if (!match) throw new Error(`no frame number in ${JSON.stringify(text)}`);
  return Number(match[1]);
}

// The editor shown, by its accessible name ("ActionScript source: Frame 1", "…: Class file").
export const editorOf = (page) => page.getByLabel(/^ActionScript source/).locator("visible=true");

export async function pressTestMovie(page) {
  await page.getByRole("button", { name: "Test Movie" }).click();
}

// Presses Test Movie, waits for it to play, and returns the SWF the server answered with.
export async function testMovieSwf(page, name) {
  const answer = page.waitForResponse((response) => response.url().endsWith(`/test-movie/${name}`));
  await pressTestMovie(page);
  const served = Buffer.from((await (await answer).json()).swf, "base64");
  await testOutcome(page, "playing");
  return served;
}

// Waits for the Test Movie just pressed to end in the given state of the code panel.
export async function testOutcome(page, state) {
  await waitInPage(page, (wanted) => document.querySelector("#source")?.dataset.testState === wanted, state);
  await expect(page.locator("#source")).toHaveAttribute("data-test-state", state, { timeout: 30000 });
}

// The movie is playing: the frame counter moves on by more than three frames within 5 s.
export async function framesAdvance(page) {
  const first = await frameCount(page);
  await expect.poll(() => frameCount(page), { timeout: 5000, ...PROMPT }).toBeGreaterThan(first + 3);
}

export async function pause(page) {
  const toggle = page.locator("#play-pause");
  if ((await toggle.getAttribute("aria-pressed")) === "true") await toggle.click();
  await expect(toggle).toHaveAttribute("aria-pressed", "false");
}

export async function step(page, times = 1) {
  for (let i = 0; i < times; i++) {
    const before = await frameCount(page);
    await page.locator("#step").click();
    await expect.poll(() => frameCount(page), PROMPT).toBeGreaterThan(before);
  }
}

// A fresh reading of the movie through the page's own probe connection.
export function probe(page, index = 0) {
  return page.evaluate((i) => window.teachAlong.views[i].refresh(), index);
}

export async function stageBox(page, index = 0) {
  return page.locator(".stage").nth(index).boundingBox();
}

// The movie's stage, 550 x 400 (the book's), whatever size the page shows it at.
export const MOVIE = { width: 550, height: 400 };

// Where movie point (x, y) of the index-th stage is on the page: the stage may be shown smaller
// than the movie (a phone's column).
export async function pagePoint(page, x, y, index = 0) {
  const box = await stageBox(page, index);
  return { x: box.x + (x * box.width) / MOVIE.width, y: box.y + (y * box.height) / MOVIE.height };
}

// Moves the real pointer to movie coordinates (x, y) of the index-th stage.
export async function pointAt(page, x, y, index = 0) {
  const point = await pagePoint(page, x, y, index);
  await page.mouse.move(point.x, point.y, { steps: 4 });
}

// The largest overlay alpha within radius r of movie point (x, y) of the index-th stage.
export function overlayAlphaNear(page, x, y, r = 2, index = 0) {
  return page.evaluate(({ x, y, r, index, movieWidth }) => {
    const canvas = document.querySelectorAll(".stage .overlay")[index];
    const ratio = canvas.width / movieWidth;
    const context = canvas.getContext("2d");
    const size = Math.ceil((2 * r + 1) * ratio);
    const left = Math.round((x - r) * ratio);
    const top = Math.round((y - r) * ratio);
    const data = context.getImageData(left, top, size, size).data;
    let max = 0;
    for (let i = 3; i < data.length; i += 4) max = Math.max(max, data[i]);
    return max;
  }, { x, y, r, index, movieWidth: MOVIE.width });
}

export const RAD = Math.PI / 180;
export const tipOf = (segment, length) => ({
  x: segment.x + Math.cos(segment.rotation * RAD) * length,
  y: segment.y + Math.sin(segment.rotation * RAD) * length,
});
export const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);

// The book's lines of an AS2 file, counted here from the file itself.
export function bookLineCount(className) {
  const lines = readFileSync(join(ROOT, "as2", `${className}.as`), "utf8").split(/\r?\n/);
  let inside = false;
  let count = 0;
  for (const line of lines) {
    if (/^\s*\/\/ book: begin/.test(line)) inside = true;
    else if (/^\s*\/\/ book: end/.test(line)) inside = false;
    else if (inside) count++;
  }
  return count;
}

// The editor draws only the lines near its viewport, so this scrolls it from top to bottom and
// collects every line drawn: its number (by CodeMirror's own map from the DOM to the text) and
// whether it carries the book's mark. After each scroll it waits until every line the scroller
// shows is drawn (CodeMirror draws them on its next measure, later on a busy machine).
export async function shownLines(page) {
  await page.waitForFunction(() => window.teachAlong?.code?.editor);
  return page.evaluate(async () => {
    const view = window.teachAlong.code.editor.view;
    const scroller = view.scrollDOM;
    const seen = new Map();
    const lineNumber = (line) => view.state.doc.lineAt(view.posAtDOM(line)).number;
    const drawnNumbers = () => [...view.contentDOM.querySelectorAll(".cm-line")].map(lineNumber);
    // The lines the scroller shows now, by CodeMirror's height map (which needs no drawing).
    const shownRange = () => {
      const offset = view.documentTop - scroller.getBoundingClientRect().top + scroller.scrollTop;
      const top = Math.max(0, scroller.scrollTop - offset);
      const bottom = Math.min(view.contentHeight - 1, top + scroller.clientHeight);
      const lineAt = (height) => view.state.doc.lineAt(view.lineBlockAtHeight(height).from).number;
      return [lineAt(top), lineAt(Math.max(top, bottom))];
    };
    const allDrawn = () => {
      const [first, last] = shownRange();
      const drawn = new Set(drawnNumbers());
      for (let number = first; number <= last; number++) if (!drawn.has(number)) return false;
      return true;
    };
    for (let top = 0; ; top += scroller.clientHeight / 2) {
      scroller.scrollTop = top;
      for (const started = Date.now(); !allDrawn(); ) {
        if (Date.now() - started > 5000) throw new Error(`lines ${shownRange().join("-")} not drawn within 5 s of scrolling to ${top}`);
        await new Promise((resolve) => setTimeout(resolve, 10));
      }
      for (const line of view.contentDOM.querySelectorAll(".cm-line")) {
        // Read the classes now: CodeMirror reuses line elements as it scrolls.
        seen.set(lineNumber(line), [...line.classList]);
      }
      if (top >= scroller.scrollHeight) break;
    }
    const numbers = [...seen.keys()].sort((a, b) => a - b);
    const count = (name) => [...seen.values()].filter((classes) => classes.includes(name)).length;
    return { numbers, book: count("line-book"), from: count("line-from") };
  });
}

// axe-core's serious and critical findings on the page as it stands, one line each: the rule, how
// many nodes, the first node and the rule's own summary. The page's movies are paused first: a scan
// of a playing page took half as long again (4 to 8 s against 3 to 4 on a loaded machine), and
// what it checks does not change from frame to frame.
export async function seriousAxeFindings(page) {
  await page.evaluate(() => window.teachAlong?.transport.pause());
  const { violations } = await new AxeBuilder({ page }).analyze();
  return violations.filter((violation) => violation.impact === "serious" || violation.impact === "critical")
    .map((violation) => `${violation.id} (${violation.nodes.length} nodes, first ${violation.nodes[0].target.join(" ")}): ${violation.help}`);
}

// The side-by-side page with both sources open, as a reader has it when reading both listings.
export async function openCompareWithSources(page) {
  await page.goto("/web/compare.html");
  await stagesReady(page, 2);
  for (const summary of await page.locator(".compare-column details:has(.compare-source) > summary").all()) await summary.click();
  // Each column's Frame 1 and class file.
  await expect(page.locator(".compare-source pre.source-lines")).toHaveCount(4);
}
