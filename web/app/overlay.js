// The overlay layer: a canvas exactly over the movie, drawing in movie pixels, that never takes the pointer.
// It draws what geometry.js computes from the probe; each layer can be switched on and off.

import { overlayModel } from "./geometry.js";

export const STYLE = {
  bone: "rgba(40, 40, 40, 0.55)",
  joint: "#e8590c",
  tip: "#c2255c",
  target: "#1971c2",
  circle: "rgba(47, 158, 68, 0.9)",
  pointer: "rgba(0, 0, 0, 0.6)",
};

// The canvas fills its stage box, whatever size the page gives it; it draws in movie pixels
// through a transform of the shown size over the movie's, so every mark stays on the movie's point
// at any scale, and its bitmap has a device pixel for each of the screen's.
export function createOverlay(canvas, { width, height }) {
  const context = canvas.getContext("2d");
  const layers = { joints: true, targets: true, circle: true, pointer: false };
  let last = null;

  function fit() {
    const shown = canvas.getBoundingClientRect().width || width;
    const ratio = (window.devicePixelRatio || 1) * (shown / width);
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
    context.setTransform(canvas.width / width, 0, 0, canvas.height / height, 0, 0);
  }
  fit();
  // A new size clears the bitmap: draw the last frame again.
  new ResizeObserver(() => {
    fit();
    if (last) draw(last.kind, last.probe, last.length, last.targetSource);
  }).observe(canvas);

  function draw(kind, probe, length, targetSource) {
    last = { kind, probe, length, targetSource };
    context.clearRect(0, 0, width, height);
    if (!probe) return null;
    const model = overlayModel(kind, probe, length, targetSource);
    if (layers.circle) for (const circle of [model.circle, ...model.circles].filter(Boolean)) drawCircle(context, circle);
    if (layers.targets && model.side) drawSide(context, model.side);
    if (layers.targets) drawTargets(context, model.targets);
    if (layers.joints) drawJoints(context, model);
    if (layers.pointer) drawPointer(context, { x: probe.mouseX, y: probe.mouseY });
    canvas.dataset.drawnFrame = String(probe.frame);
    return model;
  }

  function setLayer(name, on) {
    layers[name] = on;
    if (last) draw(last.kind, last.probe, last.length, last.targetSource);
  }

  return { draw, setLayer, layers };
}

function drawCircle(context, circle) {
  context.save();
  context.strokeStyle = STYLE.circle;
  context.lineWidth = 1.5;
  context.setLineDash([6, 5]);
  context.beginPath();
  context.arc(circle.x, circle.y, circle.r, 0, 2 * Math.PI);
  context.stroke();
  context.setLineDash([]);
  context.fillStyle = STYLE.circle;
  context.fillRect(circle.x - 2, circle.y - 2, 4, 4);
  context.restore();
}

// Side c of the law-of-cosines triangle: from the fixed base to where the free end is sent.
function drawSide(context, { from, to }) {
  context.save();
  context.strokeStyle = STYLE.target;
  context.lineWidth = 1;
  context.setLineDash([3, 4]);
  context.beginPath();
  context.moveTo(from.x, from.y);
  context.lineTo(to.x, to.y);
  context.stroke();
  context.fillStyle = STYLE.target;
  context.font = "italic 12px Georgia, serif";
  haloText(context, "c", (from.x + to.x) / 2 + 5, (from.y + to.y) / 2 + 12);
  context.restore();
}

function drawJoints(context, model) {
  context.save();
  context.strokeStyle = STYLE.bone;
  context.lineWidth = 1;
  for (const bone of model.bones) {
    context.beginPath();
    context.moveTo(bone.from.x, bone.from.y);
    context.lineTo(bone.to.x, bone.to.y);
    context.stroke();
  }
  const tips = model.tips ?? model.joints.slice(0, 1);
  model.joints.forEach((joint) => {
    const tip = tips.includes(joint);
    context.fillStyle = tip ? STYLE.tip : STYLE.joint;
    context.beginPath();
    context.arc(joint.x, joint.y, tip ? 3.5 : 4, 0, 2 * Math.PI);
    context.fill();
  });
  context.restore();
}

function drawTargets(context, targets) {
  context.save();
  context.strokeStyle = STYLE.target;
  context.fillStyle = STYLE.target;
  context.lineWidth = 1.5;
  context.font = "600 11px system-ui, sans-serif";
  context.lineJoin = "round";
  for (const { point, label } of targets) {
    cross(context, point, 6);
    haloText(context, label, point.x + 8, point.y - 8);
  }
  context.restore();
}

// Labels stay readable over the movie's own drawing.
function haloText(context, text, x, y) {
  context.save();
  context.strokeStyle = "rgba(255, 255, 255, 0.9)";
  context.lineWidth = 3;
  context.strokeText(text, x, y);
  context.restore();
  context.fillText(text, x, y);
}

function drawPointer(context, point) {
  context.save();
  context.strokeStyle = STYLE.pointer;
  context.lineWidth = 1;
  cross(context, point, 9);
  context.restore();
}

function cross(context, { x, y }, size) {
  context.beginPath();
  context.moveTo(x - size, y - size);
  context.lineTo(x + size, y + size);
  context.moveTo(x + size, y - size);
  context.lineTo(x - size, y + size);
  context.stroke();
}
