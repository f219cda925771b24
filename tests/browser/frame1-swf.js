// The examples' Frame 1 movies, for the frame checks through Frame 1: each example's listing as the
// book prints it (web/frame-code.js, from its class), compiled as Test Movie compiles a Frame 1
// (server/compile.js: as2c -main IkTimeline.as -timeline onto the example's stage SWF) in this
// worker, once each. The movies differ from the class builds; the positions must not.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { createCompiler } from "../../server/compile.js";
import { findTools } from "../../server/cargo-tools.js";
import { findExample } from "../../web/examples.js";
import { frameCodeOf } from "../../web/frame-code.js";

const ROOT = join(fileURLToPath(new URL(".", import.meta.url)), "..", "..");
let compile = null;
const built = new Map(); // name → Promise of { swf } or { skip }

async function build(name) {
  let tools;
  try {
    tools = await findTools(ROOT);
  } catch (error) {
    return { skip: `Frame 1 cannot be compiled here: ${error.message}` };
  }
  compile ??= createCompiler({ tools, repoRoot: ROOT });
  const example = findExample(name);
  const file = `${example.className}.as`;
  const { text } = frameCodeOf(readFileSync(join(ROOT, "as2", file), "utf8"), file);
  const result = await compile({ kind: "frame", example, source: text });
  if (result.status === "compiled") return { swf: result.swf };
  const said = result.messages?.join("\n") ?? result.error;
  if (/it has no -timeline/.test(said)) {
    return { skip: `as2c has no -timeline yet, so frame code cannot be compiled: ${said}` };
  }
  throw new Error(`${name}'s Frame 1 did not compile (${result.status}):\n${said}`);
}

// → { swf: Buffer } or { skip: "why not" }
export function frame1Swf(name) {
  if (!built.has(name)) built.set(name, build(name));
  return built.get(name);
}

// A blob: URL of the movie in the page, for the harness to open like any SWF.
export function blobUrlIn(page, swf) {
  return page.evaluate((base64) => URL.createObjectURL(new Blob([Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))],
    { type: "application/x-shockwave-flash" })), swf.toString("base64"));
}
