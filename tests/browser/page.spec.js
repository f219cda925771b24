// The teach-along pages, driven in Chromium: every page loads and plays, the controls do what they
// say, parameters reach the movie, overlays sit on the segments, failures are reported on the page,
// and nothing is fetched from anywhere but the local server.
//
// Expected values come from the book (order and figures through the catalogue, examples.json;
// segLength, numSegments, grav) and from the test's own arithmetic on the movie's readings, never
// from the page's code.

import { expect } from "@playwright/test";
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { classifyLines } from "../../web/app/book-lines.js";
import { splitHighlightedLines } from "../../web/app/highlight-lines.js";
import { reachTargets, reachCircle } from "../../web/app/geometry.js";
import {
  ROOT, RAD, bookLineCount, distance, editorOf, frameCount, framesAdvance, openExample, overlayAlphaNear, pause, pointAt,
  probe, shownLines, stageBox, stageState, stagesReady, step, test, testMovieSwf, tipOf, watchProblems,
} from "./page-helpers.js";
import { PROMPT } from "./helpers.js";
import catalogue from "../../examples.json" with { type: "json" };

// The chapter's examples in the book's order, with the figure each goes with (null: no figure), then
// the exercises beyond it: [name, className, figure], as the catalogue lists them
// (tests/unit/catalogue.test.js holds its order and figures to the book's text).
const beyond = catalogue.parts.at(-1);
const entry = ({ name, className, figure }) => [name, className, figure];
const BOOK = catalogue.examples.filter((example) => example.part !== beyond).map(entry);
const EXERCISES = catalogue.examples.filter((example) => example.part === beyond).map(entry);

// The pages are laid out for a desktop window: the movie and the code side by side.
test.use({ viewport: { width: 1280, height: 900 } });

// ---------- the page's pure parts, without a browser ----------

test("book markers: regions, carried-over code, and files without or with broken markers", () => {
  const lines = [
    "class A {", "// book: begin", "x", "y", "// book: end", "  // from ch14_03: begin", "z", "  // from ch14_03: end", "}",
  ];
  expect(classifyLines(lines)).toEqual([null, "marker", "book", "book", "marker", "marker", "from", "marker", null]);
  expect(classifyLines(["a", "b"])).toEqual([null, null]);
  expect(classifyLines(["//BOOK:Begin", "a", "b"])).toEqual(["marker", "book", "book"]);
  expect(classifyLines(["// book: end", "a"])).toEqual([null, null]);
});

test("highlighted HTML splits into lines that each close the spans they open", () => {
  const html = '<span class="c">/* one\ntwo */</span> x\n<span class="k">var</span> y';
  expect(splitHighlightedLines(html)).toEqual([
    '<span class="c">/* one</span>',
    '<span class="c">two */</span> x',
    '<span class="k">var</span> y',
  ]);
});

test("tx, ty climb the chain as the chapter computes them", () => {
  // seg0 at (100, 0) pointing right at the target (160, 0); seg1 at (40, 0), also pointing right.
  const segments = [{ x: 100, y: 0, rotation: 0 }, { x: 40, y: 0, rotation: 0 }];
  const targets = reachTargets(segments, { x: 160, y: 0 }, 60);
  expect(targets.map(({ point }) => [point.x, point.y])).toEqual([[100, 0], [40, 0]]);
  const turned = reachTargets([{ x: 0, y: 0, rotation: 90 }], { x: 0, y: 100 }, 60);
  expect(turned[0].point.x).toBeCloseTo(0, 9);
  expect(turned[0].point.y).toBeCloseTo(40, 9);
  expect(reachCircle(segments, 60)).toEqual({ x: 40, y: 0, r: 120 });
});

// ---------- index ----------

test("the index lists every example in the book's order, with its figure, and links to it", async ({ page }) => {
  const problems = watchProblems(page);
  await page.goto("/web/index.html");
  const rows = page.locator("#catalogue table.catalogue tr[data-example]");
  await expect(rows).toHaveCount(BOOK.length);
  expect(await rows.evaluateAll((nodes) => nodes.map((node) => node.dataset.example))).toEqual(BOOK.map(([name]) => name));
  for (const [index, [, className, figure]] of BOOK.entries()) {
    const row = rows.nth(index);
    await expect(row).toContainText(`${className}.as`);
    if (figure) await expect(row.locator(".figure")).toContainText(figure);
    else await expect(row.locator(".figure")).toHaveText("—");
    await expect(row.locator("td").nth(3)).not.toBeEmpty();
  }
  await rows.nth(8).locator("a").first().click();
  await expect(page).toHaveURL(/example\.html\?name=ch14_07$/);
  await expect(page.locator("h1")).toContainText("Reaching for the mouse");
  expect(problems).toEqual([]);
});

test("the index's Beyond the chapter section lists the exercises, saying they are not the book's code", async ({ page }) => {
  const problems = watchProblems(page);
  await page.goto("/web/index.html");
  const section = page.locator("#beyond");
  await expect(section.locator("h2")).toHaveText("Beyond the chapter");
  await expect(section).toContainText("this project's answers, not the book's code");
  const rows = section.locator("tr[data-example]");
  expect(await rows.evaluateAll((nodes) => nodes.map((node) => node.dataset.example))).toEqual(EXERCISES.map(([name]) => name));
  for (const [index, [, className]] of EXERCISES.entries()) {
    await expect(rows.nth(index)).toContainText(`${className}.as`);
    await expect(rows.nth(index).locator(".num")).toHaveText(String(BOOK.length + index + 1));
  }
  await rows.nth(1).locator("a").first().click();
  await expect(page).toHaveURL(/example\.html\?name=basketball$/);
  await expect(page.locator(".meta")).toContainText("this project's answer, not the book's code");
  await expect(page.locator(".explanation").first()).toContainText("basketball");
  expect(problems).toEqual([]);
});

// ---------- every example ----------

// What an example page shows once loaded, read without touching it: each example's page is opened
// once and every fact is a step of its own, so a failure names the fact and the example.
const READ_ONLY_FACTS = {
  ch14_01: [
    ["the book's listing is what is marked: the four lines of onEnterFrame are inside the marks", async (page) => {
      const marked = await page.locator("#source .cm-line.line-book").allTextContents();
      const text = marked.map((line) => line.trim());
      for (const line of [
        "var dx:Number = _xmouse - seg0._x;",
        "var dy:Number = _ymouse - seg0._y;",
        "var angle:Number = Math.atan2(dy, dx);",
        "seg0._rotation = angle * 180 / Math.PI;",
      ]) expect(text, "a line of the book's listing marked").toContain(line);
      expect(text, "main() is not the book's").not.toContain("static function main(mc:MovieClip):Void");
    }],
    ["while the frames advance with the pointer away, the live table is not rewritten (its values stay), and the page takes a whole reading once a frame", async (page) => {
      const counted = await page.evaluate(async () => {
        const table = document.querySelector("table.segments");
        let mutations = 0;
        const observer = new MutationObserver((records) => { mutations += records.length; });
        observer.observe(table, { subtree: true, childList: true, characterData: true });
        // Ruffle defines the callback read-only (but configurable) on the player element.
        const { player } = window.teachAlong.views[0].movie;
        const callback = Object.getOwnPropertyDescriptor(player, "ikProbe");
        let readings = 0;
        const counting = (...args) => { readings++; return callback.value.apply(player, args); };
        Object.defineProperty(player, "ikProbe", { ...callback, value: counting });
        const frame = () => Number(/\d+/.exec(document.querySelector("#frame-counter").textContent)[0]);
        const first = frame();
        while (frame() < first + 12) await new Promise((resolve) => setTimeout(resolve, 20));
        observer.disconnect();
        Object.defineProperty(player, "ikProbe", callback);
        return { mutations, readings, frames: frame() - first };
      });
      expect(counted.frames).toBeGreaterThanOrEqual(12);
      expect(counted.mutations, `DOM mutations of the table over ${counted.frames} frames`).toBe(0);
      // At 60 looks a second and 24 frames, reading at every look would take about 2.5 a frame.
      expect(counted.readings, `whole readings over ${counted.frames} frames`).toBeLessThanOrEqual(counted.frames + 1);
    }],
  ],
  ch14_05: [
    ["the book's numSegments: 50 segments attached", async (page) => {
      expect((await probe(page)).segments).toHaveLength(50);
    }],
  ],
};

// What Test Movie of the book's code shows beside the movie.
const AFTER_TEST_MOVIE_FACTS = {
  ch14_07: [
    ["the Flash 8 scoping warning is shown for every use of the loop's i, and the movie plays", async (page) => {
      const lines = readFileSync(join(ROOT, "as2", "Ch14_07.as"), "utf8").split("\n");
      // The book's `for(i = numSegments-1; …)` uses the i of the loop before it.
      const lineNumber = lines.findIndex((line) => /for\s*\(i = numSegments/.test(line)) + 1;
      // Every use of that i is warned: the three in the loop's head, the two in its body (two lines on).
      const uses = [lineNumber, lineNumber + 2].flatMap((number) =>
        [...lines[number - 1].matchAll(/\bi\b/g)].map((match) => `${number}: characters ${match.index}-${match.index + 1}`));
      expect(uses).toHaveLength(5);
      await expect(page.getByRole("alert").locator("li.warning")).toHaveText(uses.map((where) =>
        `Ch14_07.as:${where} : Warning Local variable i used outside of the block declaring it`));
      await expect(editorOf(page).locator(".cm-lintRange-warning")).toHaveCount(5);
      await expect(page.locator(".stage")).toHaveAttribute("data-movie", "tested");
      await framesAdvance(page);
    }],
  ],
};

for (const [name, className] of [...BOOK, ...EXERCISES]) {
  test(`${name}: the movie plays beside its source, the book's lines marked, and Test Movie compiles it`, async ({ page }) => {
    const problems = watchProblems(page);
    await openExample(page, name);
    await test.step("the player is 550 × 400", async () => {
      const size = await page.locator(".stage ruffle-player, .stage ruffle-embed, .stage ruffle-object").first().boundingBox();
      expect([Math.round(size.width), Math.round(size.height)]).toEqual([550, 400]);
    });
    await test.step("the movie plays, and the table has a row per segment", async () => {
      const first = await frameCount(page);
      await expect.poll(() => frameCount(page), { timeout: 5000, ...PROMPT }).toBeGreaterThan(first + 5);
      const reading = await probe(page);
      expect(reading.segments.length).toBeGreaterThan(0);
      await expect(page.locator("table.segments tbody tr")).toHaveCount(reading.segments.length);
    });
    await test.step("the class is in the editor, coloured: keywords are not in the plain text colour", async () => {
      const editor = page.locator("#source").getByLabel("ActionScript source");
      await expect(editor.locator(".cm-line").first()).toBeVisible();
      const colours = await editor.evaluate((node) => {
        const keyword = [...node.querySelectorAll(".cm-line span")].find((span) => span.textContent === "function");
        return [getComputedStyle(keyword).color, getComputedStyle(node).color];
      });
      expect(colours[0]).not.toBe(colours[1]);
    });
    await test.step("every line of the class is in the editor, numbered, editable, the book's lines marked", async () => {
      await expect(editorOf(page)).toHaveAttribute("contenteditable", "true");
      const lines = await shownLines(page);
      const file = readFileSync(join(ROOT, "as2", `${className}.as`), "utf8");
      expect(lines.numbers).toEqual(file.split("\n").map((_, index) => index + 1));
      expect(lines.book).toBe(bookLineCount(className));
      if (EXERCISES.some(([exercise]) => exercise === name)) {
        // No line of an exercise is marked as the book's; what it carries over is marked as such.
        expect(bookLineCount(className)).toBe(0);
        expect(lines.from).toBeGreaterThan(10);
      }
    });
    for (const [fact, check] of READ_ONLY_FACTS[name] ?? []) await test.step(fact, () => check(page));
    // Last, as it replaces the movie: the book's code as it stands compiles and plays.
    await test.step("Test Movie compiles the book's code into the committed SWF, byte for byte, and it plays", async () => {
      const served = await testMovieSwf(page, name);
      expect(served.equals(readFileSync(join(ROOT, "swf", `${name}.swf`))), `Test Movie's SWF is swf/${name}.swf`).toBe(true);
      await expect(page.locator(".stage")).toHaveAttribute("data-movie", "tested");
      await expect(page.getByRole("alert").locator("li.error")).toHaveCount(0);
      await framesAdvance(page);
      expect((await probe(page)).segments.length).toBeGreaterThan(0);
    });
    for (const [fact, check] of AFTER_TEST_MOVIE_FACTS[name] ?? []) await test.step(fact, () => check(page));
    expect(problems).toEqual([]);
  });
}

// ---------- transport ----------

test("pause holds the movie, step advances exactly one frame, play resumes, restart starts over; space and → do the same", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  await pointAt(page, 420, 120);
  await pause(page);

  const held = await frameCount(page);
  const heldReading = await probe(page);
  await page.waitForTimeout(800);
  expect(await frameCount(page)).toBe(held);
  expect((await probe(page)).frame).toBe(heldReading.frame);

  for (let i = 1; i <= 6; i++) {
    await page.locator("#step").click();
    await expect(page.locator("#frame-counter")).toHaveText(`frame ${held + i}`);
    expect((await probe(page)).frame).toBe(heldReading.frame + i);
  }
  await page.waitForTimeout(400);
  expect(await frameCount(page)).toBe(held + 6);

  await page.locator("#play-pause").click();
  await expect.poll(() => frameCount(page), { timeout: 5000, ...PROMPT }).toBeGreaterThan(held + 12);

  await page.waitForTimeout(500);
  const beforeRestart = await frameCount(page);
  await page.locator("#restart").click();
  await stageState(page, "ready");
  expect(await frameCount(page)).toBeLessThan(beforeRestart);

  // The keyboard, once the page (not a control) has the focus: space pauses, → steps one frame.
  await page.locator("h1").click();
  await page.keyboard.press(" ");
  await expect(page.locator("#play-pause")).toHaveAttribute("aria-pressed", "false");
  const paused = await frameCount(page);
  await page.keyboard.press("ArrowRight");
  await expect(page.locator("#frame-counter")).toHaveText(`frame ${paused + 1}`);
  expect(problems).toEqual([]);
});

// ---------- overlays and the live table ----------

test("overlays sit on the joints, the target points and the reach circle, and switch off", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  const length = 60; // the book's segLength
  for (const [x, y] of [[430, 110], [150, 320]]) {
    await pointAt(page, x, y);
    await pause(page);
    await step(page, 3);
    const reading = await probe(page);
    expect([reading.mouseX, reading.mouseY]).toEqual([x, y]);
    const [seg0, seg1] = reading.segments;

    // Joints: both pivots and the tip of seg0.
    for (const point of [seg0, seg1, tipOf(seg0, length)]) {
      expect(await overlayAlphaNear(page, point.x, point.y)).toBeGreaterThan(150);
    }
    // tx, ty as the chapter defines them: t0 from the mouse, t1 from t0.
    const t0 = { x: x - Math.cos(seg0.rotation * RAD) * length, y: y - Math.sin(seg0.rotation * RAD) * length };
    const t1 = { x: t0.x - Math.cos(seg1.rotation * RAD) * length, y: t0.y - Math.sin(seg1.rotation * RAD) * length };
    expect(await overlayAlphaNear(page, t0.x, t0.y, 1)).toBeGreaterThan(150);
    expect(await overlayAlphaNear(page, t1.x, t1.y, 1)).toBeGreaterThan(150);
    // The base seg1 reaches 2 × 60 px: the dashed circle shows on most of its points.
    let onCircle = 0;
    for (let k = 0; k < 36; k++) {
      const angle = (k * 10) * RAD;
      const alpha = await overlayAlphaNear(page, seg1.x + Math.cos(angle) * 120, seg1.y + Math.sin(angle) * 120, 1.5);
      if (alpha > 100) onCircle++;
    }
    expect(onCircle).toBeGreaterThan(18);

    // The table shows the same reading.
    const cells = await page.locator("table.segments tbody tr").first().locator("td").allTextContents();
    expect(Number(cells[1])).toBeCloseTo(seg0.x, 2);
    expect(Number(cells[2])).toBeCloseTo(seg0.y, 2);
    expect(Number(cells[3])).toBeCloseTo(seg0.rotation, 3);
    await page.locator("#play-pause").click();
  }

  await pause(page);
  const reading = await probe(page);
  for (const layer of ["joints", "targets", "circle"]) await page.locator(`#overlay-${layer}`).uncheck();
  for (const point of [reading.segments[0], reading.segments[1], tipOf(reading.segments[0], length)]) {
    expect(await overlayAlphaNear(page, point.x, point.y)).toBe(0);
  }
  await page.locator("#overlay-joints").check();
  expect(await overlayAlphaNear(page, reading.segments[1].x, reading.segments[1].y)).toBeGreaterThan(150);
  expect(problems).toEqual([]);
});

test("a dragged chain offers joints only: no fixed base, no tx, ty", async ({ page }) => {
  await openExample(page, "ch14_04");
  await expect(page.locator("#overlay-joints")).toBeEnabled();
  await expect(page.locator("#overlay-targets")).toBeDisabled();
  await expect(page.locator("#overlay-circle")).toBeDisabled();
  await pointAt(page, 300, 150);
  await pause(page);
  await step(page, 2);
  const reading = await probe(page);
  expect(reading.segments).toHaveLength(6);
  for (const segment of reading.segments) expect(await overlayAlphaNear(page, segment.x, segment.y)).toBeGreaterThan(150);
});

// ---------- parameters ----------

async function applyParams(page, values) {
  for (const [name, value] of Object.entries(values)) await page.locator(`#param-${name}`).fill(String(value));
  await page.locator("#apply-params").click();
  await stageState(page, "ready");
}

test("segLength and numSegments reach ch14_07 through FlashVars: pivots that far apart, that many segments", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  expect((await probe(page)).segments).toHaveLength(2);
  await applyParams(page, { segLength: 40 });
  await expect(page).toHaveURL(/segLength=40/);
  await pointAt(page, 470, 60);
  await pause(page);
  await step(page, 4);
  const reading = await probe(page);
  // seg0's pivot sits segLength from seg1's (to the twip rounding of _x, _y: ±0.1 px).
  expect(Math.abs(distance(reading.segments[0], reading.segments[1]) - 40)).toBeLessThan(0.15);

  await page.locator("#book-params").click();
  await stageState(page, "ready");
  await expect(page).not.toHaveURL(/segLength=/);
  await pointAt(page, 470, 60);
  await pause(page);
  await step(page, 4);
  const book = await probe(page);
  expect(Math.abs(distance(book.segments[0], book.segments[1]) - 60)).toBeLessThan(0.15);

  await applyParams(page, { numSegments: 4 });
  await expect(page).toHaveURL(/numSegments=4/);
  await pause(page);
  await step(page, 2);
  expect((await probe(page)).segments).toHaveLength(4);
  await expect(page.locator("table.segments tbody tr")).toHaveCount(4);
  expect(problems).toEqual([]);
});

// The book's 50 is read in ch14_05's own test above.
test("ch14_05 attaches as many segments as numSegments asks", async ({ page }) => {
  await openExample(page, "ch14_05", "&numSegments=12");
  await expect(page.locator("#param-numSegments")).toHaveValue("12");
  expect((await probe(page)).segments).toHaveLength(12);
});

// Until it bounces or the arm flicks it, the ball's vy grows by exactly grav each frame (vy is the
// timeline's own Number, not rounded like _y). The ball starts high on the left, far from the arm.
async function vyGains(page) {
  await pause(page);
  const vys = [];
  for (let i = 0; i < 4; i++) {
    await step(page);
    vys.push((await probe(page)).ball.vy);
  }
  return vys.slice(1).map((vy, i) => vy - vys[i]);
}

test("grav reaches ch14_08's ball through FlashVars", async ({ page }) => {
  // Opened paused, so the ball is still high up when the test looks at it.
  await openExample(page, "ch14_08", "&paused=1");
  await expect(page.locator("#play-pause")).toHaveAttribute("aria-pressed", "false");
  expect(await frameCount(page)).toBeLessThan(10);
  for (const gain of await vyGains(page)) expect(gain).toBeCloseTo(0.5, 9);
  await openExample(page, "ch14_08", "&grav=2&paused=1");
  await expect(page.locator("#param-grav")).toHaveValue("2");
  for (const gain of await vyGains(page)) expect(gain).toBeCloseTo(2, 9);
});

// ---------- failures are reported on the page ----------

test("a movie is fetched twice: once by the page's check of the file, once by Ruffle", async ({ page }) => {
  const fetched = [];
  page.on("request", (request) => { if (new URL(request.url()).pathname === "/swf/ch14_01.swf") fetched.push(request.url()); });
  await openExample(page, "ch14_01");
  await framesAdvance(page);
  expect(fetched.length, `requests for /swf/ch14_01.swf: ${fetched.join(", ")}`).toBe(2);
});

test("a missing SWF is named on the page with the HTTP status", async ({ page }) => {
  watchProblems(page, { allowFailedLoads: true });
  await page.route("**/swf/ch14_02.swf", (route) => route.fulfill({ status: 404, body: "not here" }));
  await page.goto("/web/example.html?name=ch14_02");
  const message = page.locator(".stage .stage-message");
  await expect(message).toContainText("swf/ch14_02.swf", { timeout: 10000 });
  await expect(message).toContainText("404");
  await expect(page.locator(".stage")).toHaveAttribute("data-state", "failed");
  await expect(page.locator("#frame-counter")).toHaveText("not loaded");
});

test("a file that is not a SWF is reported as such", async ({ page }) => {
  await page.route("**/swf/ch14_03.swf", (route) => route.fulfill({ status: 200, body: "<html>oops</html>" }));
  await page.goto("/web/example.html?name=ch14_03");
  await expect(page.locator(".stage .stage-message")).toContainText("is not a SWF file", { timeout: 10000 });
});

test("a SWF that never arrives ends in a timeout message, not a blank page", async ({ page }) => {
  await page.route("**/swf/ch14_04.swf", () => { /* never answered */ });
  await page.goto("/web/example.html?name=ch14_04&timeout=1500");
  const message = page.locator(".stage .stage-message");
  await expect(message).toContainText("swf/ch14_04.swf", { timeout: 10000 });
  await expect(message).toContainText("1.5 s");
});

test("a missing AS2 file is named in the code panel while the movie still plays", async ({ page }) => {
  watchProblems(page, { allowFailedLoads: true });
  await page.route("**/as2/Ch14_06.as", (route) => route.fulfill({ status: 404, body: "" }));
  await openExample(page, "ch14_06");
  await expect(page.locator("#source .failure")).toContainText("as2/Ch14_06.as");
  await expect(page.locator("#source .failure")).toContainText("404");
});

test("a stalled AS2 file ends in a message in the code panel", async ({ page }) => {
  await page.route("**/as2/Ch14_09.as", () => { /* never answered */ });
  await page.goto("/web/example.html?name=ch14_09&timeout=1500");
  await expect(page.locator("#source .failure")).toContainText("as2/Ch14_09.as", { timeout: 10000 });
  await expect(page.locator("#source .failure")).toContainText("no answer from the server in 1.5 s");
});

test("without the highlighter the comparison page shows the code plain, book lines still marked", async ({ page }) => {
  watchProblems(page, { allowFailedLoads: true });
  await page.route("**/highlight.js/lib/core.js", (route) => route.fulfill({ status: 404, body: "" }));
  await page.goto("/web/compare.html?a=ch14_01&b=ch14_09");
  const panel = page.locator("details.panel", { hasText: "Ch14_01.as" });
  await panel.locator("summary").click();
  await expect(panel.locator(".line-book")).toHaveCount(bookLineCount("Ch14_01"));
  expect(await panel.locator(".hljs-keyword").count()).toBe(0);
  await expect(panel.locator(".line-book code").first()).toContainText("function onEnterFrame():Void");
});

test("the comparison page shows each example's Frame 1 as the book prints it, beside its class file", async ({ page }) => {
  const problems = watchProblems(page);
  await page.goto("/web/compare.html?a=ch14_01&b=ch14_09");
  const column = page.locator("#column-a");
  const frame = column.locator('details[data-view="frame"]');
  await expect(frame.locator("summary")).toHaveText("Frame 1");
  await frame.locator("summary").click();
  const listing = frame.locator("pre.source-lines");
  await expect(listing).toHaveAttribute("aria-label", "frame1.as (Frame 1 of Ch14_01)");
  await expect(frame.locator(".line-book")).toHaveCount(bookLineCount("Ch14_01"));
  // The class's book lines one level less indented (the book's own), and no wrapper around them.
  const lines = await listing.locator("code").evaluateAll((codes) => codes.map((code) => code.textContent));
  expect(lines).toContain("function onEnterFrame():Void");
  expect(lines.filter((line) => /\bclass\b|static function main/.test(line))).toEqual([]);
  await expect(column.locator('details[data-view="class"] summary')).toHaveText("Ch14_01.as");
  expect(problems).toEqual([]);
});

test("an unknown example name says which names exist", async ({ page }) => {
  await page.goto("/web/example.html?name=ch14_99");
  await expect(page.locator(".failure")).toContainText('No example named "ch14_99"');
  await expect(page.locator(".failure")).toContainText("law_of_cosines_bend_other");
});

// ---------- comparison ----------

test("the comparison view feeds one pointer to both movies at the same stage coordinates", async ({ page }) => {
  const problems = watchProblems(page);
  await page.goto("/web/compare.html?a=ch14_07&b=ch14_09");
  await stagesReady(page, 2);
  await expect(page.locator("#frame-a")).toHaveText(/frame \d+/);

  for (const [side, x, y] of [[0, 120, 90], [1, 430, 310], [0, 275, 200]]) {
    await pointAt(page, x, y, side);
    await pause(page);
    // A frame the clock had already begun may still land just after the pause: wait until it has.
    let before = await probe(page, 0);
    await expect.poll(async () => {
      const settled = before.frame;
      await page.waitForTimeout(100);
      before = await probe(page, 0);
      return before.frame === settled;
    }).toBe(true);
    await page.locator("#step").click();
    await expect.poll(async () => (await probe(page, 0)).frame, PROMPT).toBe(before.frame + 1);
    const [a, b] = [await probe(page, 0), await probe(page, 1)];
    expect([a.mouseX, a.mouseY]).toEqual([x, y]);
    expect([b.mouseX, b.mouseY]).toEqual([x, y]);
    await page.locator("#play-pause").click();
  }

  // Both bases sit at the same place, so a reachable point is touched by both tips; the two methods
  // pick different elbows, which the seg0 pivots show.
  await pointAt(page, 330, 150, 0);
  await pause(page);
  for (let i = 0; i < 30; i++) await page.locator("#step").click();
  const [a, b] = [await probe(page, 0), await probe(page, 1)];
  // (330, 150) is 74 px from ch14_09's base at (275, 200), inside its 120 px reach: the law of cosines
  // puts the tip on the pointer (to the twip rounding of seg0's _x, _y).
  const cursor = { x: 330, y: 150 };
  expect(distance(b.segments[1], cursor)).toBeLessThan(120);
  expect(distance(tipOf(b.segments[0], 60), cursor)).toBeLessThan(0.2);
  expect(a.segments).toHaveLength(2);
  expect(problems).toEqual([]);
});

// ---------- screenshot for the README ----------

test("screenshot for the README (TEACH_ALONG_SCREENSHOT=1)", async ({ page }) => {
  test.skip(!process.env.TEACH_ALONG_SCREENSHOT, "set TEACH_ALONG_SCREENSHOT=1 to write docs/teach-along.png");
  await page.setViewportSize({ width: 1280, height: 960 });
  await openExample(page, "ch14_07");
  // The book's code through Test Movie: the status shows its compile time and size, the list its warning.
  await page.getByRole("button", { name: "Test Movie" }).click();
  await expect(page.locator("#source")).toHaveAttribute("data-test-state", "playing", { timeout: 30000 });
  await page.locator("#overlay-pointer").check();
  // Caught while the pointer sweeps across the arm's reach, so tx, ty and the joints are apart.
  await pointAt(page, 300, 90);
  await page.waitForTimeout(800);
  await pause(page);
  const box = await stageBox(page);
  for (let i = 0; i <= 6; i++) {
    await page.mouse.move(box.x + 300 + i * 12, box.y + 90 + i * 14);
    await page.locator("#step").click();
  }
  mkdirSync(join(ROOT, "docs"), { recursive: true });
  await page.mouse.move(box.x + 700, box.y + 560);
  await page.screenshot({ path: join(ROOT, "docs", "teach-along.png") });
});
