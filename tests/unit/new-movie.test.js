// The New movie's stages (web/new-movie.js): the blank document with one example's instances,
// each built by the real fla2swf (skipped, saying why, when it is not built).
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import { join } from "node:path";
import { NEW_MOVIE, STAGE_CHOICES, stageFileOf } from "../../web/new-movie.js";
import { findExample } from "../../web/examples.js";
import { findTools } from "../../server/cargo-tools.js";

const root = new URL("../..", import.meta.url).pathname;
const stageText = (name) => readFileSync(join(root, "fla_equivalents", `${name}.toml`), "utf8");
let tools = null;
let missing = false;
try { tools = await findTools(root); } catch (error) { missing = `fla2swf is not built (${error.message})`; }

test("each stage choice names an example, and puts exactly that example's instances on the blank document", () => {
  const blank = stageText(NEW_MOVIE.name);
  assert.equal(stageFileOf(blank, null), blank);
  for (const choice of STAGE_CHOICES.filter((each) => each.from)) {
    assert.ok(findExample(choice.from), `${choice.id}: no example ${choice.from}`);
    const text = stageFileOf(blank, stageText(choice.from));
    assert.ok(text.startsWith(blank), choice.id);
    const names = (source) => [...source.matchAll(/^name = "(\w+)"/gm)].map((match) => match[1]);
    const instances = (source) => names(source.slice(source.indexOf("[[instance]]")));
    assert.deepEqual(instances(text), instances(stageText(choice.from)), choice.id);
    assert.ok(!/\[\[symbol\]\][^[]*\[\[instance\]\][^[]*\[\[symbol\]\]/.test(text), `${choice.id}: a symbol after the instances`);
  }
});

test("each stage the form offers builds with fla2swf", { skip: missing }, () => {
  const dir = mkdtempSync(join(os.tmpdir(), "ch14-new-movie-test-"));
  try {
    for (const choice of STAGE_CHOICES) {
      const file = join(dir, `${choice.id}.toml`);
      writeFileSync(file, stageFileOf(stageText(NEW_MOVIE.name), choice.from ? stageText(choice.from) : null));
      execFileSync(tools.fla2swf, [file, "-o", join(dir, `${choice.id}.swf`)], { stdio: "pipe" });
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
