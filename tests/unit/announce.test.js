// The announcer of web/app/announce.js: a polite live region written at most once every interval,
// the last of a burst, nothing when there is nothing new.
import { test } from "node:test";
import assert from "node:assert/strict";
import { createAnnouncer } from "../../web/app/announce.js";

test("a burst is announced once now and once, its last text, when the interval has passed", (t) => {
  t.mock.timers.enable({ apis: ["setTimeout", "Date"] });
  const region = { textContent: "" };
  const writes = [];
  const observed = { set textContent(text) { writes.push(text); region.textContent = text; }, get textContent() { return region.textContent; } };
  const announcer = createAnnouncer(observed, { intervalMs: 2000 });
  announcer.say("one");
  for (const text of ["two", "three", "four"]) { t.mock.timers.tick(100); announcer.say(text); }
  assert.deepEqual(writes, ["one"]);
  t.mock.timers.tick(1699);
  assert.deepEqual(writes, ["one"]);
  t.mock.timers.tick(1);
  assert.deepEqual(writes, ["one", "four"]);
  t.mock.timers.tick(10000);
  assert.deepEqual(writes, ["one", "four"], "nothing new, nothing said");
});

test("a text given as a function is asked for when it is written; clear() drops what waits", (t) => {
  t.mock.timers.enable({ apis: ["setTimeout", "Date"] });
  const region = { textContent: "" };
  const announcer = createAnnouncer(region, { intervalMs: 2000 });
  let asked = 0;
  announcer.say(() => { asked++; return "first"; });
  assert.equal(region.textContent, "first");
  announcer.say(() => { asked++; return "second"; });
  announcer.clear();
  t.mock.timers.tick(5000);
  assert.equal(region.textContent, "");
  assert.equal(asked, 1);
});
