// The code's two views (Frame 1, Class file), Copy link, the downloads, the Parameters form after
// Test Movie, and the New movie page, driven as a reader drives them. Expected texts come from
// the files in as2/ (Frame 1 through web/frame-code.js, whose lines tests/unit/frame-code.test.js
// holds to the book), expected numbers from the test's own edits.

import { expect } from "@playwright/test";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { frameCodeOf } from "../../web/frame-code.js";
import {
  ROOT, distance, editorOf, framesAdvance, pause, pointAt, pressTestMovie, probe, seriousAxeFindings, stageState, step, test, testOutcome,
  watchProblems,
} from "./page-helpers.js";
import { frame1Swf } from "./frame1-swf.js";

test.use({ viewport: { width: 1280, height: 900 } });

const classText = (className) => readFileSync(join(ROOT, "as2", `${className}.as`), "utf8");
const frameText = (className) => frameCodeOf(classText(className), `${className}.as`).text;
const editorText = (page) => page.evaluate(() => window.teachAlong.code.editor.text());
const storedEdit = (page, key) => page.evaluate((k) => localStorage.getItem(`ch14.edit.${k}`), key);
// Why the Frame 1 tests that compile cannot run, or null (the same check as the frame checks').
const noTimeline = async () => (await frame1Swf("ch14_01")).skip ?? null;

async function openPage(page, search) {
  await page.goto(`/web/example.html?${search}`);
  await stageState(page, "ready");
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
}

test("an example opens on Frame 1, the book's listing as printed; the tabs switch by keyboard and keep an edit each", async ({ page }) => {
  const problems = watchProblems(page);
  await openPage(page, "name=ch14_07");
  const frameTab = page.getByRole("tab", { name: "Frame 1" });
  const classTab = page.getByRole("tab", { name: "Class file" });
  await expect(frameTab).toHaveAttribute("aria-selected", "true");
  await expect(classTab).toHaveAttribute("aria-selected", "false");
  await expect(page.getByRole("tabpanel")).toBeVisible();
  expect(await editorText(page)).toBe(frameText("Ch14_07"));
  await expect(page.locator("#source .source-head")).toContainText("frame1.as");
  await expect(page.locator("#edited-marker")).toBeHidden();
  expect(await seriousAxeFindings(page), "axe-core on the Frame 1 view").toEqual([]);

  // The keyboard: the selected tab is in the Tab order, the arrow keys move and select.
  await frameTab.focus();
  await page.keyboard.press("ArrowRight");
  await expect(classTab).toBeFocused();
  await expect(classTab).toHaveAttribute("aria-selected", "true");
  await expect(frameTab).toHaveAttribute("tabindex", "-1");
  expect(await editorText(page)).toBe(classText("Ch14_07"));
  await page.keyboard.press("ArrowLeft");
  await expect(frameTab).toHaveAttribute("aria-selected", "true");

  // An edit of Frame 1 is Frame 1's alone, and both are kept across a reload.
  await editorOf(page).locator(".cm-line", { hasText: "var numSegments:Number = 2;" }).click();
  await page.keyboard.press("End");
  await page.keyboard.type(" // frame edit");
  await expect(page.locator("#edited-marker")).toBeVisible();
  await classTab.click();
  await expect(page.locator("#edited-marker")).toBeHidden();
  expect(await editorText(page)).toBe(classText("Ch14_07"));
  await page.reload();
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
  // The view chosen last comes back with the page.
  await expect(classTab).toHaveAttribute("aria-selected", "true");
  await frameTab.click();
  expect(await editorText(page)).toContain("var numSegments:Number = 2; // frame edit");
  expect(await storedEdit(page, "ch14_07.frame1")).toContain("// frame edit");
  expect(await storedEdit(page, "ch14_07")).toBeNull();
  // ?view= names the view, and one it does not know is said.
  await openPage(page, "name=ch14_07&view=kitchen");
  await expect(page.locator("#param-notices")).toContainText('view "kitchen" is not a view of the code (it has frame, class): ignored');
  expect(problems).toEqual([]);
});

test("Copy link carries an edit; opening it loads the edit without touching the reader's own until Keep", async ({ page }) => {
  const problems = watchProblems(page);
  await openPage(page, "name=ch14_03&view=frame");
  await page.evaluate(() => window.teachAlong.code.editor.setText(`${window.teachAlong.code.editor.text()}trace("shared");\n`));
  await page.locator("#copy-link").click();
  await expect(page.locator("#share-status")).toContainText(/Link copied \(\d+ characters\)|copy the link by hand/);
  const link = await page.locator("#source").getAttribute("data-link");
  expect(link).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/web\/example\.html\?name=ch14_03&view=frame#edit\/frame\/[A-Za-z0-9_-]+$/);
  // The reader's own edit, then the link.
  await page.evaluate(() => window.teachAlong.code.editor.setText("// mine\n"));
  expect(await storedEdit(page, "ch14_03.frame1")).toBe("// mine\n");
  // Opened as a link is, from another page.
  await page.goto("/web/index.html");
  await page.goto(link);
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
  expect(await editorText(page)).toBe(`${frameText("Ch14_03")}trace("shared");\n`);
  await expect(page.locator("#edited-marker")).toBeVisible();
  await expect(page.locator("#link-notice")).toBeVisible();
  await page.evaluate(() => window.teachAlong.code.editor.setText(`${window.teachAlong.code.editor.text()}// more\n`));
  expect(await storedEdit(page, "ch14_03.frame1"), "the link's edit is not kept before Keep").toBe("// mine\n");
  await page.getByRole("button", { name: "Keep this edit" }).click();
  await expect(page.locator("#link-notice")).toBeHidden();
  expect(await storedEdit(page, "ch14_03.frame1")).toBe(`${frameText("Ch14_03")}trace("shared");\n// more\n`);
  expect(new URL(page.url()).hash).toBe("");

  // A damaged link: one line, nothing loaded, the reader's edit shown (every other kind of fragment
  // refused is in tests/unit/share.test.js).
  await page.goto("/web/example.html?name=ch14_03&view=frame#edit/frame/AAAA");
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
  await expect(page.locator("#link-error")).toHaveText("This link's #… is damaged (its edit does not decompress): nothing was loaded.");
  await expect(page.locator("#link-notice")).toBeHidden();
  expect(await editorText(page)).toBe(`${frameText("Ch14_03")}trace("shared");\n// more\n`);
  // An edit whose link would be too long is not copied, and says why.
  await page.evaluate(() => {
    let text = "";
    for (let i = 0; i < 3000; i++) text += `trace("${Math.random().toString(36).slice(2)}");\n`;
    window.teachAlong.code.editor.setText(text);
  });
  await page.locator("#copy-link").click();
  await expect(page.locator("#share-status")).toHaveText(/^Not copied: this edit makes a link of \d+ characters, and a link carries at most 8000: use Download \.as to keep it instead\.$/);
  expect(problems).toEqual([]);
});

test("Download .as saves the code shown; Download SWF the movie Test Movie made, named after the example", async ({ page }) => {
  const problems = watchProblems(page);
  await openPage(page, "name=ch14_02&view=frame");
  const downloaded = async (button) => {
    const [file] = await Promise.all([page.waitForEvent("download"), page.locator(button).click()]);
    return { name: file.suggestedFilename(), bytes: readFileSync(await file.path()) };
  };
  const frameAs = await downloaded("#download-as");
  expect(frameAs.name).toBe("ch14_02_frame1.as");
  expect(frameAs.bytes.toString("utf8")).toBe(frameText("Ch14_02"));
  await page.getByRole("tab", { name: "Class file" }).click();
  const classAs = await downloaded("#download-as");
  expect(classAs.name).toBe("Ch14_02.as");
  expect(classAs.bytes.toString("utf8")).toBe(classText("Ch14_02"));
  await expect(page.locator("#download-swf")).toBeDisabled();
  const answer = page.waitForResponse((response) => response.url().endsWith("/test-movie/ch14_02"));
  await pressTestMovie(page);
  const served = Buffer.from((await (await answer).json()).swf, "base64");
  await testOutcome(page, "playing");
  const swf = await downloaded("#download-swf");
  expect(swf.name).toBe("ch14_02.swf");
  expect(swf.bytes.equals(served)).toBe(true);
  expect(swf.bytes.equals(readFileSync(join(ROOT, "swf", "ch14_02.swf"))), "the book's class is the committed movie").toBe(true);
  expect(problems).toEqual([]);
});

test("after Test Movie the Parameters form shows the values the movie uses, the book's beside them; FlashVars override the class", async ({ page }) => {
  const problems = watchProblems(page);
  await openPage(page, "name=ch14_07&view=class&paused=1");
  await expect(page.locator("#params")).toHaveAttribute("data-playing", "read");
  await expect(page.locator("#param-numSegments")).toHaveValue("2");
  await page.evaluate(() => window.teachAlong.code.editor.setText(window.teachAlong.code.editor.text()
    .replace("var segLength:Number = 60;", "var segLength:Number = 30;").replace("var numSegments:Number = 2;", "var numSegments:Number = 8;")));
  await pressTestMovie(page);
  await testOutcome(page, "playing");
  await expect(page.locator("#param-numSegments")).toHaveValue("8");
  await expect(page.locator("#param-segLength")).toHaveValue("30");
  await expect(page.locator("label[for=param-numSegments]")).toContainText("book: 2");
  await expect(page.locator("label[for=param-segLength]")).toContainText("book: 60");
  await expect(page.locator("#params-source")).toHaveText("The values the playing movie uses, read from it; the book's beside each.");
  await expect(page.locator("#override-note")).toContainText("passed as FlashVars, which override the values the code gives these variables");
  const reading = await probe(page);
  expect(reading.segments).toHaveLength(8);
  expect(Math.abs(distance(reading.segments[0], reading.segments[1]) - 30)).toBeLessThan(0.15);
  // Applied, a value reaches the tested class as a FlashVar and wins over its code.
  await page.locator("#param-numSegments").fill("5");
  await page.locator("#apply-params").click();
  await stageState(page, "ready");
  await expect(page.locator("#param-numSegments")).toHaveValue("5");
  expect((await probe(page)).segments, "the tested class's 8 overridden by the FlashVar").toHaveLength(5);
  expect(problems).toEqual([]);
});

test("the index links the New movie page: a blank document with segment and ball, a stage form, an empty Frame 1", async ({ page }) => {
  const problems = watchProblems(page);
  await page.goto("/web/index.html");
  await page.getByRole("link", { name: "New movie" }).click();
  await expect(page).toHaveURL(/\/web\/new\.html$/);
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
  await expect(page.locator("h1")).toHaveText("New movie");
  await expect(page.getByText("550 × 400 pixels, 24 frames a second, white")).toBeVisible();
  expect(await editorText(page)).toBe("");
  await expect(page.getByRole("radio", { name: /^nothing on stage/ })).toBeChecked();
  expect(await seriousAxeFindings(page), "axe-core on the New movie page").toEqual([]);
  await page.getByRole("radio", { name: /as ch14_08/ }).check();
  await expect(page).toHaveURL(/\?stage=arm-and-ball$/);
  await page.goto("/web/new.html?stage=stage9");
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
  await expect(page.locator(".link-error")).toHaveText('stage "stage9" is not one of the page\'s (empty, one-segment, two-dragged, six-dragged, two-reaching, arm-and-ball): using empty');
  expect(problems).toEqual([]);
});

// ch14_03's segLength and drag(), ch14_04's onEnterFrame as printed, and three lines of the
// reader's own attaching fifty segments (the book prints no code for ch14_05's attaching).
const TYPED = `var segLength:Number = 60;

for (var i:Number = 0; i < 50; i++) {
    attachMovie("segment", "seg" + i, i);
}

${/function onEnterFrame\(\):Void[\s\S]*?\n\}\n/.exec(frameText("Ch14_04"))[0]}
${/function drag\([\s\S]*?\n\}\n/.exec(frameText("Ch14_04"))[0]}`;

test("New movie: ch14_04's loop typed in as printed, with fifty segments attached from the library, drags a chain", async ({ page }) => {
  const reason = await noTimeline();
  test.skip(Boolean(reason), reason);
  const problems = watchProblems(page);
  await page.goto("/web/new.html");
  await page.waitForFunction(() => window.teachAlong?.code, null, { polling: 50 });
  await editorOf(page).click();
  await page.keyboard.insertText(TYPED);
  await pressTestMovie(page);
  await testOutcome(page, "playing");
  await framesAdvance(page);
  await pointAt(page, 400, 120);
  await pause(page);
  const before = await probe(page);
  expect(before.segments).toHaveLength(50);
  for (let frame = 0; frame < 8; frame++) await step(page);
  const after = await probe(page);
  // seg0 hangs with its far end on the mouse; seg1 … seg5 each 60 px on from the one before.
  const seg0 = after.segments[0];
  const end = { x: seg0.x + Math.cos((seg0.rotation * Math.PI) / 180) * 60, y: seg0.y + Math.sin((seg0.rotation * Math.PI) / 180) * 60 };
  expect(distance(end, { x: 400, y: 120 })).toBeLessThan(0.15);
  for (let i = 0; i < 5; i++) expect(Math.abs(distance(after.segments[i], after.segments[i + 1]) - 60)).toBeLessThan(0.15);
  // The loop runs to i < 5: the other segments stay where they were attached.
  expect(after.segments.slice(6)).toEqual(before.segments.slice(6));
  expect(problems).toEqual([]);
});

test("Frame 1's Test Movie plays the listing onto the example's stage, the probe watching", async ({ page }) => {
  const reason = await noTimeline();
  test.skip(Boolean(reason), reason);
  const problems = watchProblems(page);
  await openPage(page, "name=ch14_07&view=frame");
  await page.evaluate(() => window.teachAlong.code.editor.setText(window.teachAlong.code.editor.text()
    .replace("var segLength:Number = 60;", "var segLength:Number = 40;\ntrace(\"frame 1 ran\");")
    .replace("var numSegments:Number = 2;", "var numSegments:Number = 5;")));
  await pressTestMovie(page);
  await testOutcome(page, "playing");
  await expect(page.locator("#output-lines")).toContainText("frame 1 ran");
  await expect(page.locator("#param-segLength")).toHaveValue("40");
  await expect(page.locator("#param-numSegments")).toHaveValue("5");
  await framesAdvance(page);
  // The probe attached the segments the frame code asks for, as it does for a class.
  const reading = await probe(page);
  expect(reading.segments).toHaveLength(5);
  for (let i = 0; i < 4; i++) expect(Math.abs(distance(reading.segments[i], reading.segments[i + 1]) - 40)).toBeLessThan(0.15);
  // A broken line is reported at frame1.as's line, the movie before playing on.
  await page.evaluate(() => window.teachAlong.code.editor.setText("var n:Number = 1 +;\n"));
  await pressTestMovie(page);
  await testOutcome(page, "rejected");
  await expect(page.locator("#compiler-messages")).toContainText("frame1.as:1:");
  expect(problems).toEqual([]);
});

test("a script that never ends is stopped by the player, the stage says so in its words, and the page stays usable", async ({ page }) => {
  await openPage(page, "name=ch14_01&view=class");
  await page.evaluate(() => window.teachAlong.code.editor.setText(window.teachAlong.code.editor.text()
    .replace("IkProbe.watch(mc);", "IkProbe.watch(mc);\n        while (true) {}")));
  await pressTestMovie(page);
  await expect(page.locator(".stage-alert")).toHaveText(
    'The player stopped a script that ran too long: "A script in this movie has taken too long to execute and has been terminated." ' +
    "No more actions run in this movie: change the code and press Test Movie again.", { timeout: 60_000 });
  await page.getByRole("button", { name: "Book's code" }).click();
  await pressTestMovie(page);
  await testOutcome(page, "playing");
  await expect(page.locator(".stage-alert")).toBeHidden();
  await framesAdvance(page);
});
