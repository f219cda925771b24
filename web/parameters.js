// The book's variables a movie reads from FlashVars: one row each, the one place their kinds and
// bounds are written. Which example reads which, with the book's value, is in the catalogue
// (examples.json, an example's "params").
// as2/IkProbe.as holds the same kinds and bounds for a movie played on its own;
// tests/unit/parameters.test.js reads both files and checks they agree.
//
// kind "integer": a count (rounded to a whole number); kind "number": any finite number.
// step is only the form's increment.

export const PARAMETERS = [
  { name: "numSegments", kind: "integer", min: 1, max: 200, step: 1 },
  { name: "segLength", kind: "number", min: 5, max: 200, step: 1 },
  { name: "vx", kind: "number", min: -30, max: 30, step: 0.5 },
  { name: "vy", kind: "number", min: -30, max: 30, step: 0.5 },
  { name: "grav", kind: "number", min: -2, max: 2, step: 0.05 },
  { name: "bounce", kind: "number", min: -1.5, max: 0, step: 0.05 },
  // Beyond the chapter: the ball games' throws (px a frame across) and the hoop.
  { name: "throwSpeed", kind: "number", min: 1, max: 20, step: 0.5 },
  { name: "hoopX", kind: "number", min: 300, max: 530, step: 5 },
  { name: "hoopY", kind: "number", min: 60, max: 300, step: 5 },
];

// The parameters of one example, in the table's order, each with the example's default:
// bookValues is its "params" in the catalogue, { segLength: 60, ... }.
export function parametersOf(bookValues) {
  const unknown = Object.keys(bookValues).filter((name) => !PARAMETERS.some((row) => row.name === name));
  if (unknown.length) throw new Error(`${unknown.join(", ")}: not in the parameter table (web/parameters.js)`);
  return PARAMETERS.filter((row) => Object.hasOwn(bookValues, row.name)).map((row) => ({ ...row, default: bookValues[row.name] }));
}

// Longer texts from a URL are cut in what the page prints.
const SHOWN_CHARS = 40;
export const shown = (text) => (text.length > SHOWN_CHARS ? `${text.slice(0, SHOWN_CHARS)}…` : text);

// The value to use for a text given for param, and, when that is not the value given, why:
// { value, notice }. notice is null when the text was taken as it is. A page's own option (not a
// book's variable) says whose default it falls back to in param.defaultOf.
export function checkValue(param, text) {
  const whose = param.defaultOf ?? "the book's";
  const book = (why) => ({ value: param.default, notice: `${param.name} ${why}: using ${whose} ${param.default}` });
  if (text.trim() === "") return book("is empty");
  const number = Number(text);
  if (Number.isNaN(number)) return book(`${JSON.stringify(shown(text))} is not a number`);
  if (!Number.isFinite(number)) return book(`${shown(text)} is not a finite number`);
  const whole = param.kind === "integer" ? Math.round(number) : number;
  if (whole < param.min) return { value: param.min, notice: `${param.name} ${shown(text)} is below ${param.min}: using ${param.min}` };
  if (whole > param.max) return { value: param.max, notice: `${param.name} ${shown(text)} is above ${param.max}: using ${param.max}` };
  if (whole !== number) return { value: whole, notice: `${param.name} ${shown(text)} is not a whole number: using ${whole}` };
  return { value: number, notice: null };
}

// Reads a page's query: each of params through checkValue (the book's value when absent), the
// page's own options (names in pageKeys) left to the page. Returns { values, notices }, one
// notice for each value not taken as given, each name given twice, and each name nobody reads.
// listed: the names the notice about an unknown name offers instead (default: the parameters').
export function checkQuery(params, search, { pageKeys = [], owner = "this page", listed = params.map((param) => param.name) } = {}) {
  const query = new URLSearchParams(search);
  const notices = [];
  const values = {};
  for (const param of params) {
    const given = query.getAll(param.name);
    if (given.length === 0) {
      values[param.name] = param.default;
      continue;
    }
    const { value, notice } = checkValue(param, given[0]);
    values[param.name] = value;
    if (notice) notices.push(notice);
  }
  const known = new Set([...params.map((param) => param.name), ...pageKeys]);
  const seen = new Set();
  for (const name of query.keys()) {
    if (seen.has(name)) continue;
    seen.add(name);
    const count = query.getAll(name).length;
    if (!known.has(name)) {
      const offered = listed.length ? `it reads ${listed.join(", ")}` : "it reads none";
      notices.push(`${JSON.stringify(shown(name))} is not a parameter of ${owner} (${offered}): ignored`);
    } else if (count > 1) {
      notices.push(`${name} is given ${count} times: using the first, ${JSON.stringify(shown(query.get(name)))}`);
    }
  }
  return { values, notices };
}
