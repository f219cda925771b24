// Finds the tests under the folders given: every folder holding a test.toml is a test (each of its
// [subtests] one), named by its path under the folder given, as Ruffle's runner names them; the
// SWFs that no test.toml stands beside are listed apart (--record makes test folders of them).
import fs from "node:fs";
import path from "node:path";
import { readTestToml } from "./test-toml.js";

const SKIPPED_DIRS = new Set(["node_modules", ".git"]);

function walk(dir, found, inTest = false) {
  let entries;
  try {
    entries = fs.readdirSync(dir, { withFileTypes: true });
  } catch {
    return;
  }
  const names = new Set(entries.map((e) => e.name));
  const isTest = names.has("test.toml");
  if (isTest) found.tests.push(dir);
  // A SWF in a test's folder or below it is one the test loads, not one to test.
  else if (!inTest) for (const e of entries) if (e.isFile() && /\.swf$/i.test(e.name)) found.bareSwfs.push(path.join(dir, e.name));
  for (const e of entries.sort((a, b) => (a.name < b.name ? -1 : 1))) {
    if (e.isDirectory() && !SKIPPED_DIRS.has(e.name) && !e.name.startsWith(".")) walk(path.join(dir, e.name), found, inTest || isTest);
  }
}

// [{title, dir, subtest, options, problem}], in a stable order, and the bare SWFs.
export function discover(roots) {
  const tests = [];
  const bareSwfs = [];
  for (const root of roots) {
    const found = { tests: [], bareSwfs: [] };
    walk(path.resolve(root), found);
    bareSwfs.push(...found.bareSwfs);
    const label = path.basename(path.resolve(root));
    for (const dir of found.tests) {
      const rel = path.relative(path.resolve(root), dir).split(path.sep).join("/");
      const name = rel ? `${label}/${rel}` : label;
      let read;
      try {
        read = readTestToml(fs.readFileSync(path.join(dir, "test.toml"), "utf8"));
      } catch (error) {
        tests.push({ title: name, dir, subtest: null, options: null, problem: `test.toml: ${error.message}` });
        continue;
      }
      for (const { subtest, options } of read) {
        tests.push({ title: subtest ? `${name}/${subtest}` : name, dir, subtest, options, problem: null });
      }
    }
  }
  return { tests, bareSwfs };
}
