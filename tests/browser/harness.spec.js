// Tests of the harness itself (web/lib/clock.js, web/lib/movie.js,
// web/test-harness.html) on a hand-assembled SWF (tests/fixtures/fixture-swf.js),
// so they don't depend on the project's compiler.
import { expect } from "@playwright/test";
import { buildFixtureSwf } from "../fixtures/fixture-swf.js";
import {
  collectConsoleErrors,
  expectNoConsoleErrors,
  moveMouseOnStage,
  openInHarness,
  openMovie,
  readProbe,
  stepAlong,
  stepFrame,
  test,
  traces,
} from "./helpers.js";
import { standardPath } from "./paths.js";

const FIXTURE_URL = "/fixture/probe.swf";
const fixture = buildFixtureSwf();

async function serveFixture(page) {
  await page.route(`**${FIXTURE_URL}`, (route) =>
    route.fulfill({ status: 200, contentType: "application/x-shockwave-flash", body: fixture }),
  );
}

// The page a fresh test opens: the harness plays the movie its URL names.
test("harness on a hand-made SWF, opened by its URL: the paused clock runs no frame by itself", async ({ page }) => {
  const errors = collectConsoleErrors(page);
  await serveFixture(page);
  const first = await openMovie(page, FIXTURE_URL);
  await page.waitForTimeout(300);
  expect((await readProbe(page)).frame).toBe(first.frame);
  // Hidden while Ruffle started (web/lib/movie.js startRuffle), and back once it has.
  expect(await page.evaluate(() => typeof window.ReadableStreamDefaultController)).toBe("function");
  expectNoConsoleErrors(errors);
});

// The same movie opened again and again in the worker's one harness page (harness.open), as the
// frame-by-frame specs open theirs: each open starts as a fresh page would.
test.describe("harness on a hand-made SWF, opened in the worker's harness page", () => {
  let page;
  test.beforeEach(async ({ harness }) => {
    page = harness.page;
    await serveFixture(page);
  });
  test.afterEach(async ({ harness }) => {
    await page.unroute(`**${FIXTURE_URL}`);
    expectNoConsoleErrors(harness.errors);
  });

  test("paused clock runs no frame by itself", async ({ harness }) => {
    const first = await openInHarness(harness, FIXTURE_URL);
    await page.waitForTimeout(300);
    expect((await readProbe(page)).frame).toBe(first.frame);
  });

  test("stepFrame moves exactly one frame, 100 times, and each frame traces once", async ({ harness }) => {
    const first = await openInHarness(harness, FIXTURE_URL);
    const tracedBefore = (await traces(page)).length;
    // The 100 steps run in the page, one after another, each reading the probe before it steps.
    const frames = await page.evaluate(() => Array.from({ length: 100 }, () => window.harness.movie.stepFrame().frame));
    for (let i = 1; i <= 100; i++) expect(frames[i - 1], `step ${i}`).toBe(first.frame + i);
    const traced = (await traces(page)).slice(tracedBefore);
    expect(traced).toEqual(Array.from({ length: 100 }, (_, i) => `frame ${first.frame + i + 1}`));
  });

  // While playing, the clock hands Ruffle the display's frames. Where they add up to a whole number
  // of movie frames (a 60 Hz display and 24 fps meet every 166.7 ms), Ruffle's accumulator can sit
  // a rounding error short of a frame: one whole frame more, in one advance, runs two there.
  test("stepFrame moves one frame where the time played left the player a rounding error short of one", async ({ harness }) => {
    const played = {
      "10 display frames at 60 Hz": Array(10).fill(1000 / 60),
      "two ticks of 125 ms": [125, 125],
      "five ticks of 50 ms": Array(5).fill(50),
    };
    for (const [how, ticks] of Object.entries(played)) {
      const moved = {};
      for (const stepper of ["one advance of a frame and a hair", "stepFrame"]) {
        await openInHarness(harness, FIXTURE_URL);
        moved[stepper] = await page.evaluate(({ ticks, whole }) => {
          const { clock, movie } = window.harness;
          for (const ms of ticks) clock.advance(ms);
          const before = movie.readProbe().frame;
          if (whole) clock.advance(clock.frameMs + 1e-6); else movie.stepFrame(before);
          return movie.readProbe().frame - before;
        }, { ticks, whole: stepper !== "stepFrame" });
      }
      expect(moved, how).toEqual({ "one advance of a frame and a hair": 2, stepFrame: 1 });
    }
  });

  test("snapshot shape: no segments, no ball", async ({ harness }) => {
    const first = await openInHarness(harness, FIXTURE_URL);
    expect(first.segments).toEqual([]);
    expect(first.ball).toBeNull();
  });

  test("_xmouse/_ymouse: whole pixels, ties to even; moves outside the player unseen", async ({ harness }) => {
    await openInHarness(harness, FIXTURE_URL);
    const cases = [
      { to: [100, 200], seen: [100, 200] },
      { to: [100.5, 200.5], seen: [100, 200] },
      { to: [101.5, 203.5], seen: [102, 204] },
      { to: [10.25, 20.75], seen: [10, 21] },
      { to: [-20, 100], seen: [10, 21] }, // left of the player
      { to: [300, 450], seen: [10, 21] }, // below it
      { to: [549, 399], seen: [549, 399] },
    ];
    for (const { to, seen } of cases) {
      await moveMouseOnStage(page, to[0], to[1]);
      const snapshot = await stepFrame(page);
      expect([snapshot.mouseX, snapshot.mouseY], `mouse moved to ${to}`).toEqual(seen);
    }
  });

  // What the frame-by-frame specs rely on (helpers.js stepAlong): the page's own pointer
  // (web/lib/pointer.js) gives the movie what the real pointer gives, move for move, on and off the
  // player, and where the browser's 32-bit float decides the pixel (101.4999999 arrives as 101.5).
  test("the page's pointer gives the movie what the real pointer gives, move for move", async ({ harness }) => {
    const points = [
      ...standardPath({ x: 275, y: 200 }, 120),
      { x: 101.4999999, y: 203.4999999 },
      { x: 101.45, y: 203.45 },
      { x: -20, y: 100 },
      { x: 101.4999999, y: 50 },
    ];
    await openInHarness(harness, FIXTURE_URL);
    const real = [];
    for (const point of points) {
      await moveMouseOnStage(page, point.x, point.y);
      real.push(await stepFrame(page));
    }
    const again = await openInHarness(harness, FIXTURE_URL);
    const synthetic = await stepAlong(page, again.frame, points);
    const mouse = (snapshot) => [snapshot.mouseX, snapshot.mouseY];
    expect(synthetic.map(mouse)).toEqual(real.map(mouse));
    expect(real.map(mouse)[points.length - 4], "101.4999999, 203.4999999 as a 32-bit float").toEqual([102, 204]);
  });

  test("play() runs at the movie's frame rate, pause() stops it", async ({ harness }) => {
    const first = await openInHarness(harness, FIXTURE_URL);
    const { elapsedFrames, seen, seenAfter } = await page.evaluate(async () => {
      const { clock, movie } = window.harness;
      // afterEachFrame: once per real animation frame while playing, after the movie's callback ran.
      const seen = [];
      const stop = clock.afterEachFrame(() => seen.push(movie.readProbe().frame));
      clock.play();
      await new Promise((resolve) => setTimeout(resolve, 1000));
      clock.pause();
      const elapsedFrames = movie.readProbe().frame;
      const count = seen.length;
      clock.advance(clock.frameMs);
      stop();
      clock.play();
      await new Promise((resolve) => setTimeout(resolve, 100));
      clock.pause();
      return { elapsedFrames, seen: seen.slice(0, count), seenAfter: seen.length - count };
    });
    // 24 fps for about a second; generous bounds for a loaded machine.
    expect(elapsedFrames - first.frame).toBeGreaterThan(8);
    expect(elapsedFrames - first.frame).toBeLessThan(40);
    expect(seen.length, "afterEachFrame calls while playing").toBeGreaterThan(8);
    expect(seen.at(-1), "the last call saw the frame the movie was paused on").toBe(elapsedFrames);
    expect(seenAfter, "calls when paused, stepped by hand, or after stop()").toBe(0);
    const held = (await readProbe(page)).frame;
    await page.waitForTimeout(300);
    expect((await readProbe(page)).frame).toBe(held);
  });
});

test("a missing SWF fails with a message naming the file", async ({ page }) => {
  await page.goto("/web/test-harness.html?swf=/swf/no_such_movie.swf");
  const ready = await page.evaluate(() => window.harness.ready);
  expect(ready.ok).toBe(false);
  expect(ready.error).toContain("/swf/no_such_movie.swf");
  expect(ready.error).toContain("404");
});

// Pages of one worker share a browser profile and a tab (helpers.js): what one test's page stores,
// and what the test does to the tab, must not reach the next test's page; and the tab a test uses,
// its page's or the harness's, is the one in front. Serial: the tests run in this order, in one
// worker, the harness opened before the tests' pages and brought back in front after them.
const heardByTheFirstTest = [];
test.describe.serial("a test's tab starts without what the test before stored or did, and in front", () => {
  test("the harness page gets the display's animation frames", async ({ harness }) => {
    expect(await harnessFramesInASecond(harness), "animation frames in 1 s").toBeGreaterThanOrEqual(MIN_FRONT_FRAMES);
  });

  test("a page stores a cookie, localStorage, sessionStorage, IndexedDB and Cache Storage; the test routes, listens and points", async ({ page }) => {
    await page.goto("/web/index.html");
    const stored = await page.evaluate(async () => {
      document.cookie = "left=behind; max-age=3600";
      localStorage.setItem("left", "behind");
      sessionStorage.setItem("left", "behind");
      await new Promise((resolve, reject) => {
        const open = indexedDB.open("left-behind", 1);
        open.onupgradeneeded = () => open.result.createObjectStore("things");
        open.onsuccess = () => { open.result.close(); resolve(); };
        open.onerror = () => reject(open.error);
      });
      await (await caches.open("left-behind")).put("/left", new Response("behind"));
      return { cookie: document.cookie, local: localStorage.length, session: sessionStorage.length,
        databases: (await indexedDB.databases()).length, caches: (await caches.keys()).length };
    });
    expect(stored).toEqual({ cookie: "left=behind", local: 1, session: 1, databases: 1, caches: 1 });
    page.on("console", (message) => heardByTheFirstTest.push(message.text()));
    await page.route("**/web/index.html", (route) => route.fulfill({ contentType: "text/html", body: "routed" }));
    await page.goto("/web/index.html");
    await expect(page.locator("body")).toHaveText("routed");
    await page.mouse.move(300, 200);
  });

  test("the next test's page finds none of it", async ({ page }) => {
    await page.goto("/web/index.html");
    await expect(page.locator("#catalogue tr[data-example]").first(), "the index itself, not the first test's route").toBeVisible();
    const found = await page.evaluate(async () => {
      console.log("heard only by this test");
      return { cookie: document.cookie, local: localStorage.length, session: sessionStorage.length,
        databases: (await indexedDB.databases()).map((database) => database.name), caches: await caches.keys(),
        history: history.length, hovered: document.querySelectorAll(":hover").length };
    });
    // A new tab's history holds about:blank and the page; nothing is under a pointer that has not moved.
    expect(found).toEqual({ cookie: "", local: 0, session: 0, databases: [], caches: [], history: 2, hovered: 0 });
    expect(heardByTheFirstTest, "console messages heard by the first test's listener").toEqual([]);
    // The pointer starts from the tab's top-left corner, as in a new tab: a move in two steps to (10, 10) passes (5, 5).
    await page.evaluate(() => { window.moves = []; addEventListener("mousemove", (event) => window.moves.push([event.clientX, event.clientY])); });
    await page.mouse.move(10, 10, { steps: 2 });
    expect(await page.evaluate(() => window.moves)).toEqual([[5, 5], [10, 10]]);
  });

  // Chromium gives a tab that is not in front an animation frame a second or less.
  test("the harness page, used after a test's page, gets the display's animation frames", async ({ harness }) => {
    expect(await harnessFramesInASecond(harness), "animation frames in 1 s").toBeGreaterThanOrEqual(MIN_FRONT_FRAMES);
  });
});

// A third of a 60 Hz display's frames, for a loaded machine; a tab not in front gets 10 or fewer.
const MIN_FRONT_FRAMES = 20;

// The real animation frames the harness page gets in a second, its clock playing a movie.
async function harnessFramesInASecond(harness) {
  await openInHarness(harness, "/swf/ch14_01.swf");
  return harness.page.evaluate(async () => {
    const { clock } = window.harness;
    let count = 0;
    const stop = clock.afterEachFrame(() => count++);
    clock.play();
    await new Promise((resolve) => setTimeout(resolve, 1000));
    clock.pause();
    stop();
    return count;
  });
}
