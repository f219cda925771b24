// Browser tests: Ruffle plays the chapter's SWFs in Chromium, checked frame by
// frame against model/ik-model.js. See tests/README.md.
//
// Options: SWF_DIR (default "swf") is the directory whose SWFs are tested,
// e.g. SWF_DIR=/tmp/mtasc-build npx playwright test; PW_PORT (default 47331) is
// the test server's port, for two suites running side by side; WORKERS (default
// 2, one per core) is how many browsers run tests at once, WORKERS=1 one test
// at a time on a loaded machine.
import fs from "node:fs";
import path from "node:path";
import { defineConfig } from "@playwright/test";
import { wholeNumber } from "./server/command-line.js";

const SYSTEM_CHROMIUM = "/usr/bin/chromium";

// A whole number from the environment within bounds, or one line saying what is wrong (exit 2).
function wholeNumberFrom(name, fallback, min, max) {
  const text = process.env[name];
  if (text === undefined || text === "") return fallback;
  const value = wholeNumber(text);
  if (value >= min && value <= max) return value;
  console.error(`playwright.config.js: ${name} must be a whole number from ${min} to ${max}, not ${JSON.stringify(text)}`);
  process.exit(2);
}

const PORT = wholeNumberFrom("PW_PORT", 47331, 1024, 65535);
const WORKERS = wholeNumberFrom("WORKERS", 2, 1, 16);
const swfDir = path.resolve(process.env.SWF_DIR || "swf");

// Flags Chromium needs to run as root here without reaching for the network.
const CHROMIUM_ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

const launchOptions = { args: CHROMIUM_ARGS };
if (fs.existsSync(SYSTEM_CHROMIUM)) launchOptions.executablePath = SYSTEM_CHROMIUM;

export default defineConfig({
  testDir: "tests/browser",
  // Each worker has its own browser; they share the one static server. Every test opens its own
  // page and steps its own movie, so any test may run beside any other.
  workers: WORKERS,
  fullyParallel: true,
  timeout: 120_000,
  reporter: "list",
  snapshotPathTemplate: "{testDir}/__screenshots__/{arg}{ext}",
  expect: {
    toHaveScreenshot: { maxDiffPixelRatio: 0.01, animations: "allow" },
  },
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 700, height: 560 },
    deviceScaleFactor: 1,
    launchOptions,
  },
  projects: [{ name: "chromium", use: { browserName: "chromium" } }],
  webServer: {
    command: `node server/server.js --port ${PORT} --swf-dir ${JSON.stringify(swfDir)}`,
    url: `http://127.0.0.1:${PORT}/web/test-harness.html`,
    reuseExistingServer: false,
    stdout: "ignore",
    stderr: "pipe",
  },
});
