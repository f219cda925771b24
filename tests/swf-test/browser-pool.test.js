// swftest/browser-pool.js: a slot's browser outlives the worker that used it, and a page a worker
// left hanging (a movie stuck in a loop when Playwright ended the worker) does not hold up the next
// worker's connection: the slot's pages are closed and the connection comes.
import assert from "node:assert/strict";
import { test } from "node:test";
import launchBrowserPool, { connectToSlot } from "../../swftest/browser-pool.js";
import suite from "../../playwright.config.js";

const skip = process.env.CH14_INSIDE_ANT_TEST ? "the clone's own ant test, where the browser parts are stood in for" : false;

test("a slot's page outlives its connection, and a hung one is closed for the next", { skip }, async () => {
  const teardown = await launchBrowserPool({ workers: 1, projects: [{ use: { launchOptions: suite.use.launchOptions, viewport: { width: 200, height: 100 } } }] });
  try {
    const first = await connectToSlot(0);
    const page = await first.newPage();
    await page.goto("data:text/html,<title>left</title>");
    const kept = (await connectToSlot(0)).pages().find((p) => p.url() === page.url());
    assert.ok(kept, "the next connection finds the page the first left");
    assert.equal(await kept.title(), "left");

    await page.evaluate(() => { setTimeout(() => { for (;;); }, 10); });
    await new Promise((resolve) => setTimeout(resolve, 200));
    const started = Date.now();
    const after = await connectToSlot(0, { timeoutMs: 2000 });
    assert.ok(Date.now() - started < 10_000, `connected after ${Date.now() - started} ms`);
    assert.deepEqual(after.pages().map((p) => p.url()), [], "the hung page is gone");
    const fresh = await after.newPage();
    assert.equal(await fresh.evaluate(() => 1 + 1), 2);
  } finally {
    await teardown();
  }
});
