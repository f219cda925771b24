// One Chromium per worker slot, kept for the whole run (Playwright's globalSetup; the teardown it
// returns closes them). Playwright ends a worker after every failed test, and a tested archive has
// failures by the dozen: a new worker used to launch its own browser, open the harness page and
// start Ruffle again, 2.3 s a failure. Here the slot's browser and its harness page outlive the
// worker; the next worker of that slot (the same parallelIndex) connects to them over CDP (0.1 s)
// and plays on. The browsers listen for DevTools on a loopback port of their own for the run.
//
// The runner's process launches them, so the context options hold for every page of the run: the
// viewport, and the time zone of Ruffle's test build (Nepal's, see page/driver.js).
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { chromium } from "@playwright/test";

const PORT_FILE_WAIT_MS = 10_000;
const CONNECT_TIMEOUT_MS = 10_000;

async function devToolsPort(profileDir) {
  // Chromium writes the port it took for --remote-debugging-port=0 into the profile.
  const file = path.join(profileDir, "DevToolsActivePort");
  const deadline = Date.now() + PORT_FILE_WAIT_MS;
  for (;;) {
    const port = fs.existsSync(file) ? Number(fs.readFileSync(file, "utf8").split("\n")[0]) : 0;
    if (port > 0) return port;
    if (Date.now() > deadline) throw new Error(`swf-test: Chromium gave no DevTools port in ${PORT_FILE_WAIT_MS / 1000} s`);
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
}

async function launchSlot(launchOptions, viewport, deviceScaleFactor) {
  const profileDir = fs.mkdtempSync(path.join(os.tmpdir(), "ch14-swf-test-"));
  try {
    const context = await chromium.launchPersistentContext(profileDir, {
      ...launchOptions,
      // Chromium binds the DevTools port to 127.0.0.1.
      args: [...(launchOptions.args ?? []), "--remote-debugging-port=0"],
      viewport, deviceScaleFactor, timezoneId: "Asia/Kathmandu",
    });
    return { context, profileDir, port: await devToolsPort(profileDir) };
  } catch (error) {
    fs.rmSync(profileDir, { recursive: true, force: true });
    throw error;
  }
}

async function closeSlots(slots) {
  for (const { context, profileDir } of slots) {
    await context.close().catch(() => {});
    fs.rmSync(profileDir, { recursive: true, force: true });
  }
}

export default async function launchBrowserPool(config) {
  const { launchOptions = {}, viewport, deviceScaleFactor } = config.projects[0].use;
  const settled = await Promise.allSettled(Array.from({ length: config.workers }, () => launchSlot(launchOptions, viewport, deviceScaleFactor)));
  const launched = settled.filter((s) => s.status === "fulfilled").map((s) => s.value);
  const failed = settled.find((s) => s.status === "rejected");
  if (failed) {
    await closeSlots(launched);
    // One line, as every other failure of the runner: no stack of this file.
    const error = new Error(`swf-test: Chromium did not start: ${String(failed.reason?.message ?? failed.reason).split("\n")[0]}`);
    error.stack = error.message;
    throw error;
  }
  process.env.SWFTEST_BROWSERS = JSON.stringify(launched.map((slot) => slot.port));
  return () => closeSlots(launched);
}

// The browser of a worker's slot, connected from the worker (its one context: the persistent one).
// Playwright's connection waits for every page to answer, and a worker Playwright ended inside a
// movie that hung leaves a page that never does: when the connection does not come, the slot's
// pages are closed through the DevTools HTTP endpoint (which needs no answer from them).
export async function connectToSlot(parallelIndex, { timeoutMs = CONNECT_TIMEOUT_MS } = {}) {
  const ports = JSON.parse(process.env.SWFTEST_BROWSERS || "[]");
  const port = ports[parallelIndex];
  if (!port) throw new Error(`swf-test: no browser for worker slot ${parallelIndex} (swftest/playwright.config.js's globalSetup launches them)`);
  const endpoint = `http://127.0.0.1:${port}`;
  const connect = async () => (await chromium.connectOverCDP(endpoint, { timeout: timeoutMs })).contexts()[0];
  try {
    return await connect();
  } catch {
    const targets = await (await fetch(`${endpoint}/json/list`)).json();
    for (const { id, type } of targets) if (type === "page") await fetch(`${endpoint}/json/close/${id}`);
    return await connect();
  }
}
