// The parameter table (web/parameters.js) is the one source of the bounds: the probe compiled into
// every movie (as2/IkProbe.as) keeps the same ones, each example's default (its "params" in
// examples.json) is the book's value in its class, and values from a URL are clamped or dropped
// with the words the page shows.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { PARAMETERS, checkQuery, checkValue, parametersOf } from "../../web/parameters.js";
import { EXAMPLES } from "../../web/examples.js";

const root = new URL("../..", import.meta.url).pathname;
const read = (file) => readFileSync(join(root, file), "utf8");

// The rows of IkProbe.limits(), as written in the AS2 source.
function probeLimits() {
  const source = read("as2/IkProbe.as");
  const body = /static function limits\(\):Array\s*\{([\s\S]*?)\n    \}/.exec(source);
  assert.ok(body, "as2/IkProbe.as has no static function limits():Array");
  const rows = body[1].match(/\{[^{}]*\}/g) ?? [];
  return rows.map((row) => {
    const match = /^\{name: "(\w+)", kind: "(\w+)", min: (-?[\d.]+), max: (-?[\d.]+)\}$/.exec(row);
    assert.ok(match, `IkProbe.limits(): cannot read the row ${row}`);
    return { name: match[1], kind: match[2], min: Number(match[3]), max: Number(match[4]) };
  });
}

test("IkProbe.limits() gives each parameter the table's kind and bounds, in the table's order", () => {
  const table = PARAMETERS.map(({ name, kind, min, max }) => ({ name, kind, min, max }));
  assert.deepEqual(probeLimits(), table);
});

test("each example's default is the value its class gives the variable", () => {
  for (const example of EXAMPLES) {
    for (const param of example.params) {
      const declared = new RegExp(`var ${param.name}:Number = (-?[\\d.]+);`).exec(read(`as2/${example.className}.as`));
      assert.ok(declared, `as2/${example.className}.as declares no ${param.name}:Number with a value`);
      assert.equal(param.default, Number(declared[1]), `${example.name}: ${param.name}`);
    }
  }
});

test("a row's bounds hold the examples' defaults, and an integer's bounds are whole", () => {
  for (const row of PARAMETERS) {
    assert.ok(["integer", "number"].includes(row.kind), `${row.name}: kind ${row.kind}`);
    assert.ok(row.min < row.max, `${row.name}: min ${row.min}, max ${row.max}`);
    if (row.kind === "integer") assert.ok(Number.isInteger(row.min) && Number.isInteger(row.max), row.name);
  }
  for (const example of EXAMPLES) {
    for (const { name, min, max, default: value } of example.params) {
      assert.ok(value >= min && value <= max, `${example.name}: ${name} ${value} outside ${min}..${max}`);
    }
  }
});

test("an example's parameters come in the table's order with its own defaults; a name not in the table is refused", () => {
  assert.deepEqual(parametersOf({ segLength: 24, numSegments: 50 }).map(({ name, default: value }) => [name, value]), [["numSegments", 50], ["segLength", 24]]);
  assert.deepEqual(parametersOf({}), []);
  assert.throws(() => parametersOf({ segLenght: 60 }), /^Error: segLenght: not in the parameter table \(web\/parameters\.js\)$/);
});

const numSegments = { name: "numSegments", kind: "integer", min: 1, max: 200, default: 2 };
const grav = { name: "grav", kind: "number", min: -2, max: 2, default: 0.5 };

test("values outside the bounds are clamped, fractions of a count rounded, the rest dropped, each said", () => {
  const cases = [
    [numSegments, "7", 7, null],
    [numSegments, "100000", 200, "numSegments 100000 is above 200: using 200"],
    [numSegments, "-3", 1, "numSegments -3 is below 1: using 1"],
    [numSegments, "2.5", 3, "numSegments 2.5 is not a whole number: using 3"],
    [numSegments, "0.4", 1, "numSegments 0.4 is below 1: using 1"],
    [numSegments, "NaN", 2, 'numSegments "NaN" is not a number: using the book\'s 2'],
    [numSegments, "Infinity", 2, "numSegments Infinity is not a finite number: using the book's 2"],
    [numSegments, "1e400", 2, "numSegments 1e400 is not a finite number: using the book's 2"],
    [numSegments, "five", 2, 'numSegments "five" is not a number: using the book\'s 2'],
    [numSegments, "", 2, "numSegments is empty: using the book's 2"],
    [numSegments, "  ", 2, "numSegments is empty: using the book's 2"],
    [grav, "0.25", 0.25, null],
    [grav, "-2", -2, null],
    [grav, "1e300", 2, "grav 1e300 is above 2: using 2"],
    [grav, "-Infinity", 0.5, "grav -Infinity is not a finite number: using the book's 0.5"],
    [grav, "x".repeat(100), 0.5, `grav "${"x".repeat(40)}…" is not a number: using the book's 0.5`],
  ];
  for (const [param, text, value, notice] of cases) {
    assert.deepEqual(checkValue(param, text), { value, notice }, `${param.name}=${JSON.stringify(text)}`);
  }
});

test("a query: absent values are the book's, repeated and unknown names are said", () => {
  const { values, notices } = checkQuery([numSegments, grav], "?name=ch14_08&numSegments=4&numSegments=9&spin=1&grav=9", {
    pageKeys: ["name"], owner: "ch14_08",
  });
  assert.deepEqual(values, { numSegments: 4, grav: 2 });
  assert.deepEqual(notices, [
    "grav 9 is above 2: using 2",
    'numSegments is given 2 times: using the first, "4"',
    '"spin" is not a parameter of ch14_08 (it reads numSegments, grav): ignored',
  ]);
  assert.deepEqual(checkQuery([numSegments], "").values, { numSegments: 2 });
});
