// Browser tests: Ruffle plays the chapter's SWFs in Chromium, checked frame by
// frame against model/ik-model.js. See tests/README.md.
//
// Options: SWF_DIR (default "swf") is the directory whose SWFs are tested,
// e.g. SWF_DIR=/tmp/mtasc-build npx playwright test; PW_PORT (default 47331) is
// the test server's port, for two suites running side by side; WORKERS (default
// 2, one per core) is how many browsers run tests at once, WORKERS=1 one test
// at a time on a loaded machine.
//
// Projects: "chromium" runs every spec but devices.spec.js in a desktop window; "phone" (Pixel 7)
// and "tablet" (iPad Mini) run devices.spec.js alone, with the device's screen, touch, pixel ratio
// and user agent. Both in Chromium: it is the only browser here, and the iPad's own browser type
// in Playwright's list is WebKit.
import fs from "node:fs";
import path from "node:path";
import { defineConfig, devices } from "@playwright/test";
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

// A device of Playwright's list, emulated in Chromium.
function inChromium(name) {
  const { defaultBrowserType, ...device } = devices[name];
  return { ...device, browserName: "chromium" };
}
const DEVICE_SPEC = /devices\.spec\.js$/;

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
  projects: [
    { name: "chromium", use: { browserName: "chromium" }, testIgnore: DEVICE_SPEC },
    // The device projects retry once and keep a trace of a first failure: in a clean clone's first
    // `./ch14 test` the phone's tap on Test Movie (after the finger drag) was twice not delivered,
    // and passed in every later run; the cause is not found yet (tests/README.md).
    { name: "phone", use: { ...inChromium("Pixel 7"), trace: "retain-on-first-failure" }, testMatch: DEVICE_SPEC, retries: 1 },
    // The tablet at one device pixel a CSS pixel, not its 2: Chromium draws the movies here without a
    // GPU, and the side-by-side page's two players at 1100 x 800 device pixels each did not start
    // within the page's 20 s on a loaded machine (at 1, in 15 s). The phone keeps its 2.625.
    { name: "tablet", use: { ...inChromium("iPad Mini"), deviceScaleFactor: 1, trace: "retain-on-first-failure" }, testMatch: DEVICE_SPEC, retries: 1 },
  ],
  webServer: {
    command: `node server/server.js --port ${PORT} --swf-dir ${JSON.stringify(swfDir)}`,
    url: `http://127.0.0.1:${PORT}/web/test-harness.html`,
    reuseExistingServer: false,
    stdout: "ignore",
    stderr: "pipe",
  },
});
