// Shared by the browser specs: open a SWF in web/test-harness.html, step it,
// move the mouse, and collect console errors (any one fails the test).
import { test as base, expect } from "@playwright/test";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

// Playwright's own waits look less and less often, once every 500 ms after the first second, and
// while a test waits its page plays a movie, about a core's worth of work. The suite's waits for a
// page look every 20 ms: waitInPage from the page itself, expect.poll(..., PROMPT) from here.
// Each is followed by the assertion that says what was expected and what was seen.
export const PROMPT = { intervals: [20] };
export async function waitInPage(page, predicate, arg, timeout = 30000) {
  await page.waitForFunction(predicate, arg, { polling: 20, timeout }).catch(() => {});
}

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

// Every page of a worker opens in one Chromium profile kept on disk for the worker's life (the
// `profile` fixture), not in a fresh in-memory context per test: the browser's disk cache then keeps
// Ruffle's 14 MB wasm between pages and only revalidates it (a fresh context's memory cache takes
// no entry that large), which makes a page load about a third cheaper. The tests' pages open in one
// tab of that profile (the `tab` fixture), navigated from test to test as a reader's tab is: a new
// tab for each test cost a renderer process and Playwright's set-up of a page, about 0.6 s of CPU
// a load. What a test could leave for the next is removed when it ends: its routes and listeners,
// its page (the tab goes to about:blank), the tab's history, the pointer, cookies, permissions,
// and the storage of every origin it visited (localStorage, sessionStorage, IndexedDB, Cache
// Storage, service workers); harness.spec.js checks that none of it reaches the next test.
//   test("...", async ({ page }) => ...)      a page as a new tab has it, the project's viewport or test.use's
//
// One harness page per worker for the tests that need a fresh movie, not a fresh page:
// harness.open() removes the movie before and starts the next as a fresh page would (the clock
// back at 0, no traces, a pointer that has not entered yet), and Ruffle starts once per worker
// instead of once per test. A failed test ends its worker, and the page with it.
//   test("...", async ({ harness }) => { const first = await openInHarness(harness, url); ... })
// harness.page is the page; harness.errors its console errors since the last openInHarness.
const SITE_DATA = "cookies,local_storage,indexeddb,cache_storage,service_workers,file_systems,websql,shared_storage,storage_buckets";

export const test = base.extend({
  profile: [
    async ({ playwright, browserName }, use, workerInfo) => {
      // The device's, for the phone and tablet projects (playwright.config.js).
      const { baseURL, viewport, deviceScaleFactor, launchOptions, isMobile, hasTouch, userAgent, screen } = workerInfo.project.use;
      const directory = mkdtempSync(join(tmpdir(), "ch14-profile-"));
      const context = await playwright[browserName].launchPersistentContext(directory,
        { ...launchOptions, baseURL, viewport, deviceScaleFactor, isMobile, hasTouch, userAgent, screen });
      await use(context);
      await context.close();
      rmSync(directory, { recursive: true, force: true });
    },
    { scope: "worker" },
  ],
  // The worker's tab for the tests' pages (replaced when a test leaves it in a state it cannot undo).
  // Each test brings its tab to the front: Chromium gives the other tabs of its window an animation
  // frame a second or less (measured: 1 to 10 against 60 in front).
  tab: [
    async ({ profile }, use) => {
      const tab = await openTab(profile);
      await use(tab);
      await tab.page.close();
    },
    { scope: "worker" },
  ],
  page: async ({ tab, profile, viewport }, use) => {
    const { page } = tab;
    await page.bringToFront();
    if (viewport) await page.setViewportSize(viewport);
    const listeners = listenersOf(page);
    const origins = new Set();
    page.on("framenavigated", (frame) => {
      const { origin } = new URL(frame.url());
      if (origin.startsWith("http")) origins.add(origin);
    });
    await use(page);
    const left = await leaveTab(tab, listeners);
    await forgetSiteData(profile, tab.session, origins);
    if (!left) {
      await page.close();
      Object.assign(tab, await openTab(profile));
    }
  },
  harnessTab: [
    async ({ profile }, use) => {
      const page = await profile.newPage();
      const errors = collectConsoleErrors(page);
      await page.goto("/web/test-harness.html");
      await use({ page, errors });
      await page.close();
    },
    { scope: "worker" },
  ],
  harness: async ({ harnessTab }, use) => {
    await harnessTab.page.bringToFront();
    await use(harnessTab);
  },
});

async function openTab(profile) {
  const page = await profile.newPage();
  return { page, session: await profile.newCDPSession(page) };
}

// Every listener the page has now, by event.
function listenersOf(page) {
  return new Map(page.eventNames().map((event) => [event, new Set(page.listeners(event))]));
}

// Undoes what a test did to the worker's tab: its routes, its page (the tab goes to about:blank, so
// nothing of it runs on into the next test), the listeners it added, the tab's history, and the
// pointer (put at the tab's top-left corner, where no page has a player). False when the tab does
// not navigate: it is then replaced.
async function leaveTab({ page, session }, listenersBefore) {
  await page.unrouteAll({ behavior: "ignoreErrors" });
  try {
    await page.goto("about:blank");
  } catch {
    return false;
  }
  for (const event of page.eventNames()) {
    const before = listenersBefore.get(event) ?? new Set();
    for (const listener of page.listeners(event)) if (!before.has(listener)) page.off(event, listener);
  }
  await session.send("Page.resetNavigationHistory");
  await page.mouse.move(0, 0);
  return true;
}

// The storage of every origin the test's page visited (local_storage takes the tab's sessionStorage
// with it), and the profile's cookies and permissions.
async function forgetSiteData(profile, session, origins) {
  for (const origin of origins) await session.send("Storage.clearDataForOrigin", { origin, storageTypes: SITE_DATA });
  await profile.clearCookies();
  await profile.clearPermissions();
}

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
// the movie holds now. The snapshots come back as one JSON text: Playwright hands a value over
// number by number, each checked on its way, which for a path of 720 frames cost more than the
// stepping (examples.spec.js took 71 s of CPU that way, 53 s this way). JSON has no -0, NaN or
// Infinity: those travel as {"$number": "-0"} and come back as the numbers they were. scale: the
// player's size over the movie's (a player of 275 x 200 shows the 550 x 400 stage at 1/2), each
// stage point sent to the page point the player shows it at.
export async function stepAlong(page, from, points, scale = 1) {
  const numbers = (key, value) => (value?.$number === undefined ? value : Number(value.$number));
  return JSON.parse(await page.evaluate(({ from, points, origin, scale }) => {
    const { movie, pointer } = window.harness;
    const snapshots = [];
    let frame = from;
    for (const point of points) {
      pointer.move(origin.x + point.x * scale, origin.y + point.y * scale);
      const snapshot = movie.stepFrame(frame);
      frame = snapshot.frame;
      snapshots.push(snapshot);
    }
    const exact = (key, value) => (typeof value === "number" && (!Number.isFinite(value) || Object.is(value, -0))
      ? { $number: Object.is(value, -0) ? "-0" : String(value) } : value);
    return JSON.stringify(snapshots, exact);
  }, { from, points: points.map(({ x, y }) => ({ x, y })), origin: PLAYER_ORIGIN, scale }), numbers);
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
