// Builds the Ruffle-format test folders the project runs through ./ch14 swf-test, into build/swf-test/:
//
//   conformance/<name>.swf<V>/   each program of tests/conformance at SWF version V = 6, 7, 8:
//       test.swf   as2c -header 100:100:24 -version V -cp tests/conformance/<name>
//                       [-main Main.as] [-timeline N:tests/conformance/<name>/frameN.as ...]
//       test.toml  the program's own
//       output.txt its output.swf<V>.txt when the player prints otherwise at V, else its output.txt
//     A program with refused.swf<V>.txt must be refused at V: as2c exits 1 printing exactly that
//     file and writes no SWF; no folder is made for it.
//   fixtures/<name>/             the runner's own tests (tests/swf-test/fixtures/<name>/), each
//       its files as they are, test.swf built from Main.as (on the stage fla2swf makes of its
//       stage.toml, if it has one, else -header 100:100:24), child.swf from Child.as, and the
//       expected images of EXPECTED_IMAGES.
//
// node tests/swf-test/build.js   (AS2C and FLA2SWF name the tools; else cargo's target directory)
// Prints one line per problem and exits 1; nothing is left half-built (each folder is made aside
// and then moved into place).
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { PNG } from "pngjs";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
const CONFORMANCE = path.join(ROOT, "tests/conformance");
const FIXTURES = path.join(ROOT, "tests/swf-test/fixtures");
export const OUT = path.join(ROOT, "build/swf-test");
const VERSIONS = [6, 7, 8];
const HEADER = "100:100:24";
const SOURCES = new Set(["Main.as", "Child.as", "stage.toml"]);

// The pictures the image fixtures expect, drawn from what Main.as draws (a 40 x 40 square at
// (30, 30) on a white 100 x 100 stage), each in a red a little or far from the movie's #FF0000.
const EXPECTED_IMAGES = {
  image_inside_tolerance: { name: "output", size: 100, square: [30, 70], rgb: [0xfa, 0, 0] },
  image_outside_tolerance: { name: "output", size: 100, square: [30, 70], rgb: [0xc8, 0, 0] },
};

function cargoTool(name, variable) {
  if (process.env[variable]) return process.env[variable];
  const metadata = spawnSync("cargo", ["metadata", "--format-version", "1", "--no-deps"], { cwd: ROOT, encoding: "utf8" });
  const targetDir = metadata.status === 0 ? JSON.parse(metadata.stdout).target_directory : path.join(ROOT, "target");
  return path.join(targetDir, "release", name);
}

const AS2C = cargoTool("as2c", "AS2C");
const FLA2SWF = cargoTool("fla2swf", "FLA2SWF");

function run(tool, args) {
  const result = spawnSync(tool, args, { cwd: ROOT, encoding: "utf8", timeout: 60_000 });
  return { status: result.status, stderr: (result.stderr ?? "") + (result.error ? result.error.message : "") };
}

class BuildProblem extends Error {}

function compile(classDir, mainClass, out, { version = 8, stage = null } = {}) {
  const args = stage ? ["-swf", stage] : ["-header", HEADER];
  args.push("-main", "-version", String(version), "-cp", classDir, "-out", out, mainClass);
  const result = run(AS2C, args);
  if (result.status !== 0) throw new BuildProblem(`as2c could not build ${path.relative(ROOT, path.join(classDir, mainClass))}:\n${result.stderr.trim()}`);
}

function drawExpected({ size, square: [from, to], rgb }) {
  const png = new PNG({ width: size, height: size });
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const inside = x >= from && x < to && y >= from && y < to;
      const at = 4 * (y * size + x);
      png.data.set(inside ? [...rgb, 255] : [255, 255, 255, 255], at);
    }
  }
  return PNG.sync.write(png);
}

// A folder made in <dir>.part, then put in place of <dir>.
function makeFolder(dir, fill) {
  const part = `${dir}.part`;
  fs.rmSync(part, { recursive: true, force: true });
  fs.mkdirSync(part, { recursive: true });
  try {
    fill(part);
  } catch (error) {
    fs.rmSync(part, { recursive: true, force: true });
    throw error;
  }
  fs.rmSync(dir, { recursive: true, force: true });
  fs.renameSync(part, dir);
}

function splitLines(text) {
  const unix = text.replace(/\r\n/g, "\n");
  return unix.endsWith("\n") ? unix.slice(0, -1).split("\n") : unix.split("\n");
}

// What a program compiles: Main.as with -main; frameN.as (frame code) with -timeline N:frameN.as.
function sourceArgs(source) {
  const args = fs.existsSync(path.join(source, "Main.as")) ? ["-main", "Main.as"] : [];
  for (const file of fs.readdirSync(source).sort()) {
    const frame = /^frame([1-9][0-9]*)\.as$/.exec(file);
    if (frame) args.push("-timeline", `${frame[1]}:${path.join(source, file)}`);
  }
  return args;
}

function compileProgram(source, out, version) {
  const result = run(AS2C, ["-header", HEADER, "-version", String(version), "-cp", source, "-out", out, ...sourceArgs(source)]);
  return result;
}

function buildConformance(name, out) {
  const source = path.join(CONFORMANCE, name);
  for (const version of VERSIONS) {
    const refused = path.join(source, `refused.swf${version}.txt`);
    if (fs.existsSync(refused)) {
      const swf = path.join(out, `${name}.swf${version}.refused.swf`);
      const result = compileProgram(source, swf, version);
      const wanted = splitLines(fs.readFileSync(refused, "utf8"));
      if (result.status !== 1 || JSON.stringify(splitLines(result.stderr)) !== JSON.stringify(wanted) || fs.existsSync(swf)) {
        fs.rmSync(swf, { force: true });
        throw new BuildProblem(`tests/conformance/${name} at -version ${version}: as2c must exit 1 printing refused.swf${version}.txt and write no SWF; ` +
          `it exited ${result.status} printing:\n${result.stderr.trim()}`);
      }
      continue;
    }
    makeFolder(path.join(out, `${name}.swf${version}`), (dir) => {
      const result = compileProgram(source, path.join(dir, "test.swf"), version);
      if (result.status !== 0) throw new BuildProblem(`as2c could not build tests/conformance/${name} at -version ${version}:\n${result.stderr.trim()}`);
      fs.copyFileSync(path.join(source, "test.toml"), path.join(dir, "test.toml"));
      const own = path.join(source, `output.swf${version}.txt`);
      fs.copyFileSync(fs.existsSync(own) ? own : path.join(source, "output.txt"), path.join(dir, "output.txt"));
    });
  }
}

function buildFixture(name, out) {
  const source = path.join(FIXTURES, name);
  makeFolder(path.join(out, name), (dir) => {
    for (const file of fs.readdirSync(source)) if (!SOURCES.has(file)) fs.copyFileSync(path.join(source, file), path.join(dir, file));
    let stage = null;
    if (fs.existsSync(path.join(source, "stage.toml"))) {
      stage = path.join(dir, "stage.swf.part");
      const result = run(FLA2SWF, [path.join(source, "stage.toml"), "-o", stage]);
      if (result.status !== 0) throw new BuildProblem(`fla2swf could not build tests/swf-test/fixtures/${name}/stage.toml:\n${result.stderr.trim()}`);
    }
    if (fs.existsSync(path.join(source, "Main.as"))) compile(source, "Main.as", path.join(dir, "test.swf"), { stage });
    if (fs.existsSync(path.join(source, "Child.as"))) compile(source, "Child.as", path.join(dir, "child.swf"));
    if (stage) fs.rmSync(stage);
    const image = EXPECTED_IMAGES[name];
    if (image) fs.writeFileSync(path.join(dir, `${image.name}.expected.png`), drawExpected(image));
  });
}

const folders = (dir) => fs.readdirSync(dir, { withFileTypes: true }).filter((d) => d.isDirectory()).map((d) => d.name).sort();

export function build() {
  for (const tool of [AS2C, FLA2SWF]) {
    if (!fs.existsSync(tool)) throw new BuildProblem(`${tool} is not built (cargo build --release --locked -p as2c -p fla2swf)`);
  }
  const conformance = path.join(OUT, "conformance");
  const fixtures = path.join(OUT, "fixtures");
  fs.rmSync(OUT, { recursive: true, force: true });
  fs.mkdirSync(conformance, { recursive: true });
  fs.mkdirSync(fixtures, { recursive: true });
  for (const name of folders(CONFORMANCE)) {
    if (["Main.as", "frame1.as"].some((f) => fs.existsSync(path.join(CONFORMANCE, name, f)))) buildConformance(name, conformance);
  }
  for (const name of folders(FIXTURES)) buildFixture(name, fixtures);
  return { conformance, fixtures };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  try {
    const { conformance, fixtures } = build();
    console.log(`Built ${folders(conformance).length} conformance folders into ${path.relative(ROOT, conformance)}/ and ${folders(fixtures).length} runner fixtures into ${path.relative(ROOT, fixtures)}/`);
  } catch (error) {
    if (!(error instanceof BuildProblem)) throw error;
    console.error(error.message);
    process.exit(1);
  }
}
