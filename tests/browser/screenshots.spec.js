// One picture per example: a fixed mouse path, a fixed frame, compared with
// the reference in tests/browser/__screenshots__/<name>.png.
//
// Tolerance: maxDiffPixelRatio 0.01 (1% of the 550 x 400 pixels may differ,
// with Playwright's default per-pixel colour threshold 0.2). Ruffle's canvas
// renderer draws the same frame the same way each time; the allowance covers
// anti-aliasing differences between Chromium builds, not a misplaced segment
// (a 120 x 20 px segment off by a few pixels changes well over 1%).
//
// Regenerate after a deliberate change: npx playwright test screenshots --update-snapshots
import { expect } from "@playwright/test";
import { EXAMPLES, step } from "../../model/ik-model.js";
import { expectNoConsoleErrors, openInHarness, stepAlong, test } from "./helpers.js";

const SHOT_FRAMES = 36;
// ch14_08's arm kicks the ball at random once it hits it: its picture is
// taken before the model's first possible hit.
const BALL_SHOT_FRAMES = 10;
// The exercises' ball games have no randomness: their pictures show the ball
// in flight from the arm that threw it (basketball: toward the hoop).
const GAME_SHOT_FRAMES = { basketball: 60, two_arms_play_catch: 60 };

// From the upper right down to a point left of and below the stage centre,
// then still; the end is within the two-segment arms' reach (about 92 px from
// their base at 275,200) so the law-of-cosines pictures show their bend.
function shotPath(frames) {
  return Array.from({ length: frames }, (_, i) => {
    const t = Math.min(1, i / (frames * 0.6));
    return { x: 400 - 185 * t, y: 90 + 180 * t };
  });
}

test.describe("screenshots", () => {
  for (const name of Object.keys(EXAMPLES)) {
    test(name, async ({ harness }) => {
      const { page } = harness;
      const first = await openInHarness(harness, `/swf/${name}.swf`);
      const isBall = EXAMPLES[name].motion === "ball";
      const frames = await stepAlong(page, first.frame, shotPath(GAME_SHOT_FRAMES[name] ?? (isBall ? BALL_SHOT_FRAMES : SHOT_FRAMES)));
      // Each frame was stepped from the one before it: a hit there would have kicked at random.
      for (const state of [first, ...frames.slice(0, -1)]) {
        const hit = isBall && step(name, state, null, { kick: (vx) => vx }).events.hit;
        test.skip(hit, "the arm reached the ball before the picture's frame: the picture would depend on Math.random");
      }
      await page.evaluate(() => window.harness.pointer.move(0, 0)); // off the player: no hover in the picture
      await expect(page.locator("#stage")).toHaveScreenshot(`${name}.png`);
      expectNoConsoleErrors(harness.errors);
    });
  }
});
