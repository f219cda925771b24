// Every reader, at a desktop window: no serious or critical axe-core finding on any page kind, the
// example page by keyboard alone (every control in order, Tab never kept by the movie, a visible
// focus ring, Ctrl+Enter still Test Movie), and what a screen reader is told as the movie runs.
// The phone's and the tablet's checks are in devices.spec.js.
//
// Expected values are the test's own: the Tab order as a reader meets the page, written out here;
// the announced reading formatted here from the movie's probe.

import { expect } from "@playwright/test";
import {
  editorOf, frameCount, openCompareWithSources, openExample, pause, pointAt, probe, seriousAxeFindings, stageState,
  test, testOutcome, watchProblems,
} from "./page-helpers.js";

test.use({ viewport: { width: 1280, height: 900 } });

test("axe-core: no serious or critical finding on the index, an example page and the side-by-side page with its sources open", async ({ page }) => {
  await test.step("index", async () => {
    await page.goto("/web/index.html");
    await expect(page.locator("#catalogue tr[data-example]").first()).toBeVisible();
    expect(await seriousAxeFindings(page)).toEqual([]);
  });
  await test.step("example page", async () => {
    await openExample(page, "ch14_07");
    await expect(editorOf(page)).toBeVisible();
    expect(await seriousAxeFindings(page)).toEqual([]);
  });
  await test.step("side-by-side page, both sources open", async () => {
    await openCompareWithSources(page);
    expect(await seriousAxeFindings(page)).toEqual([]);
  });
});

// What a focused element is called here: its id, else its accessible name as the page writes it.
function focusedName(page) {
  return page.evaluate(() => {
    let element = document.activeElement;
    while (element?.shadowRoot?.activeElement) element = element.shadowRoot.activeElement;
    if (element.closest("ruffle-player") || element.getRootNode() !== document) return `inside the player: ${element.id || element.tagName}`;
    return element.id || element.getAttribute("aria-label") || element.textContent.trim();
  });
}

// The example page's controls, in the order Tab reaches them: the header's links, the transport,
// the overlays, the parameters, the live table, then the code panel (the selected view's tab, the
// file, Test Movie and the rest; Download SWF is disabled until a Test Movie).
const TAB_ORDER = [
  "Chapter 14 · Inverse Kinematics: Dragging and Reaching", "← reach_with_reach_function", "ch14_08 →",
  "play-pause", "step", "restart",
  "overlay-joints", "overlay-targets", "overlay-circle", "overlay-pointer",
  "Parameters (FlashVars)", "param-numSegments", "param-segLength", "apply-params", "book-params",
  "Segments, live from the movie", "segment-table",
  "tab-class", "as2/Ch14_07.as", "test-movie", "book-code", "show-changes", "copy-link", "download-as",
  "ActionScript source: Class file",
];

test("the example page by keyboard alone: every control in order, Tab and Shift+Tab leave the movie, a focus ring, Ctrl+Enter is Test Movie", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  await expect(editorOf(page)).toBeVisible();
  await test.step("Tab from the top of the page reaches every control once, in order, and none inside the player", async () => {
    const seen = [];
    for (let i = 0; i < TAB_ORDER.length; i++) {
      await page.keyboard.press("Tab");
      seen.push(await focusedName(page));
    }
    expect(seen).toEqual(TAB_ORDER);
  });
  await test.step("after a click on the movie, Tab goes on to Play and Shift+Tab back to the header", async () => {
    await pointAt(page, 300, 200);
    await page.mouse.down();
    await page.mouse.up();
    await page.keyboard.press("Tab");
    expect(await focusedName(page)).toBe("play-pause");
    await pointAt(page, 300, 200);
    await page.mouse.down();
    await page.mouse.up();
    await page.keyboard.press("Shift+Tab");
    expect(await focusedName(page)).toBe("ch14_08 →");
  });
  await test.step("the transport by keyboard: Enter on Play pauses, Enter and Space on Step each step one frame; the focus ring shows", async () => {
    await page.locator("#play-pause").focus();
    await page.keyboard.press("Enter");
    await expect(page.locator("#play-pause")).toHaveAttribute("aria-pressed", "false");
    const held = await frameCount(page);
    await page.keyboard.press("Tab");
    expect(await focusedName(page)).toBe("step");
    const ring = await page.locator("#step").evaluate((node) => {
      const style = getComputedStyle(node);
      return { visible: node.matches(":focus-visible"), style: style.outlineStyle, width: parseFloat(style.outlineWidth) };
    });
    expect(ring).toEqual({ visible: true, style: "solid", width: 2 });
    await page.keyboard.press("Enter");
    await expect(page.locator("#frame-counter")).toHaveText(`frame ${held + 1}`);
    await page.keyboard.press(" ");
    await expect(page.locator("#frame-counter")).toHaveText(`frame ${held + 2}`);
    await expect(page.locator("#play-pause")).toHaveAttribute("aria-pressed", "false");
  });
  await test.step("an overlay switches with Space", async () => {
    await page.locator("#overlay-pointer").focus();
    await page.keyboard.press(" ");
    await expect(page.locator("#overlay-pointer")).toBeChecked();
  });
  await test.step("Ctrl+Enter in the editor, reached by Tab, runs Test Movie", async () => {
    await page.locator("#download-as").focus();
    await page.keyboard.press("Tab");
    expect(await focusedName(page)).toBe("ActionScript source: Class file");
    await page.keyboard.press("Control+Enter");
    await testOutcome(page, "playing");
    await expect(page.locator(".stage")).toHaveAttribute("data-movie", "tested");
  });
  expect(problems).toEqual([]);
});

// The reading as the test words it from the probe (the page's own wording, the table's digits).
const worded = (reading) => `frame ${reading.frame}: ${reading.segments
  .map((s, i) => `seg${i} _x ${s.x.toFixed(2)}, _y ${s.y.toFixed(2)}, _rotation ${s.rotation.toFixed(3)}`).join("; ")}`;

test("a screen reader is told the table's reading on a pause and a step, nothing while the movie plays, and never the frame counter", async ({ page }) => {
  const problems = watchProblems(page);
  await openExample(page, "ch14_07");
  await pointAt(page, 420, 120);
  const region = page.locator("#segment-table [role=status]");
  await expect(region).toHaveAttribute("aria-live", "polite");
  await expect(page.locator("#frame-counter")).toHaveAttribute("aria-live", "off");
  await test.step("playing: the frame counter moves, no live region is written", async () => {
    await page.evaluate(() => {
      window.liveWrites = 0;
      const observer = new MutationObserver((records) => { window.liveWrites += records.length; });
      for (const node of document.querySelectorAll("[aria-live=polite], [aria-live=assertive]")) {
        observer.observe(node, { childList: true, characterData: true, subtree: true });
      }
    });
    const first = await frameCount(page);
    await expect.poll(() => frameCount(page), { timeout: 5000 }).toBeGreaterThan(first + 12);
    expect(await page.evaluate(() => window.liveWrites)).toBe(0);
  });
  await test.step("paused: the reading of the frame the movie holds", async () => {
    await pause(page);
    await expect(region).toHaveText(worded(await probe(page)));
  });
  await test.step("a step: the next frame's reading", async () => {
    const before = await frameCount(page);
    await page.locator("#step").click();
    await expect(page.locator("#frame-counter")).toHaveText(`frame ${before + 1}`);
    const reading = await probe(page);
    expect(reading.frame).toBeGreaterThan(0);
    await expect(region).toHaveText(worded(reading));
  });
  await stageState(page, "ready");
  expect(problems).toEqual([]);
});
