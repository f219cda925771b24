// Copy link's fragment (web/app/share.js): an edit goes in compressed and comes out the same; a
// link past the limit is refused when made, and a fragment that is not ours, damaged, too large or
// inflating past Test Movie's limit is one line that loads nothing.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { MAX_LINK_CHARS, ShareError, editFromFragment, fragmentOf } from "../../web/app/share.js";

const root = new URL("../..", import.meta.url).pathname;
const VIEWS = ["frame", "class"];

test("an edit, a class of the chapter or any text, comes back from its fragment as it went in", async () => {
  for (const text of [readFileSync(join(root, "as2", "Ch14_08.as"), "utf8"), "", "trace(\"ü → ✓\");\r\n\t"]) {
    const fragment = await fragmentOf("class", text);
    assert.match(fragment, /^#edit\/class\/[A-Za-z0-9_-]*$/);
    assert.deepEqual(await editFromFragment(fragment, VIEWS), { view: "class", text });
  }
  const ch14_08 = await fragmentOf("frame", readFileSync(join(root, "as2", "Ch14_08.as"), "utf8"));
  assert.ok(ch14_08.length < MAX_LINK_CHARS / 3, `the largest book class makes ${ch14_08.length} characters`);
});

test("an edit whose link would pass the limit is refused, saying how long it would be", async () => {
  let text = "";
  for (let i = 0; text.length < 40_000; i++) text += `trace("${(i * 2654435761 % 4294967296).toString(36)}");\n`;
  await assert.rejects(fragmentOf("frame", text), (error) => error instanceof ShareError &&
    /^this edit makes a link of \d+ characters, and a link carries at most 8000: use Download \.as to keep it instead$/.test(error.message));
});

test("a fragment that is none of ours, names no view, is damaged or too large loads nothing, in one line", async () => {
  assert.equal(await editFromFragment("", VIEWS), null);
  assert.equal(await editFromFragment("#", VIEWS), null);
  const said = async (hash) => (await editFromFragment(hash, VIEWS)).error;
  assert.equal(await said("#top"), "This link's #… is not an edit of this page: nothing was loaded.");
  assert.equal(await said("#edit/movie/AAAA"), "This link's #… names no view of this page (it has frame, class): nothing was loaded.");
  assert.equal(await said("#edit/frame/a+b"), "This link's #… names no view of this page (it has frame, class): nothing was loaded.");
  assert.equal(await said("#edit/frame/AAAA"), "This link's #… is damaged (its edit does not decompress): nothing was loaded.");
  assert.equal(await said(`#edit/frame/${"A".repeat(MAX_LINK_CHARS)}`),
    `This link's #… is ${MAX_LINK_CHARS + 12} characters long, more than the 8000 a link may carry: nothing was loaded.`);
  // Bytes that are not UTF-8 inside: damaged too.
  const bytes = new Uint8Array(await new Response(new Blob([new Uint8Array([0xff, 0xfe])]).stream().pipeThrough(new CompressionStream("deflate-raw"))).arrayBuffer());
  const bad = `#edit/frame/${Buffer.from(bytes).toString("base64url")}`;
  assert.equal(await said(bad), "This link's #… is damaged (its edit is not UTF-8 text): nothing was loaded.");
});

test("a small fragment inflating past 256 KiB is refused before it is all read", async () => {
  const bomb = await fragmentOf("frame", " ".repeat(300 * 1024));
  assert.ok(bomb.length < 2000);
  assert.equal((await editFromFragment(bomb, VIEWS)).error, "This link's #… is too large (its text is longer than 256 KiB): nothing was loaded.");
});
