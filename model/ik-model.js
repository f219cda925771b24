// Independent model of Chapter 14's movies, written from the book text
// (../shared/book/chapter14-inverse-kinematics.txt beside the repository), not from the compiled
// code. For each example, step(state, mouse, options) returns the state one
// frame later: what the example's onEnterFrame leaves in the display list.
// Which examples there are, and the book's values of their FlashVars
// variables, come from the catalogue (examples.json); the rest is here.
//
// state  = { segments: [{x, y, rotation}, ...], ball: {x, y, vx, vy} | null }
//          (the same shape as a probe snapshot; seg0 first)
// mouse  = { x, y }: _xmouse/_ymouse as the movie sees them (see mousePixel)
// options.params  = the example's variables (segLength, numSegments, grav,
//                   bounce, vx/vy start values; defaults from the book)
// options.kick(vxBefore) → vxAfter: stands in for checkHit's
//                   `vx += Math.random() * 2 - 1` (ch14_08); the tests pass
//                   the observed vx and check it separately (checkKick).
//
// options.resolve(where, candidates) → value: picks one of two twips where
//                   the last ulp of a libm function could decide (see Clip).
//
// The result of step also carries `ambiguities` (those picks) and, for
// ch14_08, `events` ({hit, vxBeforeKick, vyBeforeKick, dist}).
//
// How the player stores values (measured on Ruffle 0.6.0; see tests/README.md):
//   _x, _y      whole twips (1/20 px), truncated toward zero; a non-finite
//               value is ignored (the property keeps its value).
//   _rotation   stored as given, wrapped into [-180, 180] with the remainder
//               of a division by 360; reading returns the stored value;
//               non-finite values are ignored.
//   _xmouse     the pointer position (a float32 from the browser) truncated
//               to twips, then rounded to whole pixels, ties to even; moves
//               outside the player are not seen (see mouseAxis).
// The examples read back what they just set (seg0._x in the next line), so the
// model stores through the same rules before anything reads the value.

// ---- the player's storage rules ------------------------------------------

export const TWIPS_PER_PIXEL = 20;

const I32_MIN = -(2 ** 31);
const I32_MAX = 2 ** 31 - 1;

// Twips are a 32-bit integer in the player: no -0, saturating at the ends.
export function storeTwips(value, previous) {
  if (!Number.isFinite(value)) return previous;
  const twips = Math.min(I32_MAX, Math.max(I32_MIN, Math.trunc(value * TWIPS_PER_PIXEL))) + 0;
  return twips / TWIPS_PER_PIXEL;
}

export function storeRotation(degrees, previous) {
  if (!Number.isFinite(degrees)) return previous;
  let wrapped = degrees % 360;
  if (wrapped < -180) wrapped += 360;
  else if (wrapped > 180) wrapped -= 360;
  return wrapped;
}

export function roundHalfEven(value) {
  const floor = Math.floor(value);
  const fraction = value - floor;
  if (fraction < 0.5) return floor;
  if (fraction > 0.5) return floor + 1;
  return floor % 2 === 0 ? floor : floor + 1;
}

// The pointer as the movie reads it, one axis. Measured (Chromium 156,
// Ruffle 0.6.0): the page's pointer coordinate arrives as a 32-bit float,
// Ruffle keeps the position in whole twips, truncated, and _xmouse rounds
// that to whole pixels, ties to even. So 100.546875 px → 2010 twips → 100.5
// → 100, but 100.5625 → 2011 twips → 100.55 → 101. `origin` is the player's
// page position (the float rounding happens in page coordinates).
export function mouseAxis(stageValue, origin = 0) {
  const offset = Math.fround(origin + stageValue) - origin;
  const twips = Math.trunc(offset * TWIPS_PER_PIXEL);
  return roundHalfEven(twips / TWIPS_PER_PIXEL);
}

// The movie's _xmouse/_ymouse after the pointer moved to (x, y) in stage
// pixels, given what it saw before: a move outside the player isn't seen.
export function mousePixel(previous, x, y, { stage = { width: 550, height: 400 }, origin = { x: 0, y: 0 } } = {}) {
  const inside = x >= 0 && y >= 0 && x < stage.width && y < stage.height;
  if (!inside) return previous;
  return { x: mouseAxis(x, origin.x), y: mouseAxis(y, origin.y) };
}

// How close (in twips) a value may come to a twip boundary before the last
// bit of a sine or an arctangent could put it on the other side. The player's
// maths (Rust's libm in wasm) and JavaScript's may differ in the last ulp,
// about 1e-12 px here; 1e-6 twip leaves a wide margin and is still far below
// anything a wrong formula would produce.
export const AMBIGUOUS_TWIPS = 1e-6;

// The values _x/_y could end up as: one, or two neighbouring twips when the
// value lies within AMBIGUOUS_TWIPS of a boundary.
export function twipCandidates(value) {
  const low = storeTwips(value - AMBIGUOUS_TWIPS / TWIPS_PER_PIXEL, NaN);
  const high = storeTwips(value + AMBIGUOUS_TWIPS / TWIPS_PER_PIXEL, NaN);
  return low === high ? [low] : [low, high];
}

// A movie clip as the examples see it: setting a property stores it the way
// the player does, so later reads see the stored value. When a stored
// position could be either of two twips (see twipCandidates), resolve(path,
// candidates) picks one (the tests pick the one the movie shows; undefined
// keeps the plain truncation) and the choice is recorded in `ambiguities`.
class Clip {
  constructor({ x, y, rotation }, path = "clip", resolve = null, ambiguities = []) {
    this.x = x;
    this.y = y;
    this.rotation = rotation;
    this.path = path;
    this.resolve = resolve;
    this.ambiguities = ambiguities;
  }
  storePosition(property, value) {
    if (!Number.isFinite(value)) return this[property];
    const candidates = twipCandidates(value);
    if (candidates.length === 1) return candidates[0];
    const where = `${this.path}.${property}`;
    const chosen = this.resolve?.(where, candidates) ?? storeTwips(value);
    this.ambiguities.push({ where, value, candidates, chosen });
    return chosen;
  }
  set _x(v) {
    this.x = this.storePosition("x", v);
  }
  get _x() {
    return this.x;
  }
  set _y(v) {
    this.y = this.storePosition("y", v);
  }
  get _y() {
    return this.y;
  }
  set _rotation(v) {
    this.rotation = storeRotation(v, this.rotation);
  }
  get _rotation() {
    return this.rotation;
  }
  plain() {
    return { x: this.x, y: this.y, rotation: this.rotation };
  }
}

function clipsOf(state, options) {
  const ambiguities = [];
  options.ambiguities = ambiguities;
  return state.segments.map((s, i) => new Clip(s, `segments[${i}]`, options.resolve, ambiguities));
}

function withSegments(state, clips, options, extra = {}) {
  return { ...state, segments: clips.map((c) => c.plain()), ambiguities: options.ambiguities, ...extra };
}

import catalogue from "../examples.json" with { type: "json" };

// ---- the chapter's functions ---------------------------------------------

// "Reaching with a single segment": turn toward (x, y).
function rotateToward(seg, x, y) {
  const dx = x - seg._x;
  const dy = y - seg._y;
  const angle = Math.atan2(dy, dx);
  seg._rotation = (angle * 180) / Math.PI;
  return angle;
}

// drag(seg, x, y) from ch14_03.
function drag(seg, x, y, segLength) {
  const dx = x - seg._x;
  const dy = y - seg._y;
  const angle = Math.atan2(dy, dx);
  seg._rotation = (angle * 180) / Math.PI;
  seg._x = x - Math.cos(angle) * segLength;
  seg._y = y - Math.sin(angle) * segLength;
}

// reach(seg, x, y) from ch14_07: rotate, return where seg would have to be.
function reach(seg, x, y, segLength) {
  const dx = x - seg._x;
  const dy = y - seg._y;
  const angle = Math.atan2(dy, dx);
  seg._rotation = (angle * 180) / Math.PI;
  const tx = x - Math.cos(angle) * segLength;
  const ty = y - Math.sin(angle) * segLength;
  return { tx, ty };
}

// position(segA, segB) from ch14_07: put segB on segA's free end.
function position(segA, segB, segLength) {
  const angle = (segA._rotation * Math.PI) / 180;
  segB._x = segA._x + Math.cos(angle) * segLength;
  segB._y = segA._y + Math.sin(angle) * segLength;
}

function dragChain(clips, mouse, count, segLength) {
  drag(clips[0], mouse.x, mouse.y, segLength);
  for (let i = 0; i < count - 1; i++) drag(clips[i + 1], clips[i]._x, clips[i]._y, segLength);
}

function reachAll(clips, x, y, numSegments, segLength) {
  let target = reach(clips[0], x, y, segLength);
  for (let i = 1; i < numSegments; i++) target = reach(clips[i], target.tx, target.ty, segLength);
}

function positionAll(clips, numSegments, segLength) {
  for (let i = numSegments - 1; i >= 1; i--) position(clips[i], clips[i - 1], segLength);
}

// moveBall() from ch14_08. ball is a Clip-like object with vx, vy beside it.
function moveBall(ball, motion, p) {
  const halfWidth = p.ballWidth / 2;
  const halfHeight = p.ballHeight / 2;
  const top = 0;
  const bottom = p.stageHeight;
  const left = 0;
  const right = p.stageWidth;
  motion.vy += p.grav;
  ball._x = ball._x + motion.vx;
  ball._y = ball._y + motion.vy;
  if (ball._x > right - halfWidth) {
    ball._x = right - halfWidth;
    motion.vx *= p.bounce;
  } else if (ball._x < left + halfWidth) {
    ball._x = left + halfWidth;
    motion.vx *= p.bounce;
  }
  if (ball._y > bottom - halfHeight) {
    ball._y = bottom - halfHeight;
    motion.vy *= p.bounce;
  } else if (ball._y < top + halfHeight) {
    ball._y = top + halfHeight;
    motion.vy *= p.bounce;
  }
}

// How far seg0's free end (tx, ty in checkHit) is from the ball.
function tipDistance(seg0, ball, segLength) {
  const angle = (seg0._rotation * Math.PI) / 180;
  const tx = seg0._x + Math.cos(angle) * segLength;
  const ty = seg0._y + Math.sin(angle) * segLength;
  const dx = tx - ball._x;
  const dy = ty - ball._y;
  return Math.sqrt(dx * dx + dy * dy);
}

// checkHit() from ch14_08, except that the random kick comes from kick().
function checkHit(seg0, ball, motion, p, kick) {
  const dist = tipDistance(seg0, ball, p.segLength);
  if (dist < p.ballWidth / 2) {
    const vxBeforeKick = motion.vx;
    const vyBeforeKick = motion.vy;
    motion.vx = kick(motion.vx);
    motion.vy -= 1;
    return { hit: true, vxBeforeKick, vyBeforeKick, dist };
  }
  return { hit: false, dist };
}

// Law of cosines (ch14_09). bendFor(D, B) says which way the elbow bends:
// +1 as in the book, -1 the other way (B and C subtracted: D + B * -1 is
// exactly D - B in doubles, so one formula serves both listings).
function lawOfCosines(seg0, seg1, mouse, segLength, bendFor) {
  const dx = mouse.x - seg1._x;
  const dy = mouse.y - seg1._y;
  const dist = Math.sqrt(dx * dx + dy * dy);
  const a = segLength;
  const b = segLength;
  const c = Math.min(dist, a + b);
  const B = Math.acos((b * b - a * a - c * c) / (-2 * a * c));
  const C = Math.acos((c * c - a * a - b * b) / (-2 * a * b));
  const D = Math.atan2(dy, dx);
  const bend = bendFor(D, B);
  const E = D + B * bend + Math.PI + C * bend;
  seg1._rotation = ((D + B * bend) * 180) / Math.PI;
  seg0._x = seg1._x + Math.cos(D + B * bend) * segLength;
  seg0._y = seg1._y + Math.sin(D + B * bend) * segLength;
  seg0._rotation = (E * 180) / Math.PI;
}

// ---- the examples ----------------------------------------------------------

const defaultKick = (vx) => vx + Math.random() * 2 - 1;

const STAGE = { stageWidth: 550, stageHeight: 400 };

// One frame of a movie whose onEnterFrame only moves segments: `move` sets
// the clips (the player's storage rules apply) and the new state is read back.
function moveSegments(state, options, move) {
  const clips = clipsOf(state, options);
  move(clips, options.params);
  return withSegments(state, clips, options);
}

// How many segments a step moves: the example's numSegments variable where the
// book has one (FlashVars can change it), else the fixed count in its code.
function chainLength(params) {
  return params.numSegments ?? params.segments;
}

// "Dragging": seg0 follows the mouse, each next segment follows the one before.
function dragExample(own) {
  return {
    motion: "drag",
    params: own,
    step: (state, mouse, options) =>
      moveSegments(state, options, (clips, p) => dragChain(clips, mouse, chainLength(p), p.segLength)),
  };
}

// reposition(clips, numSegments, segLength) after reaching: positionAll, or
// positionSeg0 for the version that only puts seg0 back on seg1's end.
function reachExample(own, reposition) {
  return {
    motion: "reach",
    params: own,
    step: (state, mouse, options) =>
      moveSegments(state, options, (clips, p) => {
        const count = chainLength(p);
        reachAll(clips, mouse.x, mouse.y, count, p.segLength);
        reposition(clips, count, p.segLength);
      }),
  };
}

function positionSeg0(clips, numSegments, segLength) {
  position(clips[1], clips[0], segLength);
}

// bend: +1 as in the book, -1 the other way (see lawOfCosines).
function cosinesExample(bend) {
  return {
    motion: "cosines",
    bend,
    params: { segments: 2 },
    step: (state, mouse, options) =>
      moveSegments(state, options, (clips, p) => lawOfCosines(clips[0], clips[1], mouse, p.segLength, () => bend)),
  };
}

// Each example's onEnterFrame, by its name in the catalogue. motion: how the
// chain moves, which the browser suite's checks beside the frame comparison
// follow ("drag": seg0's free end on the mouse; "reach": the base stays put;
// "ball": so, and the arm hits the ball; "cosines": the triangle's geometry;
// "basketball", "catch": the exercises' own rules, model/exercise-checks.js).
// params: the values the movie has that are no FlashVars (the catalogue gives
// those); `segments` is how many clips it shows after frame 1 (the stage has
// them, or IkProbe/the example attaches them).
const STEPS = {
  ch14_01: {
    motion: "reach",
    params: { segments: 1 },
    step: (state, mouse, options) => moveSegments(state, options, (clips) => rotateToward(clips[0], mouse.x, mouse.y)),
  },
  ch14_02: dragExample({ segments: 1 }),
  drag_two_segments_inline: dragExample({ segments: 2 }),
  ch14_03: dragExample({ segments: 2 }),
  ch14_04: dragExample({ segments: 6 }),
  ch14_05: dragExample({ segments: 50 }),
  ch14_06: reachExample({ segments: 2 }, positionSeg0),
  reach_with_reach_function: reachExample({ segments: 2 }, positionSeg0),
  ch14_07: reachExample({ segments: 2 }, positionAll),
  ch14_08: {
    motion: "ball",
    params: {
      segments: 2,
      ballWidth: 40,
      ballHeight: 40,
      ...STAGE,
    },
    step(state, mouse, options) {
      const { params, kick = defaultKick } = options;
      const clips = clipsOf(state, options);
      const ball = new Clip({ x: state.ball.x, y: state.ball.y, rotation: 0 }, "ball", options.resolve, options.ambiguities);
      const motion = { vx: state.ball.vx, vy: state.ball.vy };
      moveBall(ball, motion, params);
      reachAll(clips, ball._x, ball._y, params.numSegments, params.segLength);
      positionAll(clips, params.numSegments, params.segLength);
      const events = checkHit(clips[0], ball, motion, params, kick);
      return withSegments(state, clips, options, {
        ball: { x: ball.x, y: ball.y, vx: motion.vx, vy: motion.vy },
        events,
      });
    },
  },
  ch14_09: cosinesExample(+1),
  law_of_cosines_bend_other: cosinesExample(-1),
};

// ---- beyond the chapter: the exercises the book leaves open ---------------
//
// This project's answers, not the book's code (the catalogue's part "Beyond
// the chapter"), modelled from the rules their page text states. These movies
// keep variables the probe doesn't show (which way the arm bends, whether the
// ball is held, the score ...): a state's `memory` holds them; the tests carry
// it from one frame's prediction to the next (a state without memory is the
// movie's first frame).

// bend_either_way: the elbow stays up. The arm keeps its bend while that bend
// keeps the elbow level with the base or above it (on screen, y grows down);
// when it would drop the elbow and the other bend would not, it flips.
export function elbowDrops(upperAngle) {
  return Math.sin(upperAngle) > 0;
}

// The rule as bendFor for lawOfCosines; memory.bend is the bend the arm has.
function keepElbowUp(memory, events) {
  return (D, B) => {
    events.flipped = elbowDrops(D + B * memory.bend) && !elbowDrops(D - B * memory.bend);
    if (events.flipped) memory.bend = -memory.bend;
    events.bend = memory.bend;
    return memory.bend;
  };
}

// The ball games share these rules (params as in the movies):
//   the tip catches a flying ball when it is within the ball's radius and the
//   ball has been in the air more than catchDelay frames (so the hand that
//   threw it doesn't catch it again at once); a held ball sits on the tip;
//   the arm carries it, easing toward its lift point (liftAngle degrees from
//   its base, liftReach of the arm's length out: each frame it reaches for
//   the point easing from the ball toward it) and throws it from within
//   liftRange px of it; the throw reaches a point (x, y) in
//   time = max(1, |dx| / throwSpeed) frames of moveBall (vy += grav first),
//   so vx = dx / time, vy = dy / time - grav * (time + 1) / 2.

function tipOf(seg0, segLength) {
  const angle = (seg0._rotation * Math.PI) / 180;
  return { x: seg0._x + Math.cos(angle) * segLength, y: seg0._y + Math.sin(angle) * segLength };
}

export function liftPoint(base, p, liftAngle = p.liftAngle) {
  const angle = (liftAngle * Math.PI) / 180;
  const length = p.numSegments * p.segLength * p.liftReach;
  return { x: base._x + Math.cos(angle) * length, y: base._y + Math.sin(angle) * length };
}

// Where a held ball is to go next (not stored: the arm reaches there and the
// ball is put on the tip afterwards).
function carryPoint(ball, point, easing) {
  return { x: ball._x + (point.x - ball._x) * easing, y: ball._y + (point.y - ball._y) * easing };
}

function holdBall(seg0, ball, segLength) {
  const tip = tipOf(seg0, segLength);
  ball._x = tip.x;
  ball._y = tip.y;
}

function nearPoint(ball, point, range) {
  const dx = point.x - ball._x;
  const dy = point.y - ball._y;
  return Math.sqrt(dx * dx + dy * dy) < range;
}

// The release velocity that puts the ball's arc through (x, y).
export function throwVelocity(from, x, y, p) {
  const dx = x - from.x;
  const dy = y - from.y;
  const time = Math.max(1, Math.abs(dx) / p.throwSpeed);
  return { vx: dx / time, vy: dy / time - (p.grav * (time + 1)) / 2 };
}

// checkHit's test, with the catch delay.
function tipCatches(seg0, ball, airTime, p) {
  return tipDistance(seg0, ball, p.segLength) < p.ballWidth / 2 && airTime > p.catchDelay;
}

function ballClip(state, options) {
  return new Clip({ x: state.ball.x, y: state.ball.y, rotation: 0 }, "ball", options.resolve, options.ambiguities);
}

const BALL_GAME = {
  vx: 5,
  vy: 0,
  bounce: -0.9,
  ballWidth: 40,
  ballHeight: 40,
  easing: 0.2,
  liftReach: 0.75,
  liftRange: 2,
  catchDelay: 10,
  ...STAGE,
};

// basketball: one arm (seg0 on seg1, as ch14_08), a hoop at hoopX, hoopY;
// a basket when a flying ball's centre crosses the hoop's line downward
// within hoopWidth / 2 of its middle.
function basketballStep(state, mouse, options) {
  const p = options.params;
  const n = p.numSegments;
  const clips = clipsOf(state, options);
  const ball = ballClip(state, options);
  const motion = { vx: state.ball.vx, vy: state.ball.vy };
  const memory = { ...(state.memory ?? { holding: false, airTime: 0, score: 0 }) };
  const events = { caught: false, thrown: null, basket: false };
  const lastY = ball._y;
  let aim;
  if (memory.holding) {
    aim = carryPoint(ball, liftPoint(clips[n - 1], p), p.easing);
  } else {
    moveBall(ball, motion, p);
    aim = { x: ball._x, y: ball._y };
  }
  reachAll(clips, aim.x, aim.y, n, p.segLength);
  positionAll(clips, n, p.segLength);
  if (memory.holding) {
    holdBall(clips[0], ball, p.segLength);
    if (nearPoint(ball, liftPoint(clips[n - 1], p), p.liftRange)) {
      Object.assign(motion, throwVelocity(ball, p.hoopX, p.hoopY, p));
      Object.assign(memory, { holding: false, airTime: 0 });
      events.thrown = { from: { x: ball.x, y: ball.y }, vx: motion.vx, vy: motion.vy };
    }
  } else {
    if (lastY < p.hoopY && ball._y >= p.hoopY && Math.abs(ball._x - p.hoopX) < p.hoopWidth / 2) {
      memory.score++;
      events.basket = true;
    }
    memory.airTime++;
    if (tipCatches(clips[0], ball, memory.airTime, p)) {
      memory.holding = true;
      motion.vx = 0;
      motion.vy = 0;
      holdBall(clips[0], ball, p.segLength);
      events.caught = true;
    }
  }
  return withSegments(state, clips, options, { ball: { x: ball.x, y: ball.y, vx: motion.vx, vy: motion.vy }, memory, events });
}

// two_arms_play_catch: arm 0 is seg0 on seg1 (left), arm 1 seg2 on seg3
// (right). The arm on whose side of the middle between the bases the ball is
// reaches for it; the other reaches for its ready point (readyAngle, mirrored
// for the right arm) and waits there. The holder carries the ball to its lift
// point and throws it at the other arm's ready point.
export function armAngle(arm, angle) {
  return arm === 0 ? angle : -180 - angle;
}

function twoArmsStep(state, mouse, options) {
  const p = { ...options.params, numSegments: 2 };
  const clips = clipsOf(state, options);
  const ball = ballClip(state, options);
  const motion = { vx: state.ball.vx, vy: state.ball.vy };
  const memory = { ...(state.memory ?? { holder: -1, thrownTo: -1, airTime: 0, passes: 0 }) };
  const events = { caught: -1, thrownBy: -1, thrown: null, pass: false };
  const tip = (arm) => clips[2 * arm];
  const base = (arm) => clips[2 * arm + 1];
  const reachWith = (arm, x, y) => {
    const target = reach(tip(arm), x, y, p.segLength);
    reach(base(arm), target.tx, target.ty, p.segLength);
    position(base(arm), tip(arm), p.segLength);
  };
  const ready = (arm) => liftPoint(base(arm), p, armAngle(arm, p.readyAngle));
  const lift = (arm) => liftPoint(base(arm), p, armAngle(arm, p.liftAngle));

  let side = memory.holder;
  if (memory.holder === -1) {
    moveBall(ball, motion, p);
    side = ball._x < (base(0)._x + base(1)._x) / 2 ? 0 : 1;
    reachWith(side, ball._x, ball._y);
  } else {
    const carry = carryPoint(ball, lift(memory.holder), p.easing);
    reachWith(memory.holder, carry.x, carry.y);
  }
  const other = ready(1 - side);
  reachWith(1 - side, other.x, other.y);
  if (memory.holder === -1) {
    memory.airTime++;
    if (tipCatches(tip(side), ball, memory.airTime, p)) {
      if (side === memory.thrownTo) {
        memory.passes++;
        events.pass = true;
      }
      memory.holder = side;
      motion.vx = 0;
      motion.vy = 0;
      holdBall(tip(side), ball, p.segLength);
      events.caught = side;
    }
  } else {
    const holder = memory.holder;
    holdBall(tip(holder), ball, p.segLength);
    if (nearPoint(ball, lift(holder), p.liftRange)) {
      const catcher = 1 - holder;
      const aim = ready(catcher);
      Object.assign(motion, throwVelocity(ball, aim.x, aim.y, p));
      Object.assign(memory, { holder: -1, thrownTo: catcher, airTime: 0 });
      events.thrownBy = holder;
      events.thrown = { from: { x: ball.x, y: ball.y }, to: aim, vx: motion.vx, vy: motion.vy };
    }
  }
  return withSegments(state, clips, options, { ball: { x: ball.x, y: ball.y, vx: motion.vx, vy: motion.vy }, memory, events });
}

Object.assign(STEPS, {
  bend_either_way: {
    motion: "cosines",
    bend: "either",
    params: { segments: 2 },
    step(state, mouse, options) {
      const memory = { ...(state.memory ?? { bend: 1 }) };
      const events = { flipped: false, bend: memory.bend };
      const next = moveSegments(state, options, (clips, p) =>
        lawOfCosines(clips[0], clips[1], mouse, p.segLength, keepElbowUp(memory, events)));
      return { ...next, memory, events };
    },
  },
  basketball: {
    motion: "basketball",
    params: { numSegments: 2, segments: 2, ...BALL_GAME, liftAngle: -60, hoopWidth: 50 },
    step: basketballStep,
  },
  two_arms_play_catch: {
    motion: "catch",
    params: { segments: 4, ...BALL_GAME, liftAngle: -75, readyAngle: -30 },
    step: twoArmsStep,
  },
});

// The catalogue's examples, in its order, each with its step; params are the
// book's values, the catalogue's FlashVars ones with the model's own.
export const EXAMPLES = Object.fromEntries(catalogue.examples.map(({ name, params }) => {
  if (!STEPS[name]) throw new Error(`model/ik-model.js has no step for ${name}, which examples.json lists`);
  return [name, { ...STEPS[name], params: { ...STEPS[name].params, ...params } }];
}));
for (const name of Object.keys(STEPS)) {
  if (!EXAMPLES[name]) throw new Error(`model/ik-model.js has a step for ${name}, which examples.json does not list`);
}

// Runs one frame of example `name`; params override the book's values.
// options.resolve(where, candidates): see Clip. The result lists the
// ambiguous stores in `ambiguities`.
export function step(name, state, mouse, { params = {}, kick, resolve } = {}) {
  const example = EXAMPLES[name];
  if (!example) throw new Error(`no model for example ${name}`);
  return example.step(state, mouse, { params: { ...example.params, ...params }, kick, resolve });
}

// ---- checks beside the frame-by-frame comparison -------------------------

// checkHit's kick: vx changes by Math.random() * 2 - 1, so by [-1, 1).
// The difference is taken in floating point, hence the 1e-12 allowance.
export function checkKick(vxBefore, vxAfter) {
  const change = vxAfter - vxBefore;
  return change >= -1 - 1e-12 && change < 1 + 1e-12;
}

// Geometry of the two-segment law-of-cosines arm, from the chapter's
// procedure: seg1 is the fixed base, seg0 sits on seg1's end and reaches.
// Returns the measurements the tests hold against their tolerances.
export function cosinesGeometry(state, mouse, segLength) {
  const [seg0, seg1] = state.segments;
  const tipAngle = (seg0.rotation * Math.PI) / 180;
  const tip = { x: seg0.x + Math.cos(tipAngle) * segLength, y: seg0.y + Math.sin(tipAngle) * segLength };
  const upperLength = Math.hypot(seg0.x - seg1.x, seg0.y - seg1.y);
  const toMouse = { x: mouse.x - seg1.x, y: mouse.y - seg1.y };
  const dist = Math.hypot(toMouse.x, toMouse.y);
  const reachable = dist <= 2 * segLength;
  // Where the tip should be: on the mouse, or as far along the line as it goes.
  const scale = reachable ? 1 : (2 * segLength) / dist;
  const wanted = { x: seg1.x + toMouse.x * scale, y: seg1.y + toMouse.y * scale };
  const tipError = Math.hypot(tip.x - wanted.x, tip.y - wanted.y);
  // Which side of the base→mouse line the elbow is on: > 0 is clockwise on
  // screen (y grows downward), the book's bend; < 0 the other way.
  const elbowSide = (toMouse.x * (seg0.y - seg1.y) - toMouse.y * (seg0.x - seg1.x)) / (dist || 1);
  return { tip, upperLength, dist, reachable, tipError, elbowSide };
}
