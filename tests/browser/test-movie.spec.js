// Edit the code and Test Movie, in the teach-along page, as in Flash 8: the editor, Test Movie (the
// button and Ctrl+Enter), the compiler's messages, Output, Book's code, edits kept across reloads,
// and the page served by a plain static server, where Test Movie is not available.
//
// The editor is driven as a reader drives it: clicking into a line and typing. Expected values come
// from the book's files and from the test's own arithmetic, never from the page's code.

import { expect } from "@playwright/test";
import { createServer } from "node:http";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import sirv from "sirv";
import {
  ROOT, RAD, distance, editorOf, framesAdvance, openExample, overlayAlphaNear, pause, pointAt,
  pressTestMovie, probe, stageState, step, test, testMovieSwf, testOutcome, watchProblems,
} from "./page-helpers.js";

test.use({ viewport: { width: 1280, height: 900 } });

const BOOK_SEG_LENGTH = "var segLength:Number = 60;";

const editorLine = (page, text) => editorOf(page).locator(".cm-line", { hasText: text });

// Puts the cursor at the end of the editor line holding `text` and types there (Backspace first, `erase` times).
async function typeAtEndOf(page, text, typed, { erase = 0 } = {}) {
  const line = editorLine(page, text).first();
  await line.click();
  await page.keyboard.press("End");
  for (let i = 0; i < erase; i++) await page.keyboard.press("Backspace");
  await page.keyboard.type(typed);
}

test("ch14_07 with segLength 100: after Test Movie the probe sees the two segments 100 px apart, frame after frame", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  await typeAtEndOf(page, BOOK_SEG_LENGTH, "100;", { erase: 3 });
  await expect(editorLine(page, "var segLength:Number = 100;")).toHaveCount(1);
  await expect(page.locator("#edited-marker")).toBeVisible();
  await pressTestMovie(page);
  await testOutcome(page, "playing");
  await expect(page.locator(".stage")).toHaveAttribute("data-movie", "tested");
  await expect(page.locator("#test-status")).toContainText(/compiled in [\d.]+ ms · [\d.]+ KB SWF/);
  await framesAdvance(page);

  await pointAt(page, 470, 80);
  await pause(page);
  for (let frame = 0; frame < 12; frame++) {
    await step(page);
    const reading = await probe(page);
    expect(reading.segments).toHaveLength(2);
    // position() puts seg0's pivot segLength from seg1's (to the twip rounding of _x, _y: ±0.1 px).
    const apart = distance(reading.segments[0], reading.segments[1]);
    expect(Math.abs(apart - 100), `frame ${reading.frame}: pivots ${apart} px apart`).toBeLessThan(0.15);
  }
  // The overlays and the live table follow the new movie: a joint is drawn at seg0's tip, 100 px on.
  const reading = await probe(page);
  const [seg0] = reading.segments;
  const tip = { x: seg0.x + Math.cos(seg0.rotation * RAD) * 100, y: seg0.y + Math.sin(seg0.rotation * RAD) * 100 };
  expect(await overlayAlphaNear(page, tip.x, tip.y)).toBeGreaterThan(150);
  const cells = await page.locator("table.segments tbody tr").first().locator("td").allTextContents();
  expect(Number(cells[1])).toBeCloseTo(reading.segments[0].x, 2);

  // Parameters still reach the tested movie: numSegments 3 gives three segments, still 100 px apart.
  await page.locator("#param-numSegments").fill("3");
  await page.locator("#apply-params").click();
  await stageState(page, "ready");
  await expect(page.locator(".stage")).toHaveAttribute("data-movie", "tested");
  await pause(page);
  await step(page, 3);
  const three = await probe(page);
  expect(three.segments).toHaveLength(3);
  expect(Math.abs(distance(three.segments[1], three.segments[2]) - 100)).toBeLessThan(0.15);
  expect(problems).toEqual([]);
});

test("a broken line: the alert shows MTASC's line for it, the editor marks it, the previous movie keeps playing", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  const lines = readFileSync(join(ROOT, "as2", "Ch14_07.as"), "utf8").split("\n");
  const lineNumber = lines.findIndex((line) => line.includes(BOOK_SEG_LENGTH)) + 1;
  // "var segLength:Number = 60 +;": the parser stops at the semicolon.
  await typeAtEndOf(page, BOOK_SEG_LENGTH, " +;", { erase: 1 });
  const broken = lines[lineNumber - 1].replace("60;", "60 +;");
  const column = broken.indexOf(";");
  await page.keyboard.press("Control+Enter");
  await testOutcome(page, "rejected");

  const alert = page.getByRole("alert");
  await expect(alert.locator("li")).toHaveText([`Ch14_07.as:${lineNumber}: characters ${column}-${column + 1} : parse error Unexpected ;`]);
  // The editor marks that character of that line.
  const mark = editorOf(page).locator(".cm-lintRange-error");
  await expect(mark).toHaveCount(1);
  await expect(mark).toHaveText(";");
  await expect(editorLine(page, "60 +;").locator(".cm-lintRange-error")).toHaveCount(1);
  await expect(page.locator(".cm-gutter-lint .cm-lint-marker-error")).toHaveCount(1);

  // The book's movie is still the one playing, and still playing.
  await expect(page.locator(".stage")).toHaveAttribute("data-movie", "committed");
  await framesAdvance(page);
  await pointAt(page, 470, 80);
  await pause(page);
  await step(page, 3);
  const reading = await probe(page);
  expect(Math.abs(distance(reading.segments[0], reading.segments[1]) - 60)).toBeLessThan(0.15);
  expect(problems).toEqual([]);
});

test("trace() appears in Output; Book's code puts the listing back, and its Test Movie serves swf/ch14_07.swf byte for byte and clears Output", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  await expect(page.getByRole("region", { name: "Output" })).toBeVisible();
  await typeAtEndOf(page, "IkProbe.watch(mc);", '\ntrace("reaching with " + mc.numSegments + " segments");');
  await typeAtEndOf(page, BOOK_SEG_LENGTH, "80;", { erase: 3 });
  await expect(page.locator("#edited-marker")).toBeVisible();
  await pressTestMovie(page);
  await testOutcome(page, "playing");
  const output = page.getByRole("region", { name: "Output" });
  await expect(output).toContainText("reaching with 2 segments");
  expect((await output.locator("pre").textContent()).trim().split("\n")).toEqual(["reaching with 2 segments"]);

  await page.getByRole("button", { name: "Book's code" }).click();
  await expect(page.locator("#edited-marker")).toBeHidden();
  await expect(editorLine(page, BOOK_SEG_LENGTH)).toHaveCount(1);
  await expect(editorLine(page, "var segLength:Number = 80;")).toHaveCount(0);
  await expect(editorLine(page, "reaching with")).toHaveCount(0);
  const served = await testMovieSwf(page, "ch14_07");
  const committed = readFileSync(join(ROOT, "swf", "ch14_07.swf"));
  expect(served.length).toBe(committed.length);
  expect(served.equals(committed), "Test Movie's SWF is swf/ch14_07.swf").toBe(true);
  await expect(page.locator("#test-status")).toContainText(`${(committed.length / 1024).toFixed(1)} KB SWF`);
  await expect(output).not.toContainText("reaching with");
  expect(problems).toEqual([]);
});

test("the edit is still there after a reload, marked edited, with its changes against the book", async ({ page }) => {
  await openExample(page, "ch14_07");
  await typeAtEndOf(page, BOOK_SEG_LENGTH, "100;", { erase: 3 });
  await page.reload();
  await stageState(page, "ready");
  await expect(editorLine(page, "var segLength:Number = 100;")).toHaveCount(1);
  await expect(editorLine(page, BOOK_SEG_LENGTH)).toHaveCount(0);
  await expect(page.locator("#edited-marker")).toBeVisible();

  await page.getByRole("button", { name: "Changes against the book" }).click();
  await expect(page.locator(".cm-deletedChunk")).toContainText(BOOK_SEG_LENGTH);
  await expect(page.locator(".cm-changedLine")).toContainText("var segLength:Number = 100;");
  // Only that line changed.
  await expect(page.locator(".cm-deletedChunk")).toHaveCount(1);

  await page.getByRole("button", { name: "Book's code" }).click();
  await page.reload();
  await expect(editorLine(page, BOOK_SEG_LENGTH)).toHaveCount(1);
  await expect(page.locator("#edited-marker")).toBeHidden();
});

// That every example's book code compiles and plays through Test Movie is the last step of its page
// test in page.spec.js, on the page that test has opened.

test("served by a plain static server, the page plays the committed movie and says Test Movie needs ./ch14 play", async ({ page }) => {
  const serveFiles = sirv(ROOT, { dev: true });
  const server = createServer((req, res) => serveFiles(req, res, () => { res.statusCode = 404; res.end("not found"); }));
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  try {
    const problems = watchProblems(page, { allowFailedLoads: true });
    await page.goto(`http://127.0.0.1:${server.address().port}/web/example.html?name=ch14_07`);
    await stageState(page, "ready");
    await framesAdvance(page);
    await expect(page.getByRole("button", { name: "Test Movie" })).toBeDisabled();
    await expect(page.locator("#test-status")).toContainText("./ch14 play");
    await editorLine(page, BOOK_SEG_LENGTH).click();
    await page.keyboard.press("Control+Enter");
    await expect(page.getByRole("alert")).toContainText("./ch14 play");
    await expect(page.locator(".stage")).toHaveAttribute("data-movie", "committed");
    expect(problems).toEqual([]);
  } finally {
    await new Promise((resolve) => server.close(resolve));
  }
});

// A figure, not a timed test: prints the median time from pressing Test Movie to the new movie playing.
test("figure: Test Movie to the new movie playing (TEST_MOVIE_TIMING=1)", async ({ page }) => {
  test.skip(!process.env.TEST_MOVIE_TIMING, "set TEST_MOVIE_TIMING=1 to measure");
  await openExample(page, "ch14_07");
  const runs = [];
  for (let i = 0; i < 9; i++) {
    await pressTestMovie(page);
    await testOutcome(page, "playing");
    runs.push(await page.evaluate(() => window.teachAlong.lastTest));
    await page.locator("#source").evaluate((node) => { node.dataset.testState = ""; });
  }
  const median = (values) => values.sort((a, b) => a - b)[Math.floor(values.length / 2)];
  console.log(`Test Movie → playing, ch14_07, ${runs.length} runs: median ${median(runs.map((run) => run.playingMs))} ms ` +
    `(compile ${median(runs.map((run) => run.compileMs))} ms on the server), all: ${runs.map((run) => run.playingMs).join(", ")} ms`);
});
