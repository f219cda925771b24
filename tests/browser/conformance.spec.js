// The compiler's conformance suite, played in Ruffle: for each
// tests/conformance/<name>/ (Main.as + expected.txt), compile with
//   target/release/as2c -header 100:100:24 -main -version 8 \
//     -cp tests/conformance/<name> -out <tmp>/<name>.swf Main.as
// play it, and compare its trace() lines with expected.txt, line for line.
// Skipped, saying why, when as2c isn't built (the full build builds it first).
import { test, expect } from "@playwright/test";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { collectConsoleErrors, expectNoConsoleErrors, openMovie, stepTime, traces } from "./helpers.js";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
const AS2C = path.join(ROOT, "target/release/as2c");
const SUITE = path.join(ROOT, "tests/conformance");
const FRAME_MS = 1000 / 24;
// Most cases trace on frame 1; some wait for onEnterFrame or intervals.
const MAX_FRAMES = 48;
const QUIET_FRAMES = 6;

function listCases() {
  if (!fs.existsSync(SUITE)) return [];
  return fs
    .readdirSync(SUITE, { withFileTypes: true })
    .filter((d) => d.isDirectory() && fs.existsSync(path.join(SUITE, d.name, "Main.as")))
    .map((d) => d.name)
    .sort();
}

function expectedLines(name) {
  const text = fs.readFileSync(path.join(SUITE, name, "expected.txt"), "utf8").replace(/\r\n/g, "\n");
  return text.endsWith("\n") ? text.slice(0, -1).split("\n") : text.split("\n");
}

function compile(name, outDir) {
  const out = path.join(outDir, `${name}.swf`);
  const args = ["-header", "100:100:24", "-main", "-version", "8", "-cp", path.join("tests/conformance", name), "-out", out, "Main.as"];
  try {
    execFileSync(AS2C, args, { cwd: ROOT, stdio: ["ignore", "pipe", "pipe"], timeout: 60_000 });
  } catch (error) {
    const stderr = error.stderr?.toString() || error.message;
    throw new Error(`as2c failed on tests/conformance/${name}/Main.as:\n${stderr}`);
  }
  return out;
}

// Plays frames until the traces stop coming (or MAX_FRAMES).
async function collectTraces(page, wanted) {
  let quiet = 0;
  let count = 0;
  for (let frame = 0; frame < MAX_FRAMES && quiet < QUIET_FRAMES; frame++) {
    await stepTime(page, FRAME_MS + 1e-6);
    const now = (await traces(page)).length;
    quiet = now === count && now >= wanted ? quiet + 1 : 0;
    count = now;
  }
  return traces(page);
}

const cases = listCases();
const haveCompiler = fs.existsSync(AS2C);

test.describe("conformance suite in Ruffle", () => {
  let outDir;
  test.beforeAll(() => {
    outDir = fs.mkdtempSync(path.join(os.tmpdir(), "as2c-conformance-"));
  });
  test.afterAll(() => fs.rmSync(outDir, { recursive: true, force: true }));

  if (cases.length === 0) {
    test("tests/conformance", () => test.skip(true, "tests/conformance/ has no cases yet"));
  }
  for (const name of cases) {
    test(name, async ({ page }) => {
      test.skip(!haveCompiler, `target/release/as2c is not built (cargo build --release -p as2c)`);
      const swf = compile(name, outDir);
      const body = fs.readFileSync(swf);
      await page.route(`**/conformance/${name}.swf`, (route) =>
        route.fulfill({ status: 200, contentType: "application/x-shockwave-flash", body }),
      );
      const errors = collectConsoleErrors(page);
      await openMovie(page, `/conformance/${name}.swf`, { probe: false, width: 100, height: 100 });
      const wanted = expectedLines(name);
      const got = await collectTraces(page, wanted.length);
      expect(got, `trace output of tests/conformance/${name}/Main.as`).toEqual(wanted);
      expectNoConsoleErrors(errors);
    });
  }
});
