// What makes each exercise what it says, read from the movie's own frames
// (the probe's readings), beside the frame-by-frame comparison with the model:
//   bend_either_way       takes both bends, and flips only where the rule says
//                         (the bend it had would drop the elbow below the base,
//                         the other one keeps it up)
//   basketball            holds the ball on the tip, throws with a velocity
//                         whose arc passes through the hoop, scores baskets
//   two_arms_play_catch   passes: each catch by the arm the ball was thrown to
// Used by tests/browser/examples.spec.js and by bench/soak.js. Each tracker's
// frame(observed, mouse, expected) returns the problems (strings) it finds in
// that frame; `expected` (the model's prediction, optional) is only used to
// hold the movie's release velocities against the model's. counts: what it saw.

import { cosinesGeometry } from "./ik-model.js";

// Positions are whole twips: a stored pivot is up to one twip off per axis.
export const TWIP = 0.05;
export const LENGTH_TOLERANCE = Math.SQRT2 * TWIP;
// A held ball is put on the tip (computed from seg0's stored values) and
// stored in twips: within a twip per axis of the tip the test computes.
const ON_TIP = 0.1;

const RAD = Math.PI / 180;
const tipOf = (segment, length) => ({
  x: segment.x + Math.cos(segment.rotation * RAD) * length,
  y: segment.y + Math.sin(segment.rotation * RAD) * length,
});
const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
// An upper arm at this angle from the base puts the elbow below it (y grows downward).
const elbowBelow = (angle) => Math.sin(angle) > 0;

// bend_either_way. The bend shows as the side of the base→mouse line the
// elbow is on (cosinesGeometry's elbowSide: > 0 is ch14_09's bend, +1); an arm
// almost straight shows neither clearly and is not judged.
const CLEAR_SIDE = 0.5;

export function bendTracker(segLength) {
  const counts = { frames: 0, bookBend: 0, otherBend: 0, flips: 0 };
  let last = null; // { bend, observed, mouse } of the last frame with a clear bend
  function frame(observed, mouse) {
    const problems = [];
    counts.frames++;
    const g = cosinesGeometry(observed, mouse, segLength);
    if (g.dist === 0 || Math.abs(g.elbowSide) <= CLEAR_SIDE) return problems;
    const bend = Math.sign(g.elbowSide);
    if (bend > 0) counts.bookBend++;
    else counts.otherBend++;
    const [seg0, base] = observed.segments;
    // The elbow is seg0's pivot; the other bend's elbow is its mirror image across base→mouse.
    const toMouse = Math.atan2(mouse.y - base.y, mouse.x - base.x);
    const upper = Math.atan2(seg0.y - base.y, seg0.x - base.x);
    const mirrored = 2 * toMouse - upper;
    if (last && bend !== last.bend) {
      counts.flips++;
      // Flipped: the bend it had would have dropped the elbow, this one keeps it up.
      if (!elbowBelow(mirrored) || elbowBelow(upper)) {
        problems.push(`the arm flipped its bend to ${bend > 0 ? "ch14_09's" : "the other"} though the bend it had keeps the elbow up ` +
          `(elbow at ${seg0.x},${seg0.y}, base ${base.x},${base.y})`);
      }
    } else if (elbowBelow(upper) && !elbowBelow(mirrored) && Math.abs(seg0.y - base.y) > LENGTH_TOLERANCE) {
      problems.push(`the elbow is below the base (${seg0.y} > ${base.y}) although the other bend would keep it up: the arm should have flipped`);
    }
    last = { bend };
    return problems;
  }
  return { frame, counts };
}

// The two ball games: which arm (0 or 1) has the ball on its tip, at rest
// (vx = vy = 0), or -1. Arm k is seg(2k) on seg(2k+1).
function holderOf(observed, segLength, arms) {
  const { ball } = observed;
  if (ball.vx !== 0 || ball.vy !== 0) return -1;
  for (let arm = 0; arm < arms; arm++) {
    if (distance(tipOf(observed.segments[2 * arm], segLength), ball) <= ON_TIP) return arm;
  }
  return -1;
}

// Where a ball released at `from` with (vx, vy) is after t frames of moveBall
// (vy += grav, then the move), t any real number: the arc through its frames.
function arcAt(from, vx, vy, grav, t) {
  return { x: from.x + vx * t, y: from.y + vy * t + (grav * t * (t + 1)) / 2 };
}

// How far the arc of a throw passes from (x, y): at the time it is level with x.
function arcMiss(from, vx, vy, grav, point) {
  const t = (point.x - from.x) / vx;
  return Math.abs(arcAt(from, vx, vy, grav, t).y - point.y);
}
const ARC_TOLERANCE = 1e-6;

export function basketballTracker(params) {
  const counts = { frames: 0, catches: 0, throws: 0, baskets: 0, modelBaskets: 0 };
  let previous = null;
  let held = false;
  function frame(observed, mouse, expected) {
    const problems = [];
    counts.frames++;
    const holder = holderOf(observed, params.segLength, 1);
    const ball = observed.ball;
    if (previous) {
      const wasHeld = held;
      if (!wasHeld && holder === 0) counts.catches++;
      // Released: the ball is still on the tip, with its throw velocity.
      const tip = tipOf(observed.segments[0], params.segLength);
      if (wasHeld && holder === -1 && (ball.vx !== 0 || ball.vy !== 0) && distance(tip, ball) <= ON_TIP) {
        counts.throws++;
        const miss = arcMiss(ball, ball.vx, ball.vy, params.grav, { x: params.hoopX, y: params.hoopY });
        if (!(miss <= ARC_TOLERANCE)) problems.push(`throw from ${ball.x},${ball.y} with vx ${ball.vx}, vy ${ball.vy}: its arc passes ${miss} px from the hoop`);
        const thrown = expected?.events?.thrown;
        if (expected && !(thrown && thrown.vx === ball.vx && thrown.vy === ball.vy)) {
          problems.push(`release velocity ${ball.vx}, ${ball.vy}; the model's: ${thrown ? `${thrown.vx}, ${thrown.vy}` : "no throw"}`);
        }
      }
      // A basket: the flying ball's centre crosses the hoop's line going down, within the rim.
      if (!wasHeld && holder === -1 && previous.ball.y < params.hoopY && ball.y >= params.hoopY &&
          Math.abs(ball.x - params.hoopX) < params.hoopWidth / 2) counts.baskets++;
    }
    if (expected?.events?.basket) counts.modelBaskets++;
    held = holder === 0;
    previous = observed;
    return problems;
  }
  return { frame, counts };
}

// Arm k's ready point: readyAngle degrees from its base (mirrored left to
// right for arm 1), liftReach of its two segments out.
function readyPoint(observed, arm, params) {
  const base = observed.segments[2 * arm + 1];
  const degrees = arm === 0 ? params.readyAngle : -180 - params.readyAngle;
  const length = 2 * params.segLength * params.liftReach;
  return { x: base.x + Math.cos(degrees * RAD) * length, y: base.y + Math.sin(degrees * RAD) * length };
}

export function catchTracker(params) {
  const counts = { frames: 0, catches: 0, throws: 0, passes: 0, drops: 0 };
  let previous = null;
  let holder = -1;
  let thrownTo = -1;
  function frame(observed) {
    const problems = [];
    counts.frames++;
    const now = holderOf(observed, params.segLength, 2);
    if (previous) {
      if (holder !== -1 && now === -1) {
        counts.throws++;
        thrownTo = 1 - holder;
        // Aimed at the other arm's ready point: the arc passes through it.
        const ready = readyPoint(observed, thrownTo, params);
        const miss = arcMiss(observed.ball, observed.ball.vx, observed.ball.vy, params.grav, ready);
        if (!(miss <= ARC_TOLERANCE)) problems.push(`throw by arm ${holder}: its arc passes ${miss} px from arm ${thrownTo}'s ready point`);
      }
      if (holder === -1 && now !== -1) {
        counts.catches++;
        if (thrownTo === -1) {
          // the first catch, of the ball the movie starts with
        } else if (now === thrownTo) {
          counts.passes++;
        } else {
          counts.drops++;
          problems.push(`arm ${now} caught the ball thrown to arm ${thrownTo}`);
        }
      }
    }
    holder = now;
    previous = observed;
    return problems;
  }
  return { frame, counts };
}

export function trackerFor(name, params) {
  if (name === "bend_either_way") return bendTracker(params.segLength);
  if (name === "basketball") return basketballTracker(params);
  if (name === "two_arms_play_catch") return catchTracker(params);
  return null;
}
