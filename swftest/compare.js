// How a test's output and pictures are judged, as Ruffle's runner judges them:
// trace output (tests/framework/src/runner/trace.rs) and images (runner/image_test.rs).
import { PNG } from "pngjs";

// ---- trace output ----

// The movie's output as Ruffle's TestLogBackend holds it (backends/log.rs): every line followed by
// "\n"; NUL characters removed (trace.rs: they are invisible and would interfere with output.txt).
export function outputText(lines) {
  return lines.map((line) => `${line}\n`).join("").replace(/\0/g, "");
}

// Rust's str::lines: split at "\n", a "\r" before it dropped, no empty last line.
function rustLines(text) {
  if (text === "") return [];
  const lines = text.split("\n");
  if (lines[lines.length - 1] === "") lines.pop();
  return lines.map((line) => (line.endsWith("\r") ? line.slice(0, -1) : line));
}

// Rust's f64::from_str: decimal or exponent form, inf/infinity/nan in any case; nothing else.
function rustFloat(text) {
  if (/^[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)$/.test(text)) return Number(text);
  const word = text.replace(/^[+-]/, "").toLowerCase();
  if (word === "inf" || word === "infinity") return text.startsWith("-") ? -Infinity : Infinity;
  if (word === "nan") return NaN;
  return null;
}

// approx's relative_eq!, with f64::EPSILON for a tolerance not given (approximations.rs compare).
function relativeEq(actual, expected, approx) {
  const epsilon = approx.epsilon ?? Number.EPSILON;
  const maxRelative = approx.max_relative ?? Number.EPSILON;
  if (actual === expected) return true;
  if (!Number.isFinite(actual) || !Number.isFinite(expected)) return false;
  const difference = Math.abs(actual - expected);
  if (difference <= epsilon) return true;
  return difference <= Math.max(Math.abs(actual), Math.abs(expected)) * maxRelative;
}

// One failure, with the lines around the first difference.
class Mismatch {
  constructor(summary, line) {
    this.summary = summary;
    this.line = line; // 0-based, or null
  }
}

function exactMismatch(actual, expected) {
  if (actual === expected) return null;
  const a = actual.split("\n"), e = expected.split("\n");
  let line = 0;
  while (line < a.length && line < e.length && a[line] === e[line]) line++;
  return new Mismatch("differs", line);
}

function approxMismatch(actual, expected, approx) {
  const a = rustLines(actual), e = rustLines(expected);
  if (a.length !== e.length) {
    const mismatch = exactMismatch(actual, expected);
    return new Mismatch(`has ${a.length} lines where ${e.length} were expected`, mismatch?.line ?? 0);
  }
  for (let line = 0; line < a.length; line++) {
    const problem = approxLine(a[line], e[line], approx);
    if (problem) return new Mismatch(problem, line);
  }
  return null;
}

function numberProblem(actual, expected, approx) {
  if (relativeEq(actual, expected, approx)) return null;
  return `expected ${expected}, found ${actual} (epsilon ${approx.epsilon ?? "none"}, max_relative ${approx.max_relative ?? "none"})`;
}

// trace.rs test(): a bare number against a bare number; else the first number pattern both lines
// match: its captures as numbers, the rest of the lines as text; else the lines as text.
function approxLine(actual, expected, approx) {
  if (approx.bare_numbers) {
    const x = rustFloat(actual), y = rustFloat(expected);
    if (x !== null && y !== null) {
      if (Number.isNaN(x) && Number.isNaN(y)) return null;
      return numberProblem(x, y, approx);
    }
  }
  for (const pattern of approx.patterns) {
    const x = actual.match(pattern), y = expected.match(pattern);
    if (!x || !y) continue;
    for (let group = 1; group < y.length; group++) {
      const xn = rustFloat(x[group] ?? ""), yn = rustFloat(y[group] ?? "");
      if (xn === null || yn === null) return `capture ${group} of ${pattern} is not a number (${JSON.stringify(x[group])}, expected ${JSON.stringify(y[group])})`;
      const problem = numberProblem(xn, yn, approx);
      if (problem) return problem;
    }
    const global = new RegExp(pattern.source, pattern.flags.includes("g") ? pattern.flags : `${pattern.flags}g`);
    return actual.replace(global, "") === expected.replace(global, "") ? null : "differs outside the approximated numbers";
  }
  return actual === expected ? null : "differs";
}

// null when the output matches `expected` (a file's text), else what differs and where, with a few
// lines of context: the first differing line of each side marked - (expected) and + (actual).
export function compareOutput(actual, expected, approx, expectedName) {
  const mismatch = approx ? approxMismatch(actual, expected, approx) : exactMismatch(actual, expected);
  if (!mismatch) return null;
  // The lines, without the empty one after a last newline.
  const lines = (text) => (text === "" ? [] : (text.endsWith("\n") ? text.slice(0, -1) : text).split("\n"));
  const a = lines(actual), e = lines(expected);
  const at = mismatch.line;
  const context = [];
  for (let i = Math.max(0, at - 3); i < at; i++) context.push(`    ${i + 1}  ${e[i]}`);
  context.push(at < e.length ? `-   ${at + 1}  ${JSON.stringify(e[at])}` : `-   ${at + 1}  (end of ${expectedName})`);
  context.push(at < a.length ? `+   ${at + 1}  ${JSON.stringify(a[at])}` : `+   ${at + 1}  (end of output)`);
  for (let i = at + 1; i < Math.min(e.length, at + 3); i++) context.push(`    ${i + 1}  ${e[i]}`);
  const first = `line ${at + 1}: expected ${at < e.length ? JSON.stringify(e[at]) : "no more lines"}, got ${at < a.length ? JSON.stringify(a[at]) : "no more lines"}`;
  return { summary: `output ${mismatch.summary === "differs" ? "differs from" : `${mismatch.summary}, against`} ${expectedName}`, first, context: context.join("\n") };
}

// ---- images ----

export function readPng(bytes) {
  const png = PNG.sync.read(bytes);
  return { width: png.width, height: png.height, rgba: png.data };
}

export function writePng({ width, height, rgba }) {
  const png = new PNG({ width, height });
  rgba.copy ? rgba.copy(png.data) : png.data.set(rgba);
  return PNG.sync.write(png);
}

// image_test.rs test(): every channel's absolute difference; a check fails when more channels than
// max_outliers differ by more than its tolerance. Returns {error} for a size mismatch, else
// {failed: check or null, outliers, maxDifference, difference (RGBA bytes), alphaDiffers}.
export function compareImages(actual, expected, checks) {
  if (actual.width !== expected.width || actual.height !== expected.height) {
    return { error: `image is not the right size. Expected = ${expected.width}x${expected.height}, actual = ${actual.width}x${actual.height}.` };
  }
  const n = actual.rgba.length;
  const difference = Buffer.alloc(n);
  let alphaDiffers = false;
  let maxDifference = 0;
  for (let i = 0; i < n; i++) {
    const d = Math.abs(actual.rgba[i] - expected.rgba[i]);
    difference[i] = d;
    if (d > maxDifference) maxDifference = d;
    if (i % 4 === 3 && d) alphaDiffers = true;
  }
  for (const check of checks) {
    let outliers = 0;
    for (let i = 0; i < n; i++) if (difference[i] > check.tolerance) outliers++;
    if (outliers > check.max_outliers) return { failed: check, outliers, maxDifference, difference, alphaDiffers };
  }
  return { failed: null, maxDifference, difference, alphaDiffers };
}

// The colour difference as an opaque picture, and the alpha difference as grey (image_test.rs
// difference_color / difference_alpha).
export function differencePictures({ width, height }, difference, alphaDiffers) {
  const color = Buffer.alloc(difference.length), alpha = Buffer.alloc(difference.length);
  for (let i = 0; i < difference.length; i += 4) {
    color[i] = difference[i]; color[i + 1] = difference[i + 1]; color[i + 2] = difference[i + 2]; color[i + 3] = 255;
    alpha[i] = alpha[i + 1] = alpha[i + 2] = difference[i + 3]; alpha[i + 3] = 255;
  }
  return { color: { width, height, rgba: color }, alpha: alphaDiffers ? { width, height, rgba: alpha } : null };
}
