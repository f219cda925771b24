// The local server, now that it runs a compiler: who it answers, what it serves, and how Test Movie
// compiles (time limit, two at once, a fresh folder removed afterwards, nothing written into the
// repository). Requests go to a server started here on a free loopback port.
//
// The limits are tested with stand-in compilers written below (one that never ends, one that logs
// when it runs); what the real as2c answers is tested with the real tools, found in cargo's target
// directory, and skipped, saying why, when they are not built (./ch14 test builds them first).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import { createHash } from "node:crypto";
import { chmodSync, existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from "node:fs";
import http from "node:http";
import os from "node:os";
import { join } from "node:path";
import { startServer } from "../../server/server.js";
import { cargoTargetDir, findTools } from "../../server/cargo-tools.js";
import { createBundler } from "../../server/bundle.js";

const ROOT = new URL("../..", import.meta.url).pathname;
const BOOK_CH14_07 = readFileSync(join(ROOT, "as2", "Ch14_07.as"), "utf8");
const scratch = mkdtempSync(join(os.tmpdir(), "ch14-server-test-"));
const tempRoot = join(scratch, "tmp");
execFileSync("mkdir", ["-p", tempRoot]);

let realTools = null;
let realToolsMissing = "";
try {
  realTools = await findTools(ROOT);
} catch (error) {
  realToolsMissing = `the real tools are not built (${error.message})`;
}

// A stand-in tool: a shell script (starts in a millisecond, where node would take a good part of a second).
function fakeTool(name, body) {
  const file = join(scratch, name);
  writeFileSync(file, `#!/bin/sh\n${body}\n`);
  chmodSync(file, 0o755);
  return file;
}

// Writes a stage where -o says, and nothing else.
const noopStage = fakeTool("fla2swf-ok", `while [ "$#" -gt 0 ]; do [ "$1" = "-o" ] && printf 'FWS stage' > "$2"; shift; done`);
// Logs its start and end (in ns), then writes a SWF where -out says.
const logFile = join(scratch, "runs.log");
const slowCompiler = fakeTool("as2c-slow", `
echo "start $(date +%s%N)" >> "${logFile}"
sleep 0.4
while [ "$#" -gt 0 ]; do [ "$1" = "-out" ] && printf 'FWS fake' > "$2"; shift; done
echo "end $(date +%s%N)" >> "${logFile}"`);
// Never ends on its own; writes its pid so the test can see it was killed.
const pidFile = join(scratch, "hung.pid");
const hungCompiler = fakeTool("as2c-hung", `echo $$ > "${pidFile}"\nexec sleep 600`);

// The repository as the tests found it: the listing and contents of as2/ and swf/, and git's view.
function repositoryState() {
  const hash = createHash("sha256");
  for (const dir of ["as2", "swf", "fla_equivalents"]) {
    for (const name of readdirSync(join(ROOT, dir)).sort()) {
      hash.update(`${dir}/${name}\0`);
      hash.update(readFileSync(join(ROOT, dir, name)));
    }
  }
  let git = "";
  try { git = execFileSync("git", ["status", "--porcelain", "--untracked-files=all"], { cwd: ROOT, encoding: "utf8" }); } catch { /* not a clone */ }
  return { files: hash.digest("hex"), git };
}

const servers = [];
let repoBefore;
before(() => { repoBefore = repositoryState(); });
after(async () => {
  await Promise.all(servers.map((server) => server.close()));
  rmSync(scratch, { recursive: true, force: true });
});

async function serve(compile = {}) {
  const server = await startServer({ port: 0, compile: { tempRoot, ...compile } });
  servers.push(server);
  return server;
}

// One request with full control of its headers (fetch will not set Host). → { status, headers, text, json }
function request(server, { method = "GET", path = "/", headers = {}, body } = {}) {
  return new Promise((resolve, reject) => {
    const all = { Host: `127.0.0.1:${server.port}`, ...headers };
    // Host: null sends no Host header at all.
    const setHost = all.Host !== null;
    if (!setHost) delete all.Host;
    if (body !== undefined && all["Transfer-Encoding"] === undefined) all["Content-Length"] = Buffer.byteLength(body);
    const req = http.request({ host: "127.0.0.1", port: server.port, method, path, headers: all, setHost }, (res) => {
      const chunks = [];
      res.on("data", (chunk) => chunks.push(chunk));
      res.on("end", () => {
        const text = Buffer.concat(chunks).toString("utf8");
        let json = null;
        try { json = JSON.parse(text); } catch { /* not JSON */ }
        resolve({ status: res.statusCode, headers: res.headers, text, json });
      });
    });
    req.on("error", reject);
    if (body !== undefined) req.write(body);
    req.end();
  });
}

function testMovie(server, name, source, headers = {}) {
  return request(server, { method: "POST", path: `/test-movie/${name}`, body: source,
    headers: { Origin: `http://127.0.0.1:${server.port}`, "Content-Type": "text/plain; charset=utf-8", ...headers } });
}

function leftInTemp() {
  return readdirSync(tempRoot);
}

// ---------- who is answered ----------

test("only a loopback Host with the server's port is answered; any other Host gets 403", async () => {
  const server = await serve();
  for (const host of [`127.0.0.1:${server.port}`, `localhost:${server.port}`, `[::1]:${server.port}`, `LOCALHOST:${server.port}`]) {
    const res = await request(server, { path: "/web/example.html", headers: { Host: host } });
    assert.equal(res.status, 200, `Host ${host}: expected 200, got ${res.status}`);
  }
  for (const host of ["evil.example:" + server.port, "127.0.0.1", `127.0.0.1:${server.port + 1}`, `127.0.0.2:${server.port}`,
    `localhost.evil.example:${server.port}`, null]) {
    // No Host at all is refused by node's HTTP parser itself (400), before the server sees it.
    const expected = host === null ? 400 : 403;
    const res = await request(server, { path: "/web/example.html", headers: { Host: host } });
    assert.equal(res.status, expected, `Host ${JSON.stringify(host)}: expected ${expected}, got ${res.status}`);
    if (host !== null) assert.match(res.text, /answers only http:\/\/127\.0\.0\.1/);
    const compile = await testMovie(server, "ch14_07", BOOK_CH14_07, { Host: host, Origin: `http://${host}` });
    assert.equal(compile.status, expected, `Test Movie with Host ${JSON.stringify(host)}: expected ${expected}, got ${compile.status}`);
  }
});

test("the server refuses to listen anywhere but on loopback", async () => {
  await assert.rejects(startServer({ port: 0, host: "0.0.0.0" }), /loopback address only/);
});

test("a root that is not this project, a SWF folder that is not there or a port taken: one line, before serving", async () => {
  await assert.rejects(startServer({ port: 0, root: scratch }),
    { message: `the root ${scratch} has no web/index.html: it is not a checkout of this project` });
  const missing = join(scratch, "no-such-swf");
  await assert.rejects(startServer({ port: 0, swfDir: missing }), { message: `the SWF folder ${missing} is not a directory` });
  const file = join(ROOT, "README.md");
  await assert.rejects(startServer({ port: 0, swfDir: file }), { message: `the SWF folder ${file} is not a directory` });
  const taken = await serve();
  await assert.rejects(startServer({ port: taken.port }), /^Error: cannot listen on port \d+: listen EADDRINUSE/);
  // The command line says the same, in one line, and exits non-zero.
  const cli = spawnSync(process.execPath, [join(ROOT, "server", "server.js"), "--port", "0", "--swf-dir", missing], { encoding: "utf8", timeout: 10_000 });
  assert.equal(cli.status, 1);
  assert.equal(cli.stderr, `server/server.js: the SWF folder ${missing} is not a directory\n`);
});

test("Test Movie answers only the page's own Origin", async () => {
  const server = await serve({ tools: { fla2swf: noopStage, as2c: slowCompiler } });
  for (const origin of ["http://evil.example", `http://localhost:${server.port}`, `https://127.0.0.1:${server.port}`, "null", undefined]) {
    const headers = { Origin: origin };
    if (origin === undefined) delete headers.Origin;
    const res = await request(server, { method: "POST", path: "/test-movie/ch14_07", body: BOOK_CH14_07, headers });
    assert.equal(res.status, 403, `Origin ${origin}: expected 403, got ${res.status}`);
    assert.match(res.json.error, /only the page's own origin/);
  }
});

// ---------- what is served ----------

test("the pages' files are served; dotfiles, the server's own code and the rest of the repository are not", async () => {
  const server = await serve();
  for (const path of ["/web/example.html", "/web/app/example-page.js", "/web/lib/movie.js", "/web/examples.js", "/examples.json", "/web/style.css",
    "/swf/ch14_07.swf", "/as2/Ch14_07.as", "/node_modules/@ruffle-rs/ruffle/ruffle.js",
    "/node_modules/@codemirror/view/dist/index.js", "/node_modules/highlight.js/es/languages/actionscript.js"]) {
    const res = await request(server, { path });
    assert.equal(res.status, 200, `${path}: expected 200, got ${res.status}`);
  }
  for (const path of ["/.git/config", "/.git/HEAD", "/.gitignore", "/as2/.hidden.as", "/web/app/../../.git/config",
    "/web/%2e%2e/.git/config", "/web/app/%2E%2E/%2E%2E/package.json", "/server/server.js", "/server/compile.js", "/server/vendor.js", "/web/server.js",
    "/package.json", "/build.xml", "/Cargo.toml", "/compiler/src/lib.rs", "/fla_equivalents/ch14_07.toml",
    "/node_modules/sirv/build.js", "/node_modules/.package-lock.json", "/target/release/as2c", "/etc/passwd"]) {
    const res = await request(server, { path });
    assert.equal(res.status, 404, `${path}: expected 404, got ${res.status}`);
    assert.doesNotMatch(res.text, /\[core\]|repositoryformatversion/, `${path} leaked git's config`);
    assert.match(res.text, /The teach-along pages start at \/web\/index\.html\./, `${path}: the 404 names the front page`);
  }
});

test("the front page answers at /, /index.html and the pages' folder, /web and /web/", async () => {
  const server = await serve();
  for (const path of ["/", "/index.html", "/web", "/web/", "/web/?name=ch14_07"]) {
    const res = await request(server, { path });
    assert.equal(res.status, 302, `${path}: expected 302, got ${res.status}`);
    assert.equal(res.headers.location, "/web/index.html", `${path}: redirected to ${res.headers.location}`);
  }
});

test("the npm packages are revalidated by ETag (304 when unchanged); the project's own files are never cached", async () => {
  const server = await serve();
  const packaged = "/node_modules/@ruffle-rs/ruffle/ruffle.js";
  const first = await request(server, { path: packaged });
  assert.equal(first.status, 200);
  assert.equal(first.headers["cache-control"], "no-cache", `${packaged}: Cache-Control`);
  assert.match(first.headers.etag ?? "", /^W\/"\d+-\d+"$/, `${packaged}: ETag`);
  const again = await request(server, { path: packaged, headers: { "If-None-Match": first.headers.etag } });
  assert.equal(again.status, 304, `${packaged} with its own ETag: expected 304, got ${again.status}`);
  assert.equal(again.text, "");
  const stale = await request(server, { path: packaged, headers: { "If-None-Match": 'W/"1-1"' } });
  assert.equal(stale.status, 200, `${packaged} with another ETag: expected 200, got ${stale.status}`);
  for (const path of ["/swf/ch14_07.swf", "/web/example.html", "/as2/Ch14_07.as"]) {
    const res = await request(server, { path });
    assert.equal(res.headers["cache-control"], "no-store", `${path}: Cache-Control`);
    assert.equal(res.headers.etag, undefined, `${path}: ETag`);
  }
});

test("only GET and HEAD are served (405 otherwise)", async () => {
  const server = await serve();
  const head = await request(server, { method: "HEAD", path: "/swf/ch14_07.swf" });
  assert.equal(head.status, 200);
  for (const method of ["POST", "PUT", "DELETE", "PATCH", "OPTIONS"]) {
    const res = await request(server, { method, path: "/web/example.html", body: method === "OPTIONS" ? undefined : "x" });
    assert.equal(res.status, 405, `${method}: expected 405, got ${res.status}`);
    assert.equal(res.headers.allow, "GET, HEAD");
  }
  const getCompile = await request(server, { path: "/test-movie/ch14_07" });
  assert.equal(getCompile.status, 405);
  assert.equal((await request(server, { path: "/test-movie" })).json.testMovie, true);
});

// ---------- the pages' entry modules, bundled ----------

// import and export ... from with a string: what a module asks the browser to load.
const STATIC_IMPORT = /^\s*(?:import|export)\s[^;]*?\bfrom\s*["']|^\s*import\s*["']/m;

test("a page's entry module is served as one module that loads nothing more, revalidated by its ETag", async () => {
  const server = await serve();
  const entry = "/web/app/example-page.js";
  const first = await request(server, { path: entry });
  assert.equal(first.status, 200);
  assert.equal(first.headers["content-type"], "text/javascript");
  assert.equal(first.headers["cache-control"], "no-cache", `${entry}: Cache-Control`);
  assert.doesNotMatch(first.text, STATIC_IMPORT, `${entry} still imports a module`);
  // What it imports is in it: one of its own modules, one of the editor's and the manual clock.
  for (const part of ["web/app/dom.js", "node_modules/@codemirror/state/dist/index.js", "web/lib/clock.js"]) {
    assert.ok(first.text.includes(`// ${part}\n`), `${entry} has no ${part}`);
  }
  const again = await request(server, { path: entry, headers: { "If-None-Match": first.headers.etag } });
  assert.equal(again.status, 304, `${entry} with its own ETag: expected 304, got ${again.status}`);
  // Its source map names the files as written, by URLs from the entry's own, each served.
  assert.match(first.text, /\n\/\/# sourceMappingURL=example-page\.js\.map\n$/);
  const map = await request(server, { path: `${entry}.map` });
  assert.equal(map.status, 200);
  assert.ok(map.json.sources.includes("dom.js") && map.json.sources.includes("../lib/clock.js"), `sources: ${map.json.sources}`);
  for (const source of map.json.sources) {
    const url = new URL(source, `http://127.0.0.1${entry}`).pathname;
    assert.equal((await request(server, { path: url })).status, 200, `${source} (${url}) is not served`);
  }
  assert.equal((await request(server, { path: "/web/app/dom.js.map" })).status, 404);
  // Any other module is served as it stands.
  const module = await request(server, { path: "/web/app/dom.js" });
  assert.equal(module.text, readFileSync(join(ROOT, "web", "app", "dom.js"), "utf8"));
});

test("an entry module is built again once one of its files changes; one that does not build is served as it stands", async () => {
  const root = mkdtempSync(join(scratch, "bundle-root-"));
  const write = (file, text) => {
    execFileSync("mkdir", ["-p", join(root, file, "..")]);
    writeFileSync(join(root, file), text);
  };
  write("web/example.html", '<script type="importmap">{"imports": {"greeting": "/web/lib/greeting.js"}}</script>');
  write("web/app/example-page.js", 'import { word } from "./word.js";\nimport { greet } from "greeting";\ngreet(word);\n');
  write("web/app/word.js", 'export const word = "segment";\n');
  write("web/lib/greeting.js", "export const greet = (name) => console.log(name);\n");
  const bundle = createBundler(root);
  const first = await bundle("/web/app/example-page.js");
  assert.match(first.body, /"segment"/);
  assert.doesNotMatch(first.body, STATIC_IMPORT);
  assert.deepEqual(await bundle("/web/app/example-page.js"), first, "built again with nothing changed");

  write("web/app/word.js", 'export const word = "another segment";\n');
  const edited = await bundle("/web/app/example-page.js");
  assert.match(edited.body, /"another segment"/, "an edit of an imported file is not in the next answer");
  assert.notEqual(edited.etag, first.etag);

  // A name the page's import map does not have fails in the browser, so it is left to the browser.
  write("web/example.html", "<p>no import map</p>");
  assert.equal(await bundle("/web/app/example-page.js"), null);
  write("web/example.html", '<script type="importmap">{"imports": {"greeting": "/web/lib/greeting.js"}}</script>');
  write("web/app/word.js", "export const word = ;\n");
  assert.equal(await bundle("/web/app/example-page.js"), null, "a module with a syntax error was bundled");
  assert.equal(await bundle("/web/app/word.js"), null, "a module that is no page's entry was bundled");
});

// ---------- what a compile request may be ----------

test("a body over 256 KiB gets 413, whether its length is declared or streamed", async () => {
  const server = await serve({ tools: { fla2swf: noopStage, as2c: slowCompiler } });
  const big = BOOK_CH14_07 + " ".repeat(256 * 1024);
  const declared = await testMovie(server, "ch14_07", big);
  assert.equal(declared.status, 413);
  assert.match(declared.json.error, /256 KiB/);
  const streamed = await testMovie(server, "ch14_07", big, { "Transfer-Encoding": "chunked" });
  assert.equal(streamed.status, 413);
  // Exactly 256 KiB is still taken.
  const limit = await testMovie(server, "ch14_07", "/".repeat(256 * 1024));
  assert.equal(limit.status, 200, `256 KiB exactly: ${limit.text}`);
});

test("a request naming a path or file is refused; the server picks every name", async () => {
  const server = await serve({ tools: { fla2swf: noopStage, as2c: slowCompiler } });
  for (const path of ["/test-movie/..%2F..%2Fetc%2Fpasswd", "/test-movie/as2/Ch14_07.as", "/test-movie/Ch14_07.as",
    "/test-movie/ch14_07?out=/tmp/x.swf", "/test-movie/ch14_07?cp=/etc", "/test-movie/ch14_07/../../x", "/test-movie/%2Ftmp%2Fx"]) {
    const res = await testMovie(server, path.slice("/test-movie/".length), BOOK_CH14_07);
    assert.ok([400, 404, 405].includes(res.status), `${path}: expected 400, 404 or 405, got ${res.status} ${res.text}`);
  }
  const unknown = await testMovie(server, "ch14_99", BOOK_CH14_07);
  assert.equal(unknown.status, 404);
  assert.match(unknown.json.error, /no example named "ch14_99"/);
  assert.deepEqual(leftInTemp(), []);
});

test("Frame 1 and the New movie are asked for by name too; a view or stage nobody has is 404", async () => {
  const server = await serve({ tools: { fla2swf: noopStage, as2c: slowCompiler } });
  for (const name of ["ch14_07/frame", "new-movie/empty", "new-movie/arm-and-ball"]) {
    const res = await testMovie(server, name, "trace(1);");
    assert.equal(res.status, 200, `${name}: ${res.text}`);
  }
  for (const [name, error] of [["ch14_07/class", /ch14_07 has its class .* and its Frame 1 .*, no "class"/],
    ["new-movie/stage9", /no New movie stage named "stage9"/], ["new-movie", /no New movie stage named ""/],
    ["ch14_07/frame/x", /never a file or a path/]]) {
    const res = await testMovie(server, name, "trace(1);");
    assert.ok([400, 404].includes(res.status), `${name}: got ${res.status}`);
    assert.match(res.json.error, error);
  }
  assert.deepEqual(leftInTemp(), []);
});

test("each stage is built once, and again only when its stage file changes", async () => {
  const stageLog = join(scratch, "stages.log");
  const countingStage = fakeTool("fla2swf-counting", `echo "$1" >> "${stageLog}"
while [ "$#" -gt 0 ]; do [ "$1" = "-o" ] && printf 'FWS stage' > "$2"; shift; done`);
  const server = await serve({ tools: { fla2swf: countingStage, as2c: slowCompiler } });
  await Promise.all([testMovie(server, "ch14_07", BOOK_CH14_07), testMovie(server, "ch14_07/frame", "trace(1);")]);
  await testMovie(server, "ch14_07", BOOK_CH14_07);
  await testMovie(server, "new-movie/empty", "trace(1);");
  await testMovie(server, "new-movie/two-reaching", "trace(1);");
  assert.deepEqual(readFileSync(stageLog, "utf8").trim().split("\n"), ["ch14_07.toml", "new_movie.toml", "new_movie.toml"]);
  assert.deepEqual(leftInTemp(), []);
});

// ---------- the limits of compiling ----------

test("a compile that runs too long is killed, the reader told, its folder removed", async () => {
  const server = await serve({ timeoutMs: 1500, tools: { fla2swf: noopStage, as2c: hungCompiler } });
  const started = Date.now();
  const res = await testMovie(server, "ch14_07", BOOK_CH14_07);
  const took = Date.now() - started;
  assert.equal(res.status, 504);
  assert.equal(res.json.error, "as2c took longer than 1.5 s and was stopped");
  assert.ok(took < 5000, `answered after ${took} ms`);
  const pid = Number(readFileSync(pidFile, "utf8"));
  assert.throws(() => process.kill(pid, 0), { code: "ESRCH" }, `the hung compiler (pid ${pid}) is still running`);
  assert.deepEqual(leftInTemp(), []);
});

test("many at once: two compile, four wait their turn, the rest get 503", async () => {
  rmSync(logFile, { force: true });
  const server = await serve({ running: 2, waiting: 4, tools: { fla2swf: noopStage, as2c: slowCompiler } });
  const answers = await Promise.all(Array.from({ length: 9 }, () => testMovie(server, "ch14_07", BOOK_CH14_07)));
  const statuses = answers.map((res) => res.status).sort();
  assert.deepEqual(statuses, [200, 200, 200, 200, 200, 200, 503, 503, 503]);
  for (const busy of answers.filter((res) => res.status === 503)) assert.match(busy.json.error, /busy/);
  // The compilers' own log: never more than two running.
  let running = 0;
  let most = 0;
  const events = readFileSync(logFile, "utf8").trim().split("\n").map((line) => line.split(" "))
    .sort((a, b) => Number(a[1]) - Number(b[1]) || (a[0] === "end" ? -1 : 1));
  for (const [kind] of events) {
    running += kind === "start" ? 1 : -1;
    most = Math.max(most, running);
  }
  assert.equal(events.length, 12, "six compiles, each logging start and end");
  assert.equal(most, 2);
  assert.deepEqual(leftInTemp(), []);
});

// ---------- the real compiler ----------

test("the tools are looked for where cargo puts them: CARGO_TARGET_DIR is honoured", async (t) => {
  const saved = process.env.CARGO_TARGET_DIR;
  const elsewhere = join(scratch, "elsewhere-target");
  process.env.CARGO_TARGET_DIR = elsewhere;
  try {
    try {
      assert.equal(await cargoTargetDir(ROOT), elsewhere);
    } catch (error) {
      if (/cargo is not installed/.test(error.message)) { t.skip(error.message); return; }
      throw error;
    }
    await assert.rejects(findTools(ROOT), (error) => error.message.includes(join(elsewhere, "release", "as2c")) && /not built/.test(error.message));
  } finally {
    if (saved === undefined) delete process.env.CARGO_TARGET_DIR; else process.env.CARGO_TARGET_DIR = saved;
  }
});

test("the book's Ch14_07 compiles to a SWF byte-identical to swf/ch14_07.swf", { skip: realToolsMissing || false }, async () => {
  const server = await serve();
  const res = await testMovie(server, "ch14_07", BOOK_CH14_07);
  assert.equal(res.status, 200, res.text);
  const swf = Buffer.from(res.json.swf, "base64");
  assert.equal(res.json.size, swf.length);
  assert.ok(swf.equals(readFileSync(join(ROOT, "swf", "ch14_07.swf"))), "the SWF differs from swf/ch14_07.swf");
  // Every use of the loop's i after its loop (line 28: i = , i>=, i--; line 30: two) is warned.
  const outside = "Warning Local variable i used outside of the block declaring it";
  assert.deepEqual(res.json.messages,
    ["28: characters 12-13", "28: characters 30-31", "28: characters 35-36", "30: characters 34-35", "30: characters 52-53"]
      .map((where) => `Ch14_07.as:${where} : ${outside}`));
  assert.ok(res.json.compileMs > 0);
  assert.deepEqual(leftInTemp(), []);
});

test("a broken class answers ok: false with as2c's message as MTASC prints it, and no SWF", { skip: realToolsMissing || false }, async () => {
  const server = await serve();
  const broken = BOOK_CH14_07.replace("var segLength:Number = 60;", "var segLength:Number = 60 +;");
  assert.notEqual(broken, BOOK_CH14_07);
  const res = await testMovie(server, "ch14_07", broken);
  assert.equal(res.status, 200);
  assert.equal(res.json.ok, false);
  assert.deepEqual(res.json.messages, ["Ch14_07.as:18: characters 31-32 : parse error Unexpected ;"]);
  assert.equal(res.json.swf, undefined);
  assert.deepEqual(leftInTemp(), []);
});

test("four real compiles at once all succeed, each the same bytes", { skip: realToolsMissing || false }, async () => {
  const server = await serve();
  const answers = await Promise.all(Array.from({ length: 4 }, () => testMovie(server, "ch14_07", BOOK_CH14_07)));
  const swfs = answers.map((res) => { assert.equal(res.status, 200, res.text); return res.json.swf; });
  assert.equal(new Set(swfs).size, 1);
  assert.deepEqual(leftInTemp(), []);
});

test("nothing in the repository changed, and no temporary folder is left", () => {
  assert.deepEqual(leftInTemp(), []);
  const now = repositoryState();
  assert.equal(now.files, repoBefore.files, "as2/, swf/ or fla_equivalents/ changed");
  assert.equal(now.git, repoBefore.git, "git status changed");
  assert.ok(!existsSync(join(ROOT, "build", "test-movie")), "something was written under build/");
  assert.ok(statSync(tempRoot).isDirectory());
});
