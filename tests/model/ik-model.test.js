// Unit tests of the model: the player's storage rules (values measured on
// Ruffle 0.6.0, see tests/README.md) and one hand-worked frame per kind of example.
// Run: node --test tests/model/
import test from "node:test";
import assert from "node:assert/strict";
import {
  EXAMPLES,
  checkKick,
  cosinesGeometry,
  mousePixel,
  roundHalfEven,
  step,
  storeRotation,
  storeTwips,
  throwVelocity,
} from "../../model/ik-model.js";
import catalogue from "../../examples.json" with { type: "json" };

const close = (actual, expected, tolerance, what) =>
  assert.ok(Math.abs(actual - expected) <= tolerance, `${what}: expected ${expected}, got ${actual}`);

test("_x/_y store whole twips truncated toward zero", () => {
  assert.equal(storeTwips(100.123), 100.1);
  assert.equal(storeTwips(-3.33), -3.3);
  assert.equal(storeTwips(-0.04), 0);
  assert.equal(storeTwips(0.05), 0.05);
  assert.equal(storeTwips(12.999), 12.95);
  assert.equal(storeTwips(-12.999), -12.95);
  // 100.075 * 20 rounds to 2001.5 in doubles: still 2001 whole twips.
  assert.equal(100.075 * 20, 2001.5);
  assert.equal(storeTwips(100.075), 100.05);
  // 0.35 * 3 is 1.0499999999999998 in doubles, so times 20 just under 21:
  // one twip lower than decimal arithmetic would say, on both sides of zero.
  assert.equal(0.35 * 3 * 20, 20.999999999999996);
  assert.equal(storeTwips(0.35 * 3), 1);
  assert.equal(storeTwips(-0.35 * 3), -1);
  // 0.15 * 20 = 3.0000000000000004 → 3 twips.
  assert.equal(storeTwips(0.15), 0.15);
});

test("_x/_y ignore non-finite values", () => {
  assert.equal(storeTwips(NaN, 42.5), 42.5);
  assert.equal(storeTwips(Infinity, 7), 7);
  assert.equal(storeTwips(-Infinity, -7), -7);
});

test("_rotation wraps into [-180, 180] and keeps fractions", () => {
  assert.equal(storeRotation(190), -170);
  assert.equal(storeRotation(180), 180);
  assert.equal(storeRotation(-180), -180);
  assert.equal(storeRotation(-190), 170);
  assert.equal(storeRotation(360), 0);
  assert.equal(storeRotation(540), 180);
  assert.equal(storeRotation(-540), -180);
  assert.equal(storeRotation(12.345678901234), 12.345678901234);
  assert.equal(storeRotation(NaN, 33), 33);
});

test("mouse: whole pixels, ties to even, outside moves unseen", () => {
  assert.equal(roundHalfEven(100.5), 100);
  assert.equal(roundHalfEven(101.5), 102);
  assert.equal(roundHalfEven(10.25), 10);
  assert.equal(roundHalfEven(20.75), 21);
  assert.equal(roundHalfEven(0.5), 0);
  const seen = { x: 10, y: 20 };
  assert.deepEqual(mousePixel(seen, 100.5, 3.5), { x: 100, y: 4 });
  assert.deepEqual(mousePixel(seen, -1, 100), seen);
  assert.deepEqual(mousePixel(seen, 550, 100), seen);
  assert.deepEqual(mousePixel(seen, 300, 400), seen);
  assert.deepEqual(mousePixel(seen, 549.4, 399.4), { x: 549, y: 399 });
  // Truncated to twips before the rounding (measured in Chromium + Ruffle).
  assert.deepEqual(mousePixel(seen, 100.546875, 100.5625), { x: 100, y: 101 });
  // The browser's float32: 340.55 is 340.54998779296875, so 290.5 at origin 50.
  const origin = { x: 50, y: 50 };
  assert.deepEqual(mousePixel(seen, 290.55, 290.6, { origin }), { x: 290, y: 291 });
  assert.deepEqual(mousePixel(seen, 468.54051974369213, 140.51589611917734, { origin }), { x: 468, y: 140 });
});

const seg = (x, y, rotation = 0) => ({ x, y, rotation });

test("ch14_01 turns seg0 toward the mouse and moves nothing", () => {
  const next = step("ch14_01", { segments: [seg(100, 100)], ball: null }, { x: 100, y: 200 });
  assert.deepEqual(next.segments, [seg(100, 100, 90)]);
  const back = step("ch14_01", { segments: [seg(100, 100)], ball: null }, { x: 0, y: 100 });
  assert.equal(back.segments[0].rotation, 180);
});

test("ch14_02 hangs seg0 120 px behind the mouse", () => {
  const next = step("ch14_02", { segments: [seg(100, 100)], ball: null }, { x: 300, y: 100 });
  assert.deepEqual(next.segments, [seg(180, 100, 0)]);
  // A diagonal: 3-4-5 triangle, 120 px along it.
  const diag = step("ch14_02", { segments: [seg(0, 0)], ball: null }, { x: 300, y: 400 });
  close(diag.segments[0].x, 300 - 72, 0.05, "x");
  close(diag.segments[0].y, 400 - 96, 0.05, "y");
});

test("ch14_03 drags seg1 on seg0's stored (twip) position", () => {
  const state = { segments: [seg(0, 0), seg(-100, 0)], ball: null };
  const next = step("ch14_03", state, { x: 100.0, y: 33 });
  const [s0, s1] = next.segments;
  // seg0 is 60 px from the mouse (less up to one twip per axis).
  close(Math.hypot(100 - s0.x, 33 - s0.y), 60, 0.08, "seg0 to mouse");
  // Both positions are whole twips.
  for (const v of [s0.x, s0.y, s1.x, s1.y]) assert.equal(Math.trunc(v * 20) / 20, v);
  close(Math.hypot(s0.x - s1.x, s0.y - s1.y), 60, 0.08, "seg1 to seg0");
  assert.deepEqual(next, step("drag_two_segments_inline", state, { x: 100.0, y: 33 }));
});

test("ch14_04 drags six segments, ch14_05 fifty", () => {
  const six = { segments: Array.from({ length: 6 }, (_, i) => seg(200 - 100 * i, 200)), ball: null };
  const next6 = step("ch14_04", six, { x: 400, y: 200 });
  assert.deepEqual(
    next6.segments.map((s) => s.x),
    [340, 280, 220, 160, 100, 40],
  );
  const fifty = { segments: Array.from({ length: 50 }, () => seg(-2000, 100)), ball: null };
  const next50 = step("ch14_05", fifty, { x: 500, y: 100 });
  assert.equal(next50.segments[49].x, 500 - 24 * 50);
});

test("ch14_07 reaches: seg0 toward the mouse, seg1 toward seg0's target, then positions", () => {
  const state = { segments: [seg(200, 200), seg(140, 200)], ball: null };
  const next = step("ch14_07", state, { x: 300, y: 200 });
  assert.deepEqual(next.segments, [seg(200, 200, 0), seg(140, 200, 0)]);
  // Straight down from the base, out of reach: after a while the arm points
  // at the mouse, and the base (seg1) never moves.
  let down = state;
  for (let frame = 0; frame < 60; frame++) down = step("ch14_07", down, { x: 140, y: 400 });
  assert.deepEqual([down.segments[1].x, down.segments[1].y], [140, 200]);
  close(down.segments[1].rotation, 90, 1e-6, "seg1 rotation");
  close(down.segments[0].rotation, 90, 1e-6, "seg0 rotation");
  close(down.segments[0].x, 140, 0.05, "seg0 x");
  close(down.segments[0].y, 260, 0.05, "seg0 y");
  assert.deepEqual(step("ch14_06", state, { x: 300, y: 200 }), next);
  assert.deepEqual(step("reach_with_reach_function", state, { x: 300, y: 200 }), next);
});

test("ch14_08 moveBall: gravity, walls, and the kick on a hit", () => {
  const far = { segments: [seg(100, 300), seg(40, 300)], ball: { x: 540, y: 100, vx: 5, vy: 0 } };
  const next = step("ch14_08", far, null, { kick: () => assert.fail("no hit expected") });
  // 545 is past the right wall (550 - 20): put back on it, vx bounces.
  assert.deepEqual(next.ball, { x: 530, y: 100.5, vx: -4.5, vy: 0.5 });
  assert.equal(next.events.hit, false);
  const floor = { segments: [seg(100, 300), seg(40, 300)], ball: { x: 300, y: 379, vx: 0, vy: 3 } };
  assert.deepEqual(step("ch14_08", floor, null, { kick: () => 0 }).ball, { x: 300, y: 380, vx: 0, vy: -3.15 });
  // The arm's tip on the ball: vy -1 and vx from kick().
  const under = { segments: [seg(300, 200), seg(240, 200)], ball: { x: 360, y: 200, vx: 0, vy: -0.5 } };
  const hit = step("ch14_08", under, null, { kick: (vx) => vx + 0.25 });
  assert.equal(hit.events.hit, true);
  assert.deepEqual([hit.ball.vx, hit.ball.vy], [0.25, -1]);
  assert.ok(checkKick(0, 0.25) && checkKick(2, 1.0000001 + 1 - 1e-9 - 0.0000001) && !checkKick(0, 1.5));
});

test("ch14_09 and the other bend reach a point in range with the tip", () => {
  const state = { segments: [seg(200, 100), seg(100, 100)], ball: null };
  const mouse = { x: 160, y: 160 };
  const book = step("ch14_09", state, mouse);
  // D = 45°, B = 45°, C = 90°: seg1 points down, the elbow at (100, 160).
  close(book.segments[1].rotation, 90, 1e-9, "seg1 rotation");
  close(book.segments[0].x, 100, 0.05, "elbow x");
  close(book.segments[0].y, 160, 0.05, "elbow y");
  close(book.segments[0].rotation, 0, 1e-9, "seg0 rotation");
  const other = step("law_of_cosines_bend_other", state, mouse);
  close(other.segments[1].rotation, 0, 1e-9, "seg1 rotation (other)");
  close(other.segments[0].x, 160, 0.05, "elbow x (other)");
  close(other.segments[0].rotation, 90, 1e-9, "seg0 rotation (other)");
  const g1 = cosinesGeometry(book, mouse, 60);
  const g2 = cosinesGeometry(other, mouse, 60);
  assert.ok(g1.tipError < 0.1 && g2.tipError < 0.1);
  assert.ok(g1.elbowSide > 0 && g2.elbowSide < 0);
});

test("law of cosines out of reach: arm straight along the line to the mouse", () => {
  const state = { segments: [seg(200, 100), seg(100, 100)], ball: null };
  const mouse = { x: 100, y: 390 };
  const next = step("ch14_09", state, mouse);
  const g = cosinesGeometry(next, mouse, 60);
  assert.equal(g.reachable, false);
  assert.ok(g.tipError < 0.1, `tip ${g.tipError} off the line`);
  close(next.segments[1].rotation, 90, 1e-9, "seg1 straight down");
});

test("law of cosines with the mouse on the base keeps the arm (NaN is not stored)", () => {
  const state = { segments: [seg(200, 100, 5), seg(100, 100, 7)], ball: null };
  const next = step("ch14_09", state, { x: 100, y: 100 });
  assert.deepEqual(next.segments, state.segments);
});

test("every example of the catalogue has a step, in the catalogue's order, a motion and a segment count", () => {
  assert.deepEqual(Object.keys(EXAMPLES), catalogue.examples.map((example) => example.name));
  for (const [name, example] of Object.entries(EXAMPLES)) {
    assert.equal(typeof example.step, "function", name);
    assert.ok(["drag", "reach", "ball", "cosines", "basketball", "catch"].includes(example.motion), `${name}: motion ${example.motion}`);
    assert.ok(example.params.segments >= 1, name);
  }
});

test("twipCandidates: two neighbouring twips only right at a boundary", async () => {
  const { twipCandidates } = await import("../../model/ik-model.js");
  assert.deepEqual(twipCandidates(100.123), [100.1]);
  assert.deepEqual(twipCandidates(0.35 * 3), [1, 1.05]);
  assert.deepEqual(twipCandidates(-0.35 * 3), [-1.05, -1]);
  assert.deepEqual(twipCandidates(1.05 + 1e-6), [1.05]);
});

// ---- beyond the chapter ----

test("bend_either_way keeps the elbow up: flips to the other bend on the right, back on the left, keeps it below", () => {
  const base = seg(275, 200);
  const at = (state, mouse) => step("bend_either_way", state, mouse);
  // The mouse right of the base: ch14_09's bend (1) would drop the elbow, so it flips to -1.
  const right = at({ segments: [seg(335, 200), base], ball: null }, { x: 355, y: 200 });
  assert.equal(right.memory.bend, -1);
  assert.equal(right.events.flipped, true);
  assert.ok(right.segments[0].y < 200, `elbow ${right.segments[0].y} above the base`);
  // Still right, a little higher: the bend it has keeps the elbow up, it keeps it.
  const higher = at(right, { x: 350, y: 180 });
  assert.equal(higher.memory.bend, -1);
  assert.equal(higher.events.flipped, false);
  // Left of the base: -1 would drop the elbow there, 1 keeps it up.
  const left = at(higher, { x: 195, y: 200 });
  assert.equal(left.memory.bend, 1);
  assert.ok(left.segments[0].y < 200);
  // Below the base both bends drop the elbow: the arm keeps its bend.
  const below = at(left, { x: 275, y: 280 });
  assert.equal(below.memory.bend, 1);
  assert.equal(below.events.flipped, false);
  assert.ok(below.segments[0].y > 200);
  // The tip is on the mouse each time, as in ch14_09.
  for (const [state, mouse] of [[right, { x: 355, y: 200 }], [left, { x: 195, y: 200 }], [below, { x: 275, y: 280 }]]) {
    assert.ok(cosinesGeometry(state, mouse, 60).tipError < 0.1);
  }
});

test("throwVelocity: moveBall's frames (vy += grav, then move) land on the target after |dx| / throwSpeed frames", () => {
  const p = { throwSpeed: 7, grav: 0.5 };
  const from = { x: 170, y: 220 };
  const { vx, vy } = throwVelocity(from, 450, 150, p);
  let x = from.x;
  let y = from.y;
  let speed = vy;
  for (let frame = 0; frame < 40; frame++) {
    speed += p.grav;
    x += vx;
    y += speed;
  }
  close(x, 450, 1e-9, "x after 40 frames");
  close(y, 150, 1e-9, "y after 40 frames");
  assert.equal(vx, 7);
});

function run(name, frames, start) {
  let state = start;
  const seen = [];
  for (let frame = 1; frame <= frames; frame++) {
    state = step(name, state, null);
    seen.push({ frame, state });
  }
  return seen;
}

test("basketball: catches the falling ball, carries it, throws it with the arc through the hoop, scores", () => {
  const start = { segments: [seg(190, 300), seg(130, 300)], ball: { x: 60, y: 60, vx: 5, vy: 0 } };
  const frames = run("basketball", 200, start);
  const caught = frames.find((f) => f.state.events.caught);
  const thrown = frames.find((f) => f.state.events.thrown);
  const basket = frames.find((f) => f.state.events.basket);
  assert.ok(caught && thrown && basket && caught.frame < thrown.frame && thrown.frame < basket.frame,
    `catch ${caught?.frame}, throw ${thrown?.frame}, basket ${basket?.frame}`);
  // While held, the ball is on the tip and at rest.
  const held = frames.filter((f) => f.frame >= caught.frame && f.frame < thrown.frame);
  for (const { state } of held) {
    const s0 = state.segments[0];
    const tip = { x: s0.x + Math.cos((s0.rotation * Math.PI) / 180) * 60, y: s0.y + Math.sin((s0.rotation * Math.PI) / 180) * 60 };
    assert.ok(Math.hypot(tip.x - state.ball.x, tip.y - state.ball.y) < 0.1);
    assert.equal(state.ball.vx, 0);
  }
  const release = thrown.state.events.thrown;
  assert.deepEqual({ vx: thrown.state.ball.vx, vy: thrown.state.ball.vy },
    throwVelocity(release.from, 450, 150, EXAMPLES.basketball.params));
  assert.equal(basket.state.memory.score, 1);
});

test("two_arms_play_catch: the arms pass the ball to each other, each catch by the arm it was thrown to", () => {
  const start = {
    segments: [seg(190, 300), seg(130, 300), seg(480, 300), seg(420, 300)],
    ball: { x: 60, y: 60, vx: 5, vy: 0 },
  };
  const frames = run("two_arms_play_catch", 400, start);
  const catches = frames.filter((f) => f.state.events.caught >= 0).map((f) => f.state.events.caught);
  assert.ok(catches.length >= 6, `${catches.length} catches`);
  catches.forEach((arm, i) => assert.equal(arm, i % 2, `catch ${i + 1} by arm ${arm}`));
  assert.equal(frames.at(-1).state.memory.passes, catches.length - 1);
  // The right arm's base never moves.
  for (const { state } of frames) assert.deepEqual([state.segments[3].x, state.segments[3].y], [420, 300]);
});
