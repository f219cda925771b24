// The catalogue of the examples (examples.json) is the one list of them: each entry has its class,
// its stage file and its movie, its sections and figures come in the book's order, and no other
// file of the project lists the examples again (the two READMEs' tables, written for a reader,
// are held to it here).
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { NEW_MOVIE } from "../../web/new-movie.js";
import catalogue from "../../examples.json" with { type: "json" };

const root = new URL("../..", import.meta.url).pathname;
const read = (file) => readFileSync(join(root, file), "utf8");
const { parts, examples } = catalogue;
const KINDS = ["rotate", "drag", "reach", "cosines", "two-arms"];

test("every example has a unique name, its class, its stage file and its movie; no stage file or class is left out", () => {
  const names = examples.map((example) => example.name);
  assert.deepEqual([...new Set(names)], names, "a name is given twice");
  for (const { name, className } of examples) {
    assert.match(name, /^[a-z][a-z0-9_]*$/, name);
    assert.ok(existsSync(join(root, "as2", `${className}.as`)), `${name}: as2/${className}.as is missing`);
    assert.ok(existsSync(join(root, "swf", `${name}.swf`)), `${name}: swf/${name}.swf is missing`);
    const stage = read(`fla_equivalents/${name}.toml`);
    assert.equal(/^class = "(\w+)"/m.exec(stage)?.[1], className, `fla_equivalents/${name}.toml: [movie] class`);
    assert.doesNotMatch(stage, /^title\s*=/m, `fla_equivalents/${name}.toml: the catalogue names the example, not its stage file`);
  }
  // The New movie page's blank document is a stage file of no example.
  const stageFiles = readdirSync(join(root, "fla_equivalents")).filter((file) => file.endsWith(".toml") && file !== `${NEW_MOVIE.name}.toml`)
    .map((file) => file.slice(0, -5));
  assert.deepEqual(stageFiles.sort(), [...names].sort(), `fla_equivalents/*.toml (but ${NEW_MOVIE.name}) against the catalogue`);
  // The probe, and its entry for frame code, are no example's class.
  const probe = ["IkProbe.as", "IkTimeline.as"];
  const classes = readdirSync(join(root, "as2")).filter((file) => file.endsWith(".as") && !probe.includes(file)).map((file) => file.slice(0, -3));
  assert.deepEqual(classes.sort(), examples.map((example) => example.className).sort(), "as2/*.as (but IkProbe, IkTimeline) against the catalogue");
});

test("the parts come in the catalogue's order, the book's four before the exercises', and every field is one the readers know", () => {
  const seen = [...new Set(examples.map((example) => example.part))];
  assert.deepEqual(seen, parts, "each part once, in the order of parts");
  for (const example of examples) {
    assert.ok(KINDS.includes(example.kind), `${example.name}: kind ${example.kind}`);
    assert.ok(example.figure === null || /^14-\d+( – 14-\d+)?$/.test(example.figure), `${example.name}: figure ${example.figure}`);
    assert.ok(typeof example.section === "string" && typeof example.description === "string", example.name);
    assert.equal(typeof example.params, "object", `${example.name}: params`);
    const known = ["name", "className", "part", "section", "variant", "figure", "kind", "target", "segLength", "params", "description", "explanation"];
    for (const field of Object.keys(example)) assert.ok(known.includes(field), `${example.name}: unknown field ${field}`);
  }
  const beyond = examples.filter((example) => example.part === parts.at(-1));
  assert.ok(beyond.every((example) => example.figure === null && example.explanation?.length), "the exercises have no figure and an explanation");
});

// The chapter's text sits beside the repository, as for tests/unit/verbatim.test.js.
const bookPath = process.env.CH14_BOOK || join(root, "..", "shared", "book", "chapter14-inverse-kinematics.txt");
const skip = !existsSync(bookPath) && !process.env.CI ? `the chapter's text is not at ${bookPath} (set CH14_BOOK to its path)` : false;

test("the book's examples come in its order: each section is a heading of the chapter, each figure's caption is there, both in order", { skip }, () => {
  const lines = readFileSync(bookPath, "utf8").split(/\r?\n/).map((line) => line.trim());
  const book = examples.filter((example) => example.part !== parts.at(-1));
  let lastHeading = 0;
  let lastFigure = 0;
  for (const example of book) {
    for (const heading of example.section.split(" · ")) {
      const at = lines.indexOf(heading);
      assert.ok(at >= 0, `${example.name}: no heading "${heading}" in the chapter`);
      assert.ok(at >= lastHeading, `${example.name}: "${heading}" (line ${at + 1}) comes before the example above's`);
      lastHeading = at;
    }
    if (example.figure) {
      const first = example.figure.split(" ")[0];
      const at = lines.findIndex((line) => line.startsWith(`Figure ${first}.`));
      assert.ok(at > lastFigure, `${example.name}: Figure ${first}'s caption is missing or comes before the example above's`);
      lastFigure = at;
    }
  }
  const text = lines.join(" ");
  for (const example of examples.filter((entry) => entry.part === parts.at(-1))) {
    const quoted = /^The chapter: "(.+?)"/.exec(example.explanation[0])?.[1];
    assert.ok(quoted && text.includes(quoted.replace(/[.?!]$/, "")), `${example.name}: the exercise's words, ${JSON.stringify(quoted)}, are not the chapter's`);
  }
});

// A file lists the examples when it names three or more of them each beside its class (within a
// line or two; a name alone, or a class alone, is how a test or a comment speaks of one); the
// catalogue is the one such file. The READMEs' tables, for a reader, list them too: they must say
// what the catalogue says.
const TEXT = /\.(js|rs|xml|toml|html|as|json|sh)$|^ch14$/;
// What is built or installed, not written, is not read (nor dotfiles).
const NOT_SOURCE = ["node_modules", "target", "build", "swf", "test-results", "playwright-report"];

function sourceFiles(dir = "") {
  return readdirSync(join(root, dir), { withFileTypes: true }).flatMap((entry) => {
    const file = dir ? `${dir}/${entry.name}` : entry.name;
    if (entry.name.startsWith(".") || (!dir && NOT_SOURCE.includes(entry.name))) return [];
    return entry.isDirectory() ? sourceFiles(file) : [file];
  });
}

test("no file but the catalogue lists the examples with their classes, and the READMEs' tables follow it", () => {
  const files = sourceFiles().filter((file) => TEXT.test(file.split("/").at(-1)) && file !== "examples.json");
  const listing = files.filter((file) => {
    const text = read(file);
    const beside = ({ name, className }) =>
      new RegExp(`\\b${name}\\b[^]{0,80}\\b${className}\\b|\\b${className}\\b[^]{0,80}\\b${name}\\b`).test(text);
    return examples.filter(beside).length >= 3;
  });
  assert.deepEqual(listing, [], "these files list the examples with their classes again; read examples.json instead");

  const rows = (file) => [...read(file).matchAll(/^\| `(\w+)(?:\.toml)?` \| \[?`(\w+)`/gm)].map((match) => [match[1], match[2]]);
  const expected = examples.map(({ name, className }) => [name, className]);
  assert.deepEqual(rows("README.md"), expected, "README.md's tables of the examples");
  assert.deepEqual(rows("fla_equivalents/README.md"), expected, "fla_equivalents/README.md's table of the stage files");
});
