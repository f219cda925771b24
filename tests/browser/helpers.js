// Shared by the browser specs: open a SWF in web/test-harness.html, step it,
// move the mouse, and collect console errors (any one fails the test).
import { test as base, expect } from "@playwright/test";

// Where the harness puts the player's top-left corner (see test-harness.html).
export const PLAYER_ORIGIN = { x: 50, y: 50 };

// Console messages that are not errors of the movie or of Ruffle.
const HARMLESS_CONSOLE = [/favicon\.ico/];

export function collectConsoleErrors(page) {
  const errors = [];
  page.on("console", (message) => {
    if (message.type() !== "error") return;
    const text = message.text();
    const where = message.location()?.url || "";
    if (HARMLESS_CONSOLE.some((pattern) => pattern.test(text) || pattern.test(where))) return;
    errors.push(where ? `${text} (${where})` : text);
  });
  page.on("pageerror", (error) => errors.push(`page error: ${error.message}`));
  return errors;
}

export function harnessUrl(swfUrl, { flashvars, width, height, probe = true } = {}) {
  const query = new URLSearchParams({ swf: swfUrl });
  if (flashvars) query.set("flashvars", new URLSearchParams(flashvars).toString());
  if (width) query.set("w", String(width));
  if (height) query.set("h", String(height));
  if (!probe) query.set("probe", "0");
  return `/web/test-harness.html?${query}`;
}

// Opens the harness on swfUrl and waits until the movie is loaded (and its
// probe registered unless probe: false). Returns the first snapshot (or null).
export async function openMovie(page, swfUrl, options = {}) {
  await page.goto(harnessUrl(swfUrl, options));
  const ready = await page.evaluate(() => window.harness.ready);
  if (!ready.ok) throw new Error(ready.error);
  if (options.probe === false) return null;
  return readProbe(page);
}

// One harness page per worker for the tests that need a fresh movie, not a fresh page:
// harness.open() removes the movie before and starts the next as a fresh page would (the clock
// back at 0, no traces, a pointer that has not entered yet), and Ruffle starts once per worker
// instead of once per test. A failed test ends its worker, and the page with it.
//   test("...", async ({ harness }) => { const first = await openInHarness(harness, url); ... })
// harness.page is the page; harness.errors its console errors since the last openInHarness.
export const test = base.extend({
  harness: [
    async ({ browser }, use, workerInfo) => {
      const { baseURL, viewport, deviceScaleFactor } = workerInfo.project.use;
      const context = await browser.newContext({ baseURL, viewport, deviceScaleFactor });
      const page = await context.newPage();
      const errors = collectConsoleErrors(page);
      await page.goto("/web/test-harness.html");
      await use({ page, errors });
      await context.close();
    },
    { scope: "worker" },
  ],
});

// openMovie for the worker's harness page: the same query, the same answer.
export async function openInHarness(harness, swfUrl, options = {}) {
  harness.errors.length = 0;
  const query = harnessUrl(swfUrl, options).split("?")[1];
  const ready = await harness.page.evaluate((q) => window.harness.open(q), query);
  if (!ready.ok) throw new Error(ready.error);
  if (options.probe === false) return null;
  return readProbe(harness.page);
}

// Moves the pointer to each stage point in turn (from the page's script, web/lib/pointer.js) and
// steps one frame after each, all in the page; returns every frame's snapshot. from: the frame
// the movie holds now.
export function stepAlong(page, from, points) {
  return page.evaluate(({ from, points, origin }) => {
    const { movie, pointer } = window.harness;
    const snapshots = [];
    let frame = from;
    for (const point of points) {
      pointer.move(origin.x + point.x, origin.y + point.y);
      const snapshot = movie.stepFrame(frame);
      frame = snapshot.frame;
      snapshots.push(snapshot);
    }
    return snapshots;
  }, { from, points: points.map(({ x, y }) => ({ x, y })), origin: PLAYER_ORIGIN });
}

export function readProbe(page) {
  return page.evaluate(() => window.harness.movie.readProbe());
}

export function stepFrame(page) {
  return page.evaluate(() => window.harness.movie.stepFrame());
}

export function stepTime(page, ms) {
  return page.evaluate((t) => window.harness.movie.stepTime(t), ms);
}

export function traces(page) {
  return page.evaluate(() => window.harness.traces.slice());
}

// Moves the mouse to stage coordinates (x, y); the stage may be left.
export function moveMouseOnStage(page, x, y) {
  return page.mouse.move(PLAYER_ORIGIN.x + x, PLAYER_ORIGIN.y + y);
}

export function expectNoConsoleErrors(errors) {
  expect(errors, `console errors:\n${errors.join("\n")}`).toEqual([]);
}
