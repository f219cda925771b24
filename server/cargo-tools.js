// Where cargo put the project's tools: `cargo metadata` names the target directory, so the server
// finds as2c and fla2swf wherever the build did (CARGO_TARGET_DIR, a .cargo/config, or ./target).

import { execFile } from "node:child_process";
import { access, constants } from "node:fs/promises";
import path from "node:path";

export const TOOL_NAMES = ["as2c", "fla2swf"];

function cargoMetadata(repoRoot) {
  return new Promise((resolve, reject) => {
    execFile("cargo", ["metadata", "--format-version", "1", "--no-deps", "--offline"],
      { cwd: repoRoot, maxBuffer: 16 * 1024 * 1024, timeout: 60_000 },
      (error, stdout, stderr) => {
        if (error) {
          const why = error.code === "ENOENT" ? "cargo is not installed" : (stderr.trim().split("\n").pop() || error.message);
          reject(new Error(`cargo metadata failed: ${why}`));
          return;
        }
        try {
          resolve(JSON.parse(stdout));
        } catch {
          reject(new Error("cargo metadata printed something that is not JSON"));
        }
      });
  });
}

export async function cargoTargetDir(repoRoot) {
  const { target_directory: dir } = await cargoMetadata(repoRoot);
  if (typeof dir !== "string" || !dir) throw new Error("cargo metadata names no target_directory");
  return dir;
}

// → { as2c, fla2swf }: absolute paths of the release binaries, each checked to be executable.
export async function findTools(repoRoot) {
  const release = path.join(await cargoTargetDir(repoRoot), "release");
  const tools = Object.fromEntries(TOOL_NAMES.map((name) => [name, path.join(release, name)]));
  const missing = [];
  for (const file of Object.values(tools)) {
    try { await access(file, constants.X_OK); } catch { missing.push(file); }
  }
  if (missing.length) throw new Error(`not built: ${missing.join(", ")} (./ch14 build builds them)`);
  return tools;
}
