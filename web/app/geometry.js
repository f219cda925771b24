// What the overlays draw, computed from the probe's reading of the movie (segments' _x, _y, _rotation,
// the mouse, the ball) with the chapter's own definitions. Pure functions: no DOM.

const RAD = Math.PI / 180;

export function segmentEnd(segment, length) {
  const angle = segment.rotation * RAD;
  return { x: segment.x + Math.cos(angle) * length, y: segment.y + Math.sin(angle) * length };
}

// Every pivot (each segment's _x, _y) plus the free end of seg0, which is the tip of the chain.
export function joints(segments, length) {
  if (segments.length === 0) return [];
  const pivots = segments.map((segment) => ({ x: segment.x, y: segment.y }));
  return [segmentEnd(segments[0], length), ...pivots];
}

// The reaching method: seg0 reaches for the target; where it would like to stand (tx, ty) is the target
// of seg1, and so on up to the base. Each segment's _rotation already points at its own target, so
// tx, ty = target - (cos, sin)(rotation) * segLength.
export function reachTargets(segments, target, length) {
  const targets = [];
  let aim = target;
  for (const segment of segments) {
    const angle = segment.rotation * RAD;
    const point = { x: aim.x - Math.cos(angle) * length, y: aim.y - Math.sin(angle) * length };
    targets.push({ aim, point, label: segments.length > 1 ? `t${targets.length}` : "tx, ty" });
    aim = point;
  }
  return targets;
}

// The law of cosines solves for the mouse, clipped to side c = min(dist, a + b) from the base seg1.
export function cosinesTarget(base, target, length) {
  const dx = target.x - base.x;
  const dy = target.y - base.y;
  const dist = Math.sqrt(dx * dx + dy * dy);
  const c = Math.min(dist, 2 * length);
  const scale = dist === 0 ? 0 : c / dist;
  return { aim: target, point: { x: base.x + dx * scale, y: base.y + dy * scale }, label: "target" };
}

// A fixed base can only reach as far as the whole chain is long.
export function reachCircle(segments, length) {
  if (segments.length === 0) return null;
  const base = segments[segments.length - 1];
  return { x: base.x, y: base.y, r: segments.length * length };
}

// Two arms of two segments each, arm k being seg(2k) on its base seg(2k+1).
function twoArms(segments) {
  return [segments.slice(0, 2), segments.slice(2, 4)].filter((arm) => arm.length === 2);
}

// Everything the overlay layer needs for one frame, by example kind.
export function overlayModel(kind, probe, length, targetSource = "mouse") {
  const segments = probe.segments ?? [];
  const mouse = { x: probe.mouseX, y: probe.mouseY };
  const target = targetSource === "ball" && probe.ball ? { x: probe.ball.x, y: probe.ball.y } : mouse;
  const model = { joints: joints(segments, length), bones: [], targets: [], circle: null, circles: [], side: null };
  model.bones = segments.map((segment) => ({ from: segment, to: segmentEnd(segment, length) }));
  if (kind === "rotate") {
    model.targets = reachTargets(segments.slice(0, 1), target, length);
    model.circle = reachCircle(segments.slice(0, 1), length);
  } else if (kind === "reach") {
    model.targets = reachTargets(segments, target, length);
    model.circle = reachCircle(segments, length);
  } else if (kind === "cosines" && segments.length >= 2) {
    model.targets = [cosinesTarget(segments[1], target, length)];
    model.side = { from: segments[1], to: model.targets[0].point };
    model.circle = reachCircle(segments.slice(0, 2), length);
  } else if (kind === "two-arms") {
    const arms = twoArms(segments);
    const armJoints = arms.map((arm) => joints(arm, length));
    model.joints = armJoints.flat();
    model.tips = armJoints.map((points) => points[0]);
    model.circles = arms.map((arm) => reachCircle(arm, length));
  }
  return model;
}

// Which overlays mean something for an example kind (dragged chains have no fixed base or tx, ty;
// the two arms show their joints and reach circles).
export function overlaysFor(kind) {
  return { joints: true, targets: kind !== "drag" && kind !== "two-arms", circle: kind !== "drag" };
}
