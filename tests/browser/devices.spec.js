// The pages on a phone (Pixel 7, 412 x 839) and a tablet (iPad Mini, 768 x 1024), emulated in
// Chromium with the device's touch, pixel ratio and user agent (playwright.config.js's "phone" and
// "tablet" projects, which run this file alone): every page kind fits the screen, the stage keeps
// the movie's aspect, the transport's buttons are big enough for a finger, a finger dragged on the
// stage moves the arm, and Test Movie plays. axe-core runs on the phone's index and example page
// (the side-by-side page's scan, on the desktop in reader.spec.js, is the costliest: 30 s here on a
// loaded machine); the desktop's checks are in reader.spec.js.

import { expect } from "@playwright/test";
import {
  MOVIE, distance, framesAdvance, openCompareWithSources, openExample, pagePoint, probe, seriousAxeFindings,
  stageBox, test, testOutcome, tipOf, watchProblems,
} from "./page-helpers.js";
import { PROMPT } from "./helpers.js";

// The smallest target WCAG 2.5.8 allows, in CSS pixels.
const TARGET_SIZE = 24;
// ch14_07's segment length (the book's segLength = 60).
const SEG_LENGTH = 60;

// The page is no wider than the screen: nothing makes it scroll sideways.
async function expectFits(page) {
  const { scrollWidth, innerWidth } = await page.evaluate(() => ({
    scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth }));
  expect(scrollWidth, `the page's width on a ${innerWidth} px screen`).toBeLessThanOrEqual(innerWidth);
}

// Each stage is the movie's shape, 550:400, no wider than the movie, and its player fills it.
async function expectStagesInShape(page, count) {
  for (let index = 0; index < count; index++) {
    const box = await stageBox(page, index);
    expect(box.width).toBeLessThanOrEqual(MOVIE.width);
    expect(Math.abs(box.height - (box.width * MOVIE.height) / MOVIE.width), `stage ${index}'s height against its width`).toBeLessThan(1);
    const player = await page.locator(".stage ruffle-player").nth(index).boundingBox();
    expect([player.width, player.height]).toEqual([box.width, box.height]);
  }
}

// A finger on the touch screen (CDP's touch events: Playwright's own touchscreen only taps).
async function fingerDown(page, at) {
  const session = await page.context().newCDPSession(page);
  const send = (type, point) => session.send("Input.dispatchTouchEvent", { type, touchPoints: point ? [{ x: point.x, y: point.y, id: 1 }] : [] });
  await send("touchStart", at);
  let where = at;
  return {
    async moveTo(to, steps = 8) {
      const from = where;
      for (let i = 1; i <= steps; i++) await send("touchMove", { x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps });
      where = to;
    },
    async lift() {
      await send("touchEnd");
      await session.detach();
    },
  };
}

// The example page first: it starts Ruffle in the device's new profile with one movie, and the
// side-by-side page's two then start from the compiled code (two movies starting Ruffle at once in a
// new profile took over 30 s on a loaded machine).
test("an example page fits the screen, its buttons take a finger, a finger drags the arm, and Test Movie plays", async ({ page }, testInfo) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  await test.step("the page fits, the stage keeps the movie's shape, the code panel is below the movie", async () => {
    await expectFits(page);
    await expectStagesInShape(page, 1);
    const stage = await stageBox(page);
    const code = await page.locator("#source").boundingBox();
    expect(code.y, "the code panel below the movie").toBeGreaterThan(stage.y + stage.height);
  });
  await test.step(`the transport's buttons are at least ${TARGET_SIZE} x ${TARGET_SIZE} px`, async () => {
    for (const id of ["play-pause", "step", "restart"]) {
      const box = await page.locator(`#${id}`).boundingBox();
      expect([box.width, box.height].every((side) => side >= TARGET_SIZE), `#${id} is ${box.width} x ${box.height}`).toBe(true);
    }
  });
  if (testInfo.project.name === "phone") {
    await test.step("axe-core finds nothing serious", async () => expect(await seriousAxeFindings(page)).toEqual([]));
    await page.locator("#play-pause").tap();
    await expect(page.locator("#play-pause")).toHaveAttribute("aria-pressed", "true");
  }
  await test.step("a finger dragged on the stage moves the movie's pointer and the arm's tip to it, the page staying put", async () => {
    await page.locator(".stage").scrollIntoViewIfNeeded();
    const scrolled = await page.evaluate(() => window.scrollY);
    // The arm's base is at (275, 200); both points are within its reach of 120.
    const [start, goal] = [{ x: 230, y: 250 }, { x: 330, y: 150 }];
    const finger = await fingerDown(page, await pagePoint(page, start.x, start.y));
    await finger.moveTo(await pagePoint(page, goal.x, goal.y));
    // One page pixel is 550 / (the stage's width) movie pixels: the movie reads the finger to that.
    const pixel = MOVIE.width / (await stageBox(page)).width;
    await expect.poll(async () => distance(await probe(page).then((r) => ({ x: r.mouseX, y: r.mouseY })), goal), { timeout: 5000, ...PROMPT })
      .toBeLessThanOrEqual(pixel);
    await expect.poll(async () => distance(tipOf((await probe(page)).segments[0], SEG_LENGTH), goal), { timeout: 5000, ...PROMPT })
      .toBeLessThan(2);
    await finger.lift();
    expect(await page.evaluate(() => window.scrollY), "the page did not scroll under the finger").toBe(scrolled);
  });
  await test.step("Test Movie, tapped, compiles the class and plays it", async () => {
    await page.getByRole("button", { name: "Test Movie" }).tap();
    await testOutcome(page, "playing");
    await expect(page.locator(".stage")).toHaveAttribute("data-movie", "tested");
    await framesAdvance(page);
  });
  expect(problems).toEqual([]);
});

test("the index fits the screen, and axe-core finds nothing serious", async ({ page }, testInfo) => {
  const problems = watchProblems(page);
  await page.goto("/web/index.html");
  await expect(page.locator("#catalogue tr[data-example]").first()).toBeVisible();
  await expectFits(page);
  if (testInfo.project.name === "phone") expect(await seriousAxeFindings(page)).toEqual([]);
  expect(problems).toEqual([]);
});

test("the side-by-side page stacks its movies and fits the screen, its listings open", async ({ page }) => {
  const problems = watchProblems(page);
  await openCompareWithSources(page);
  await expectFits(page);
  await expectStagesInShape(page, 2);
  const [first, second] = [await stageBox(page, 0), await stageBox(page, 1)];
  expect(second.y, "the second movie below the first").toBeGreaterThan(first.y + first.height);
  expect(problems).toEqual([]);
});
