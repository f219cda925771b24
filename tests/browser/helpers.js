// Shared by the browser specs: open a SWF in web/test-harness.html, step it,
// move the mouse, and collect console errors (any one fails the test).
import { expect } from "@playwright/test";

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
