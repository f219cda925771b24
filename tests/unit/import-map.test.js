// The editor's modules are written without a bundler: example.html's import map names a file in
// node_modules for every bare module name they import, directly or through each other (the local
// server bundles the page's modules by this same map; a plain static server serves them as they
// are). This checks the map against the installed packages, so an `npm update` that adds or moves
// a module fails here rather than as a blank editor.
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { EDITOR_PACKAGES, PAGE_PACKAGES } from "../../server/vendor.js";
import { isPublicPath } from "../../server/server.js";

const ROOT = new URL("../..", import.meta.url).pathname;
const html = readFileSync(join(ROOT, "web", "example.html"), "utf8");
const mapText = /<script type="importmap">([\s\S]*?)<\/script>/.exec(html)?.[1];
const importMap = JSON.parse(mapText ?? "{}").imports ?? {};

const IMPORT = /(?:^|[;\s])(?:import|export)\s*(?:[\w*{}\s,$]+from\s*)?["']([^"']+)["']/g;

function specifiersOf(file) {
  const source = readFileSync(file, "utf8");
  return [...source.matchAll(IMPORT)].map((match) => match[1]);
}

// The package's own entry for `import`, from its package.json.
function entryOf(name) {
  const manifest = JSON.parse(readFileSync(join(ROOT, "node_modules", name, "package.json"), "utf8"));
  let entry = manifest.exports?.["."] ?? manifest.exports;
  if (typeof entry === "object" && entry !== null) entry = entry.import ?? entry.default;
  if (typeof entry === "object" && entry !== null) entry = entry.default;
  entry ??= manifest.module ?? manifest.main;
  return `/node_modules/${name}/${entry.replace(/^\.\//, "")}`;
}

test("example.html has an import map", () => {
  assert.ok(mapText, "no <script type=\"importmap\"> in web/example.html");
});

test("new.html, the other page with the editor, has the same import map", () => {
  const other = /<script type="importmap">([\s\S]*?)<\/script>/.exec(readFileSync(join(ROOT, "web", "new.html"), "utf8"))?.[1];
  assert.deepEqual(JSON.parse(other ?? "{}").imports, importMap);
});

test("every bare module name the editor reaches is mapped to the package's own entry file", () => {
  const seen = new Set();
  const pending = ["web/app/editor.js", "web/app/as2-language.js", "web/app/code-panel.js"].map((file) => join(ROOT, file));
  const bare = new Set();
  while (pending.length) {
    const file = pending.pop();
    if (seen.has(file)) continue;
    seen.add(file);
    for (const specifier of specifiersOf(file)) {
      let target;
      if (specifier.startsWith(".")) target = join(file, "..", specifier);
      else if (specifier.startsWith("/")) target = join(ROOT, specifier);
      else {
        bare.add(specifier);
        assert.ok(importMap[specifier], `${file.slice(ROOT.length)} imports "${specifier}", which the import map does not name`);
        target = join(ROOT, importMap[specifier]);
      }
      assert.ok(existsSync(target), `${file.slice(ROOT.length)} imports ${specifier}: ${target.slice(ROOT.length)} does not exist`);
      pending.push(target);
    }
  }
  for (const name of bare) assert.equal(importMap[name], entryOf(name), `the import map's file for ${name}`);
  assert.deepEqual([...bare].sort(), Object.keys(importMap).sort(), "names in the import map that nothing imports, or the other way round");
});

test("the server serves every mapped file, and every editor package is a dependency", () => {
  const manifest = JSON.parse(readFileSync(join(ROOT, "package.json"), "utf8"));
  assert.deepEqual(Object.keys(importMap).sort(), [...EDITOR_PACKAGES].sort());
  for (const [name, file] of Object.entries(importMap)) {
    assert.ok(isPublicPath(file), `${file} is not served`);
    assert.ok(PAGE_PACKAGES.includes(name));
  }
  const direct = ["@codemirror/commands", "@codemirror/language", "@codemirror/lint", "@codemirror/merge", "@codemirror/state", "@codemirror/view"];
  for (const name of direct) assert.ok(manifest.dependencies?.[name], `package.json does not depend on ${name}`);
});
