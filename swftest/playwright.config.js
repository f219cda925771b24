// The SWF regression runner's Playwright settings: the browser suite's (../playwright.config.js:
// Chromium, the test server on PW_PORT, WORKERS), with its own tests and a summary line. Run by
// swftest/cli.js, which passes what to test in SWFTEST_SETTINGS.
import { defineConfig } from "@playwright/test";
import { fileURLToPath } from "node:url";
import suite from "../playwright.config.js";

const ROOT = fileURLToPath(new URL("..", import.meta.url));

const settings = JSON.parse(process.env.SWFTEST_SETTINGS || "{}");

export default defineConfig({
  ...suite,
  testDir: ".",
  testMatch: "swf-test.spec.js",
  // The worker slots' browsers, kept across the workers Playwright starts after failed tests.
  globalSetup: "./browser-pool.js",
  // The test's own deadline (--timeout) is kept by the spec; this bounds a page that stops answering.
  timeout: ((settings.timeoutS ?? 60) + 60) * 1000,
  reporter: [[settings.reporter ?? "list"], ["./summary-reporter.js"]],
  // Chromium at the suite's settings, without the suite's emulated devices.
  projects: [{ name: "chromium", use: { browserName: "chromium" } }],
  webServer: { ...suite.webServer, cwd: ROOT },
  outputDir: settings.outputDir ?? "../build/swf-test-results",
});
