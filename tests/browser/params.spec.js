// Hostile URLs: no value in a page's URL, and no FlashVar handed to a movie played on its own, makes
// anything unresponsive. Each value goes through the bounds of web/parameters.js (the page) or
// IkProbe.limits() (the movie): clamped or dropped, and said so, next to the form or in a trace.
//
// Expected numbers and words come from the bounds as the issue states them (numSegments 1 to 200,
// segLength 5 to 200, ...) and the book's values, written here, never read from the page's code.

import { expect } from "@playwright/test";
import {
  PROMPT, collectConsoleErrors, expectNoConsoleErrors, openInHarness, openMovie, stepFrame, test, traces, waitInPage,
} from "./helpers.js";
import { pause, probe, stageState, stagesReady } from "./page-helpers.js";

// The hang these tests guard against took minutes (100000 attached segments) and ended the browser.
// A page answers at once: its notices (or its failure) are shown before the movie loads, and it runs
// script; the movie then starts. On an idle machine each takes a second or two; the bounds leave room
// for a machine crowded with other builds, and each opening prints how long it took.
const ANSWER_MS = 30000;
const MOVIE_MS = 90000;
test.describe.configure({ timeout: 240_000 });

// Opens a page: it must answer (what answered(page) finds is visible, and script runs) within
// ANSWER_MS, and, unless it shows a failure, have its movie ready within MOVIE_MS.
async function openWithin(page, url, answered) {
  const started = Date.now();
  await page.goto(url);
  await expect(answered(page)).toBeVisible({ timeout: ANSWER_MS });
  expect(await page.evaluate(() => 6 * 7), "the page still runs script").toBe(42);
  const took = Date.now() - started;
  expect(took, `${url} answered after ${took} ms`).toBeLessThan(ANSWER_MS);
  if (answered !== failure) {
    await waitInPage(page, () => document.querySelector(".stage[data-state=ready]") !== null, undefined, MOVIE_MS);
    await expect(readyStage(page)).toBeVisible({ timeout: MOVIE_MS });
  }
  console.log(`${url.slice(0, 100)}: answered in ${took} ms, movie ${answered === failure ? "not played" : `ready in ${Date.now() - started} ms`}`);
}

const readyStage = (page) => page.locator(".stage[data-state=ready]").first();
const failure = (page) => page.locator(".failure");
const paramNotices = (page) => page.locator("#param-notices");
const pageNotices = (page) => page.locator("#page-notices");

async function notices(page, id = "#param-notices") {
  return page.locator(`${id} li`).allTextContents();
}

// Steps the paused page's movie n frames with its Step button.
async function stepPage(page, frames) {
  await pause(page);
  for (let i = 0; i < frames; i++) {
    const before = (await probe(page)).frame;
    await page.locator("#step").click();
    await expect.poll(async () => (await probe(page)).frame, PROMPT).toBeGreaterThan(before);
  }
  return probe(page);
}

const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);

// ---------- the example page ----------

test("ch14_05 numSegments=100000: 200 segments, and the page says so", async ({ page }) => {
  const errors = collectConsoleErrors(page);
  await openWithin(page, "/web/example.html?name=ch14_05&numSegments=100000", paramNotices);
  expect(await notices(page)).toEqual(["numSegments 100000 is above 200: using 200"]);
  await expect(page.locator("#param-numSegments")).toHaveValue("200");
  expect((await probe(page)).segments).toHaveLength(200);
  expectNoConsoleErrors(errors);
});

test("ch14_05 numSegments=-3, segLength=1e300: one segment of 200 px", async ({ page }) => {
  await openWithin(page, "/web/example.html?name=ch14_05&numSegments=-3&segLength=1e300&paused=1", paramNotices);
  expect(await notices(page)).toEqual([
    "numSegments -3 is below 1: using 1",
    "segLength 1e300 is above 200: using 200",
  ]);
  await page.mouse.move(900, 800);
  const reading = await stepPage(page, 3);
  expect(reading.segments).toHaveLength(1);
  // drag() puts seg0's pivot segLength from the mouse it hangs from (to the twip: ±0.1 px).
  expect(Math.abs(distance(reading.segments[0], { x: reading.mouseX, y: reading.mouseY }) - 200)).toBeLessThan(0.15);
});

test("ch14_07 numSegments=2.5, segLength=NaN: three segments of the book's 60 px", async ({ page }) => {
  await openWithin(page, "/web/example.html?name=ch14_07&numSegments=2.5&segLength=NaN&paused=1", paramNotices);
  expect(await notices(page)).toEqual([
    "numSegments 2.5 is not a whole number: using 3",
    'segLength "NaN" is not a number: using the book\'s 60',
  ]);
  const reading = await stepPage(page, 4);
  expect(reading.segments).toHaveLength(3);
  expect(Math.abs(distance(reading.segments[0], reading.segments[1]) - 60)).toBeLessThan(0.15);
  expect(Math.abs(distance(reading.segments[1], reading.segments[2]) - 60)).toBeLessThan(0.15);
});

test("ch14_07 numSegments=Infinity given twice, segLength=abc, empty and unknown names", async ({ page }) => {
  await openWithin(page,
    "/web/example.html?name=ch14_07&numSegments=Infinity&segLength=abc&numSegments=4&=5&spin=&grav=2&paused=1", paramNotices);
  expect(await notices(page)).toEqual([
    "numSegments Infinity is not a finite number: using the book's 2",
    'segLength "abc" is not a number: using the book\'s 60',
    'numSegments is given 2 times: using the first, "Infinity"',
    '"" is not a parameter of ch14_07 (it reads numSegments, segLength): ignored',
    '"spin" is not a parameter of ch14_07 (it reads numSegments, segLength): ignored',
    '"grav" is not a parameter of ch14_07 (it reads numSegments, segLength): ignored',
  ]);
  const reading = await stepPage(page, 3);
  expect(reading.segments).toHaveLength(2);
  expect(Math.abs(distance(reading.segments[0], reading.segments[1]) - 60)).toBeLessThan(0.15);
});

// vy after some frames of falling freely from vy0 with grav: vy0 + k * grav for a whole k >= 0.
function fellFrom(vy, vy0, grav) {
  const k = (vy - vy0) / grav;
  return k >= 0 && Math.abs(k - Math.round(k)) < 1e-9;
}

test("ch14_08 with every ball variable out of bounds: clamped or the book's, the ball flies with them", async ({ page }) => {
  await openWithin(page,
    "/web/example.html?name=ch14_08&vx=1e400&vy=31&grav=-Infinity&bounce=&numSegments=five&segLength=5.5&paused=1", paramNotices);
  expect(await notices(page)).toEqual([
    'numSegments "five" is not a number: using the book\'s 2',
    "vx 1e400 is not a finite number: using the book's 5",
    "vy 31 is above 30: using 30",
    "grav -Infinity is not a finite number: using the book's 0.5",
    "bounce is empty: using the book's -0.9",
  ]);
  await expect(page.locator("#param-segLength")).toHaveValue("5.5");
  await expect(page.locator("#param-vy")).toHaveValue("30");
  // The ball starts high on the left (60, 60) and falls freely for these frames.
  const vys = [];
  for (let i = 0; i < 3; i++) {
    const reading = await stepPage(page, 1);
    expect(reading.ball.vx).toBe(5);
    vys.push(reading.ball.vy);
  }
  expect(fellFrom(vys[0], 30, 0.5), `vy ${vys[0]} is 30 plus some frames of grav 0.5`).toBe(true);
  expect(vys.slice(1).map((vy, i) => vy - vys[i])).toEqual([0.5, 0.5]);
  expect((await probe(page)).segments).toHaveLength(2);
});

test("ch14_04 (no numSegments of its own) with numSegments=100000 keeps its six segments", async ({ page }) => {
  await openWithin(page, "/web/example.html?name=ch14_04&numSegments=100000", paramNotices);
  expect(await notices(page)).toEqual(['"numSegments" is not a parameter of ch14_04 (it reads segLength): ignored']);
  expect((await probe(page)).segments).toHaveLength(6);
});

test("ch14_01 (no parameters) with an unknown name and a timeout out of bounds", async ({ page }) => {
  await openWithin(page, "/web/example.html?name=ch14_01&segLength=10&timeout=1e300", paramNotices);
  expect(await notices(page)).toEqual([
    '"segLength" is not a parameter of ch14_01 (it reads none): ignored',
    "timeout 1e300 is above 120000: using 120000",
  ]);
  await expect(page.locator("#params-slot")).toContainText("no variables to change");
});

test("the form goes through the same bounds: numSegments 100000 typed in gives 200", async ({ page }) => {
  await openWithin(page, "/web/example.html?name=ch14_07", (p) => p.locator("#params"));
  await expect(page.locator("#param-notices")).toBeHidden();
  await page.locator("#param-numSegments").fill("100000");
  await page.locator("#param-segLength").fill("-1");
  await page.locator("#apply-params").click();
  await stageState(page, "ready", MOVIE_MS);
  expect(await notices(page)).toEqual(["numSegments 100000 is above 200: using 200", "segLength -1 is below 5: using 5"]);
  await expect(page).toHaveURL(/numSegments=200&segLength=5$/);
  expect((await probe(page)).segments).toHaveLength(200);
});

for (const [what, search, shown] of [
  ["an unknown example", "name=ch14_99&numSegments=100000", '"ch14_99"'],
  ["an empty name", "name=", '""'],
  ["no name at all", "numSegments=5", '""'],
  ["a very long name", `name=${"x".repeat(5000)}`, `"${"x".repeat(40)}…"`],
  ["an unknown name given first", "name=ch14_99&name=ch14_07", '"ch14_99"'],
]) {
  test(`the example page with ${what} says which examples exist`, async ({ page }) => {
    await openWithin(page, `/web/example.html?${search}`, failure);
    await expect(failure(page)).toContainText(`No example named ${shown}`);
    await expect(failure(page)).toContainText("Known examples: ch14_01, ch14_02");
  });
}

// ---------- the side-by-side view ----------

test("the side-by-side view with an unknown example, a huge one and a repeated one", async ({ page }) => {
  await openWithin(page, "/web/compare.html?a=ch14_07&b=ch14_99", failure);
  await expect(failure(page)).toContainText('No example named "ch14_99"');
  await openWithin(page, `/web/compare.html?a=${"9".repeat(5000)}&b=`, failure);
  await expect(failure(page)).toContainText(`No example named "${"9".repeat(40)}…" or ""`);

  await openWithin(page, "/web/compare.html?a=ch14_06&a=ch14_99&b=ch14_09&numSegments=100000", pageNotices);
  await stagesReady(page, 2, MOVIE_MS);
  expect(await notices(page, "#page-notices")).toEqual([
    'a is given 2 times: using the first, "ch14_06"',
    '"numSegments" is not a parameter of the side-by-side view (it reads a, b): ignored',
  ]);
  expect((await probe(page, 0)).segments).toHaveLength(2);
});

// ---------- a movie on its own: IkProbe keeps FlashVars within the same bounds ----------

async function probeTraces(page) {
  return (await traces(page)).filter((line) => line.startsWith("IkProbe:"));
}

// Opens the movie in the worker's test harness page with raw FlashVars and runs its first frame,
// where IkProbe.watch() reads them.
async function openAlone(harness, name, flashvars) {
  const started = Date.now();
  await openInHarness(harness, `/swf/${name}.swf`, { flashvars });
  const reading = await stepFrame(harness.page);
  expect(Date.now() - started, `${name} with ${flashvars} answered`).toBeLessThan(MOVIE_MS);
  return reading;
}

test("a movie on its own: numSegments=100000 attaches 200 segments (ch14_05) and says so", async ({ harness }) => {
  const { page } = harness;
  const reading = await openAlone(harness, "ch14_05", "numSegments=100000");
  expect(reading.segments).toHaveLength(200);
  expect(await probeTraces(page)).toEqual(["IkProbe: FlashVar numSegments 100000 is above 200: using 200"]);
  expectNoConsoleErrors(harness.errors);
});

test("a movie on its own: the probe attaches up to 200 (ch14_07), rounds a count, bounds a length", async ({ harness }) => {
  const { page } = harness;
  let reading = await openAlone(harness, "ch14_07", "numSegments=1e9&segLength=-7");
  expect(reading.segments).toHaveLength(200);
  expect(await probeTraces(page)).toEqual([
    "IkProbe: FlashVar numSegments 1e9 is above 200: using 200",
    "IkProbe: FlashVar segLength -7 is below 5: using 5",
  ]);
  reading = await openAlone(harness, "ch14_07", "numSegments=3.5&segLength=250");
  for (let i = 0; i < 3; i++) reading = await stepFrame(page);
  expect(reading.segments).toHaveLength(4);
  expect(Math.abs(distance(reading.segments[0], reading.segments[1]) - 200)).toBeLessThan(0.15);
  expect(await probeTraces(page)).toEqual([
    "IkProbe: FlashVar numSegments 3.5 is not a whole number: using 4",
    "IkProbe: FlashVar segLength 250 is above 200: using 200",
  ]);
});

test("a movie on its own: values that are no finite number are ignored, the book's stand (ch14_08)", async ({ harness }) => {
  const { page } = harness;
  const long = "7".repeat(400) + "x";
  let reading = await openAlone(harness, "ch14_08", `vx=abc&grav=1e400&bounce=&numSegments=NaN&segLength=${long}&vy=40`);
  expect(await probeTraces(page)).toEqual([
    'IkProbe: FlashVar numSegments "NaN" is not a finite number: ignored',
    `IkProbe: FlashVar segLength "${"7".repeat(40)}..." is not a finite number: ignored`,
    'IkProbe: FlashVar vx "abc" is not a finite number: ignored',
    "IkProbe: FlashVar vy 40 is above 30: using 30",
    'IkProbe: FlashVar grav "1e400" is not a finite number: ignored',
    'IkProbe: FlashVar bounce "" is not a finite number: ignored',
  ]);
  expect(reading.segments).toHaveLength(2);
  expect(reading.ball.vx).toBe(5);
  expect(fellFrom(reading.ball.vy, 30, 0.5), `vy ${reading.ball.vy} is 30 plus some frames of grav 0.5`).toBe(true);
  const before = reading.ball.vy;
  reading = await stepFrame(page);
  expect(reading.ball.vy - before).toBe(0.5);
});

test("the test harness keeps a player size from its URL within bounds", async ({ page }) => {
  await openMovie(page, "/swf/ch14_01.swf", { width: 100000, height: "tall" });
  expect(await page.evaluate(() => window.harness.notices)).toEqual([
    "w 100000 is above 4000: using 4000",
    "h \"tall\" is not a number: using the harness's 400",
  ]);
  const box = await page.locator("#stage ruffle-player").boundingBox();
  expect([Math.round(box.width), Math.round(box.height)]).toEqual([4000, 400]);
});
