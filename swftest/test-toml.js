// test.toml as Ruffle's runner reads it (ruffle-rs/ruffle tests/framework/src/options.rs and
// options/*.rs): the same keys, every table closed (serde's deny_unknown_fields), the same
// defaults and the same checks (TestOptions::validate, Approximations::validate,
// ImageComparison::checks, the [subtests] merge). A key Ruffle's runner does not know is an
// error, as there.
import { parse } from "smol-toml";

// A value's kind, and how to say it in a message.
const bool = { kind: "boolean" };
const string = { kind: "string" };
const strings = { kind: "array", of: string };
const whole = (max) => ({ kind: "whole", max });
const u8 = whole(255);
const u32 = whole(4294967295);
const float = { kind: "number" };
const table = (fields) => ({ kind: "table", fields });
const mapOf = (value) => ({ kind: "map", value });
const oneOf = (...values) => ({ kind: "enum", values });

const DURATION = table({ secs: whole(Number.MAX_SAFE_INTEGER), nanos: u32 }); // serde's Duration
const CHECK = table({ tolerance: u8, max_outliers: whole(Number.MAX_SAFE_INTEGER), filter: string });
const IMAGE_COMPARISON = table({
  tolerance: u8,
  max_outliers: whole(Number.MAX_SAFE_INTEGER),
  checks: { kind: "array", of: CHECK },
  trigger: { kind: "trigger" },
  known_failure: bool,
});
// tests/framework/src/compiler/{rascal,asc}.rs, by `type`.
const COMPILERS = {
  Rascal: table({
    type: string, target: string, swf_version: u8, frame_rate: float, scripts: strings, classes: strings,
    pcode: strings, use_network: bool,
    stage_rect: table({ x_min: float, y_min: float, x_max: float, y_max: float }),
    optimizations: table({ fold_constants: bool, promote_variables_to_registers: bool }),
  }),
  Asc: table({
    type: string, target: string, class: string, scripts: strings, swf_version: u8, use_network: bool,
    optimize: bool, debug: bool, stage_transform: table({ x: float, y: float }),
  }),
};
// Ruffle's StageQuality names (render/src/quality.rs FromStr).
const QUALITIES = ["low", "medium", "high", "best", "high8x8", "high8x8linear", "high16x16", "high16x16linear"];

const OPTIONS = table({
  num_frames: u32,
  num_ticks: u32,
  tick_rate: float,
  output_path: string,
  sleep_to_meet_frame_rate: bool,
  image_comparisons: mapOf(IMAGE_COMPARISON),
  audio_assertions: mapOf(table({
    frames: { kind: "frames" }, max_amplitude: float, min_max_amplitude: float, known_failure: bool,
  })),
  log_warnings: bool,
  ignore: bool,
  filter: string,
  known_failure: { kind: "known_failure" },
  approximations: table({ bare_numbers: bool, number_patterns: strings, epsilon: float, max_relative: float }),
  player_options: table({
    max_execution_duration: DURATION,
    viewport_dimensions: table({ width: u32, height: u32, scale_factor: float }),
    with_renderer: table({ optional: bool, quality: oneOf(...QUALITIES) }),
    with_audio: bool,
    with_video: bool,
    runtime: oneOf("FlashPlayer", "AIR"),
    version: u8,
    mode: oneOf("Release", "Debug"),
    with_default_font: bool,
  }),
  log_fetch: bool,
  required_features: table({ lzma: bool, jpegxr: bool }),
  fonts: mapOf(table({ family: string, path: string, bold: bool, italic: bool })),
  font_sorts: mapOf(table({ family: string, bold: bool, italic: bool, sort: strings })),
  default_fonts: table(Object.fromEntries(
    ["sans", "serif", "typewriter", "japanese_gothic", "japanese_gothic_mono", "japanese_mincho"].map((k) => [k, strings]))),
  compilers: { kind: "compilers" },
  shared_objects: mapOf(table({ expected: string, known_failure: bool })),
});

// ViewportDimensions and Duration have no defaults: every field must be there.
const ALL_REQUIRED = new Set([DURATION, OPTIONS.fields.player_options.fields.viewport_dimensions]);

class TomlProblem extends Error {}

function check(value, type, where) {
  const fail = (what) => { throw new TomlProblem(`${where}: ${what}, not ${JSON.stringify(value)}`); };
  switch (type.kind) {
    case "boolean": if (typeof value !== "boolean") fail("must be true or false"); return;
    case "string": if (typeof value !== "string") fail("must be a string"); return;
    case "number": if (typeof value !== "number" && typeof value !== "bigint") fail("must be a number"); return;
    case "whole":
      if (!(Number.isInteger(value) || typeof value === "bigint") || value < 0 || value > type.max) {
        fail(`must be a whole number from 0 to ${type.max}`);
      }
      return;
    case "enum": if (!type.values.includes(value)) fail(`must be one of ${type.values.map((v) => JSON.stringify(v)).join(", ")}`); return;
    case "array":
      if (!Array.isArray(value)) fail("must be an array");
      value.forEach((item, i) => check(item, type.of, `${where}[${i}]`));
      return;
    case "map":
      if (!isTable(value)) fail("must be a table");
      for (const [key, item] of Object.entries(value)) check(item, type.value, `${where}.${key}`);
      return;
    case "table":
      if (!isTable(value)) fail("must be a table");
      for (const [key, item] of Object.entries(value)) {
        if (!(key in type.fields)) throw new TomlProblem(`${where ? `${where}.` : ""}${key}: not a key Ruffle's runner knows`);
        check(item, type.fields[key], where ? `${where}.${key}` : key);
      }
      if (ALL_REQUIRED.has(type)) {
        for (const key of Object.keys(type.fields)) if (!(key in value)) throw new TomlProblem(`${where}: needs ${key}`);
      }
      return;
    case "trigger": // image_trigger.rs: a tick number, "last_frame" or "fs_command"
      if (Number.isInteger(value) && value >= 0) return;
      if (typeof value === "string" && (/^\d+$/.test(value) || value === "last_frame" || value === "fs_command")) return;
      fail(`must be "last_frame", "fs_command" or a frame/tick number`);
      return;
    case "known_failure": // known_failure.rs: a boolean, {ruffle_check = bool} or {panic = "message"}
      if (typeof value === "boolean") return;
      if (isTable(value) && Object.keys(value).length === 1) {
        if (typeof value.ruffle_check === "boolean" || typeof value.panic === "string") return;
      }
      fail("must be a boolean, `.ruffle_check = false`, or `.panic = 'message'`");
      return;
    case "frames": // options.rs FrameSelection: [n, ...] or {from, to}
      if (Array.isArray(value) && value.every((n) => Number.isInteger(n) && n >= 0)) return;
      if (isTable(value) && Object.keys(value).sort().join() === "from,to") return;
      fail("must be a list of frames or {from, to}");
      return;
    case "compilers":
      if (!Array.isArray(value)) fail("must be an array of tables");
      value.forEach((item, i) => {
        const kind = COMPILERS[item?.type];
        if (!kind) throw new TomlProblem(`compilers[${i}].type: must be "Rascal" or "Asc", not ${JSON.stringify(item?.type)}`);
        check(item, kind, `compilers[${i}]`);
      });
      return;
    default:
      throw new Error(`unknown kind ${type.kind}`);
  }
}

function isTable(value) {
  return value !== null && typeof value === "object" && !Array.isArray(value) && !(value instanceof Date);
}

// options.rs merge_into_subtest: the subtest's tables are merged into the base, key by key; any other
// value of the subtest wins; an array meeting a table, or two arrays, is an error.
function mergeSubtest(base, subtest, where) {
  const merged = { ...subtest };
  for (const [key, value] of Object.entries(base)) {
    if (!(key in subtest)) {
      merged[key] = value;
      continue;
    }
    const mine = subtest[key];
    if (isTable(value) && isTable(mine)) merged[key] = mergeSubtest(value, mine, `${where}.${key}`);
    else if (isTable(value) && Array.isArray(mine)) throw new TomlProblem(`cannot merge table into array (path = ${where}.${key})`);
    else if (Array.isArray(value) && isTable(mine)) throw new TomlProblem(`cannot merge array into table (path = ${where}.${key})`);
    else if (Array.isArray(value) && Array.isArray(mine)) throw new TomlProblem(`merging arrays isn't supported (path = ${where}.${key})`);
  }
  return merged;
}

// The options with Ruffle's defaults (options.rs TestOptions::default) and its checks.
function withDefaults(raw) {
  check(raw, OPTIONS, "");
  const options = {
    num_frames: null,
    num_ticks: null,
    tick_rate: null,
    output_path: "output.txt",
    sleep_to_meet_frame_rate: false,
    image_comparisons: {},
    audio_assertions: {},
    log_warnings: true,
    ignore: false,
    filter: null,
    known_failure: false,
    approximations: null,
    player_options: {},
    log_fetch: false,
    required_features: {},
    fonts: {},
    font_sorts: {},
    default_fonts: {},
    compilers: [],
    shared_objects: {},
    ...raw,
  };
  for (const key of ["num_frames", "num_ticks", "tick_rate"]) if (options[key] !== null) options[key] = Number(options[key]);
  options.known_failure = knownFailure(options.known_failure);
  // runner.rs TestRunner::new
  if (options.num_frames === null && options.num_ticks === null) {
    throw new TomlProblem("must specify at least one of num_frames or num_ticks");
  }
  // options.rs validate: one capture per trigger, except fs_command
  const seen = new Set();
  for (const [name, comparison] of Object.entries(options.image_comparisons)) {
    comparison.trigger = trigger(comparison.trigger);
    comparison.checks = imageChecks(name, comparison);
    if (comparison.trigger !== "fs_command") {
      if (seen.has(comparison.trigger)) {
        throw new TomlProblem(`Multiple captures are set to trigger ${comparison.trigger}. This likely isn't intended!`);
      }
      seen.add(comparison.trigger);
    }
  }
  // approximations.rs validate, and the patterns as JavaScript regular expressions
  if (options.approximations) {
    const approx = { bare_numbers: false, number_patterns: [], epsilon: null, max_relative: null, ...options.approximations };
    if (!approx.bare_numbers && approx.number_patterns.length === 0) {
      throw new TomlProblem("approximations with `bare_numbers = false` should have at least one explicit number pattern");
    }
    approx.patterns = approx.number_patterns.map((pattern) => {
      try {
        return new RegExp(pattern);
      } catch (error) {
        throw new TomlProblem(`approximations.number_patterns: ${JSON.stringify(pattern)} is not a pattern this runner can read (${error.message})`);
      }
    });
    options.approximations = approx;
  }
  return options;
}

function knownFailure(value) {
  if (value === false) return { kind: "none" };
  if (value === true) return { kind: "trace", ruffleCheck: true };
  if ("panic" in value) return { kind: "panic", message: value.panic };
  return { kind: "trace", ruffleCheck: value.ruffle_check };
}

function trigger(value) {
  if (value === undefined || value === "last_frame") return "last_frame";
  if (value === "fs_command") return "fs_command";
  return Number(value);
}

// image_comparison.rs ImageComparison::checks
function imageChecks(name, comparison) {
  const simple = comparison.tolerance !== undefined || comparison.max_outliers !== undefined;
  if (simple && comparison.checks?.length) {
    throw new TomlProblem(`image_comparisons.${name}: Both simple and advanced checks are defined. ` +
      "Either remove 'tolerance' & 'max_outliers', or move it to 'checks'.");
  }
  if (comparison.checks?.length) {
    return comparison.checks.map((c) => ({ tolerance: 0, max_outliers: 0, filter: null, ...c }));
  }
  return [{ tolerance: comparison.tolerance ?? 0, max_outliers: comparison.max_outliers ?? 0, filter: null }];
}

// The tests of one test.toml: one, or one per [subtests] entry (options.rs read_with_subtests).
// Returns [{subtest, options}] or throws an Error whose message is one line.
export function readTestToml(text) {
  let raw;
  try {
    raw = parse(text);
  } catch (error) {
    const line = error.line ? `line ${error.line}, column ${error.column}: ` : "";
    throw new Error(`not TOML: ${line}${String(error.message).split("\n")[0]}`);
  }
  try {
    const { subtests, ...base } = raw;
    if (subtests === undefined) return [{ subtest: null, options: withDefaults(base) }];
    if (!isTable(subtests)) throw new TomlProblem("'configs' field should be a table");
    const names = Object.keys(subtests);
    if (names.length < 2) throw new TomlProblem("If present, the [subtests] table must have at least two entries.");
    return names.map((name) => {
      if (!isTable(subtests[name])) throw new TomlProblem(`subtests.${name}: must be a table`);
      return { subtest: name, options: withDefaults(mergeSubtest(base, subtests[name], name)) };
    });
  } catch (error) {
    if (error instanceof TomlProblem) throw new Error(error.message);
    throw error;
  }
}

// cfg-like `filter` expressions (options/expression.rs, cfg_expr): all(...), any(...), not(...),
// key = "value" with key os, arch or family, evaluated for the machine the browser runs on.
const PLATFORM = {
  os: { linux: "linux", darwin: "macos", win32: "windows", freebsd: "freebsd" }[process.platform] ?? process.platform,
  arch: { x64: "x86_64", arm64: "aarch64", ia32: "x86", arm: "arm" }[process.arch] ?? process.arch,
  family: process.platform === "win32" ? "windows" : "unix",
};

export function evaluateFilter(expression) {
  const tokens = expression.match(/\s*(all|any|not|[A-Za-z_]+|"[^"]*"|[(),=])\s*/g)?.map((t) => t.trim()) ?? [];
  if (tokens.join("").replace(/\s/g, "") !== expression.replace(/\s/g, "")) throw new Error(`filter: cannot parse ${JSON.stringify(expression)}`);
  let at = 0;
  const next = () => tokens[at++];
  function expr() {
    const word = next();
    if (["all", "any", "not"].includes(word)) {
      if (next() !== "(") throw new Error(`filter: cannot parse ${JSON.stringify(expression)}`);
      const values = [];
      while (tokens[at] !== ")") {
        values.push(expr());
        if (tokens[at] === ",") at++;
        else if (tokens[at] !== ")") throw new Error(`filter: cannot parse ${JSON.stringify(expression)}`);
      }
      at++;
      if (word === "not") return !values[0];
      return word === "all" ? values.every(Boolean) : values.some(Boolean);
    }
    if (!(word in PLATFORM)) throw new Error(`filter: Unknown predicate used in expression: ${word}`);
    if (next() !== "=") throw new Error(`filter: cannot parse ${JSON.stringify(expression)}`);
    const value = next();
    return value?.startsWith('"') && value.slice(1, -1) === PLATFORM[word];
  }
  const result = expr();
  if (at !== tokens.length) throw new Error(`filter: cannot parse ${JSON.stringify(expression)}`);
  return result;
}
