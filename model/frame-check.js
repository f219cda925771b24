// One frame of a movie held against the model: the model's step from the
// previous frame as the movie showed it, compared value by value with what the
// movie shows now. Starting every frame from the observed state keeps one
// frame's difference from spreading, so each failure points at the frame
// whose arithmetic differed. Used by the browser suite (tests/browser/run-path.js
// drives a movie along a mouse path) and by the overnight run (bench/soak.js).
//
// Tolerances (see tests/README.md):
//   _x/_y      exact: both sides are whole twips. Where the model's unrounded
//              value is within 1e-6 twip of a twip boundary, either twip is
//              accepted (the last ulp of Math.sin/cos/atan2/acos may differ
//              between V8 and the Rust libm inside Ruffle's wasm).
//   _rotation  within 1e-9 degrees, compared modulo 360 (a last-ulp
//              difference in atan2 or acos shows there, and 180 and -180 are
//              the same direction).
//   mouse      exact (whole pixels; the model's mouseAxis says how the
//              browser's pointer coordinate becomes _xmouse).
//   ball       x, y, vx, vy exact (no libm between them); checkHit's random
//              kick: vx changed by [-1, 1), vy by exactly -1.
import { checkKick, step, storeTwips } from "./ik-model.js";

export const ROTATION_TOLERANCE = 1e-9;

const MAX_REPORTED = 25;

function rotationDifference(a, b) {
  const d = Math.abs(a - b) % 360;
  return Math.min(d, 360 - d);
}

// Picks, of the two twips the model can't tell apart, the one the movie shows;
// undefined (the model keeps its own truncation) for a value the movie no
// longer shows at the end of the frame, e.g. a ball position put back on a wall.
function resolverFor(observed) {
  return (where, candidates) => {
    const match = /^segments\[(\d+)\]\.(x|y)$/.exec(where);
    const seen = match ? observed.segments[Number(match[1])]?.[match[2]] : observed.ball?.[where.slice(5)];
    return candidates.includes(seen) ? seen : undefined;
  };
}

export class FrameChecker {
  constructor(name, params = {}) {
    this.name = name;
    this.params = params;
    this.failures = [];
    this.failureCount = 0;
    this.stats = { frames: 0, segmentValues: 0, exactRotations: 0, maxRotationDifference: 0, ambiguousTwips: 0, twipsOtherThanTruncation: 0, hits: 0, mouseChecks: 0 };
  }

  fail(frame, what, expected, actual, context = "") {
    this.failureCount++;
    if (this.failures.length < MAX_REPORTED) {
      this.failures.push(
        `${this.name} frame ${frame}${context ? ` (${context})` : ""}: ${what}: expected ${expected}, actual ${actual}`,
      );
    }
  }

  report() {
    const more = this.failureCount - this.failures.length;
    return this.failures.join("\n") + (more > 0 ? `\n... and ${more} more` : "");
  }

  checkMouse(snapshot, expectedMouse, context) {
    this.stats.mouseChecks++;
    if (snapshot.mouseX !== expectedMouse.x) this.fail(snapshot.frame, "_xmouse", expectedMouse.x, snapshot.mouseX, context);
    if (snapshot.mouseY !== expectedMouse.y) this.fail(snapshot.frame, "_ymouse", expectedMouse.y, snapshot.mouseY, context);
  }

  // Compares one frame; returns the model's prediction.
  checkFrame(previous, observed, mouse, context) {
    const frame = observed.frame;
    this.stats.frames++;
    let kickedFrom = null;
    const kick = (vxBefore) => {
      kickedFrom = vxBefore;
      return observed.ball.vx;
    };
    const expected = step(this.name, previous, mouse, { params: this.params, kick, resolve: resolverFor(observed) });
    this.stats.ambiguousTwips += expected.ambiguities.length;
    // How often the movie's twip differed from the model's own truncation.
    this.stats.twipsOtherThanTruncation += expected.ambiguities.filter((a) => a.chosen !== storeTwips(a.value)).length;

    if (observed.segments.length !== expected.segments.length) {
      this.fail(frame, "segment count", expected.segments.length, observed.segments.length, context);
      return expected;
    }
    expected.segments.forEach((want, i) => {
      const got = observed.segments[i];
      this.stats.segmentValues += 3;
      if (got.x !== want.x) this.fail(frame, `seg${i}._x`, want.x, got.x, context);
      if (got.y !== want.y) this.fail(frame, `seg${i}._y`, want.y, got.y, context);
      const dr = rotationDifference(got.rotation, want.rotation);
      if (dr === 0) this.stats.exactRotations++;
      this.stats.maxRotationDifference = Math.max(this.stats.maxRotationDifference, dr);
      if (!(dr <= ROTATION_TOLERANCE)) this.fail(frame, `seg${i}._rotation`, want.rotation, got.rotation, context);
    });
    if (expected.ball || observed.ball) this.checkBall(frame, expected, observed, kickedFrom, context);
    return expected;
  }

  checkBall(frame, expected, observed, kickedFrom, context) {
    if (!observed.ball || !expected.ball) {
      this.fail(frame, "ball", JSON.stringify(expected.ball), JSON.stringify(observed.ball), context);
      return;
    }
    const want = expected.ball;
    const got = observed.ball;
    if (got.x !== want.x) this.fail(frame, "ball._x", want.x, got.x, context);
    if (got.y !== want.y) this.fail(frame, "ball._y", want.y, got.y, context);
    const hit = expected.events?.hit;
    if (hit) {
      this.stats.hits++;
      if (!checkKick(kickedFrom, got.vx)) {
        this.fail(frame, "vx on a hit (change in [-1, 1))", `${kickedFrom} + [-1, 1)`, got.vx, context);
      }
    } else if (got.vx !== want.vx) {
      const note = expected.events?.dist === undefined ? "" : `; model saw no hit, tip ${expected.events.dist} from the ball`;
      this.fail(frame, "vx", want.vx, got.vx, `${context}${note}`);
    }
    if (got.vy !== want.vy) {
      const note = hit ? "; hit: vy changes by exactly -1" : expected.events?.dist === undefined ? "" : `; no hit, tip ${expected.events.dist} from the ball`;
      this.fail(frame, "vy", want.vy, got.vy, `${context}${note}`);
    }
  }
}
