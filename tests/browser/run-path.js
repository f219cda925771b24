// Drives one movie along a mouse path and holds every frame against the model.
//
// Each frame: move the mouse, step the movie exactly one frame, read the
// probe (all of the path in one go inside the page: helpers.js stepAlong),
// then, here, compare each frame with the model's step from the previous frame
// as the movie showed it (model/frame-check.js, which gives the tolerances).
import { mousePixel } from "../../model/ik-model.js";
import { PLAYER_ORIGIN, stepAlong } from "./helpers.js";

// Runs `path` on the open movie; every frame is checked. extraChecks(observed,
// mouse, frameContext, expected) may add checks of its own through checker.fail
// (expected: the model's prediction for the frame, with its events). scale: the player's size
// over the movie's (stepAlong); the model's mouse is the stage point's whatever the scale, so a
// scaled run sends only points the player shows on whole page pixels (examples.spec.js).
export async function runPath(page, checker, first, path, extraChecks = () => {}, { scale = 1 } = {}) {
  let previous = first;
  let mouse = { x: first.mouseX, y: first.mouseY };
  const frames = await stepAlong(page, first.frame, path, scale);
  for (const [i, point] of path.entries()) {
    mouse = mousePixel(mouse, point.x, point.y, { origin: PLAYER_ORIGIN });
    const observed = frames[i];
    const context = `${point.part}, pointer at ${point.x},${point.y}`;
    checker.checkMouse(observed, mouse, context);
    const expected = checker.checkFrame(previous, observed, mouse, context);
    extraChecks(observed, mouse, context, expected);
    // The movie's variables the probe doesn't show go on from the model's own prediction.
    previous = expected.memory ? { ...observed, memory: expected.memory } : observed;
  }
  return previous;
}
