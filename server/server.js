// The local server of the teach-along pages and the browser tests: the pages' files, and Test Movie.
//
// API (kept stable; the pages and the test suite depend on it):
//
//   import { startServer } from "./server/server.js";
//   const { url, close } = await startServer({ port, root, swfDir, host, compile });
//     port    TCP port; 0 (the default) picks a free one.
//     root    the repository served at "/"; default: this one.
//     swfDir  optional directory served at "/swf/" instead of <root>/swf
//             (lets a page or test play another build's SWFs unchanged).
//     host    "127.0.0.1" (the default) or another loopback address; nothing else is accepted.
//     compile optional settings of Test Movie: { timeoutMs, running, waiting, tempRoot, tools },
//             tools = { as2c, fla2swf } (default: found in cargo's target directory).
//     url     "http://127.0.0.1:<port>/" (always ends with "/").
//     close() resolves once the server has stopped.
//
// Command line:
//   node server/server.js [--port N] [--root DIR] [--swf-dir DIR]
// prints "Serving <root> at <url>" and stops cleanly on SIGINT or SIGTERM.
//
// What it answers, and to whom:
// - Only requests whose Host is a loopback name with this server's port (127.0.0.1, localhost,
//   [::1]); others get 403, so a page elsewhere cannot reach it by rebinding its DNS name.
// - GET and HEAD of what the pages need (PUBLIC below); no dotfiles; 405 for other methods.
//   "/", "/index.html", "/web" and "/web/" redirect to the index, /web/index.html; a 404 names it.
// - GET /test-movie: {"testMovie": true}, so a page knows it can compile (a plain static server of
//   the same files answers 404 there).
// - POST /test-movie/<example name> with the class's text as the body, /test-movie/<example>/frame
//   with its Frame 1 (frame code, compiled onto the example's stage), /test-movie/new-movie/<stage>
//   with the New movie's frame code (onto the blank document with one of web/new-movie.js's stages):
//   compiled by server/compile.js; only from the page's own Origin (403), at most 256 KiB (413).
//   The request names an example or a stage, never a file or a path: the server chooses every
//   path. The answer is JSON:
//     200 {ok: true, swf: <base64>, size, compileMs, messages: [warning lines]}
//     200 {ok: false, messages: [as2c's lines, as MTASC prints them], compileMs}   (the request was
//         served; the class did not compile)
//     4xx/5xx {ok: false, error: "what is wrong"}   (504: the compiler ran too long and was killed;
//                                                   503: two compiles running and the queue full)
//
// The project's own files are served uncached (sirv dev mode) because SWFs are rebuilt while a page
// is open. The npm packages change only with npm ci: they carry an ETag and are revalidated on every
// load (no-cache), so a browser keeps Ruffle's 14 MB wasm and asks only whether it changed. ".wasm"
// gets application/wasm so Ruffle can stream-compile it. A page's entry module (web/app/*-page.js)
// comes as one module with all it imports inlined, built again when one of its files has changed
// and revalidated by an ETag of its text (server/bundle.js); a plain static server serves the
// same modules one by one.

import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import { fileURLToPath } from "node:url";
import sirv from "sirv";
import { findExample } from "../web/examples.js";
import { NEW_MOVIE, findStageChoice, stageFileOf } from "../web/new-movie.js";
import { PAGE_PACKAGES } from "./vendor.js";
import { findTools } from "./cargo-tools.js";
import { readCommandLine, wholeNumber } from "./command-line.js";
import { createBundler, servesBundle } from "./bundle.js";
import { BusyError, DEFAULT_TIMEOUT_MS, createCompileQueue, createCompiler } from "./compile.js";

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const LOOPBACK_HOSTS = ["127.0.0.1", "localhost", "[::1]"];
const LOOPBACK_ADDRESSES = ["127.0.0.1", "::1", "localhost"];
export const MAX_SOURCE_BYTES = 256 * 1024;
const TEST_MOVIE = "/test-movie";
const FRONT_PAGE_ALIASES = ["/", "/index.html", "/web", "/web/"];

// What the pages load: their own files, the catalogue of the examples, the movies, the example
// sources, and the npm packages. The server's own code is in server/, outside them.
const PUBLIC = [
  /^\/examples\.json$/,
  /^\/web\/[\w-]+\.(html|css|js)$/,
  /^\/web\/(app|lib)\/[\w-]+\.js$/,
  /^\/swf\/[\w-]+\.swf$/,
  /^\/as2\/[\w-]+\.as$/,
];
const PUBLIC_PACKAGES = PAGE_PACKAGES.map((name) => `/node_modules/${name}/`);

export function isPublicPath(pathname) {
  const segments = pathname.split("/").slice(1);
  // No dotfile or dot-directory anywhere (.git, .env, ..), no empty segment, no backslash.
  if (segments.some((segment) => segment === "" || segment.startsWith(".") || /[\\\0]/.test(segment))) return false;
  return PUBLIC.some((pattern) => pattern.test(pathname)) || PUBLIC_PACKAGES.some((prefix) => pathname.startsWith(prefix));
}

function answer(res, status, body, headers = {}) {
  const json = typeof body !== "string";
  res.writeHead(status, {
    "Content-Type": json ? "application/json; charset=utf-8" : "text/plain; charset=utf-8",
    "Cache-Control": "no-store",
    ...headers,
  });
  res.end(json ? JSON.stringify(body) : `${body}\n`);
}

const refuse = (res, status, error, headers) => answer(res, status, { ok: false, error }, headers);

// The Host header must name this very server by a loopback name.
function hostAllowed(host, port) {
  if (typeof host !== "string") return false;
  return LOOPBACK_HOSTS.some((name) => host.toLowerCase() === `${name}:${port}`);
}

// The body, up to limit bytes; null when it is longer (the rest is not read).
function readBody(req, limit) {
  return new Promise((resolve, reject) => {
    const chunks = [];
    let size = 0;
    req.on("data", (chunk) => {
      size += chunk.length;
      if (size > limit) {
        resolve(null);
        req.pause();
        return;
      }
      chunks.push(chunk);
    });
    req.on("end", () => resolve(Buffer.concat(chunks)));
    req.on("error", reject);
  });
}

const REQUEST_FORMS = "a Test Movie request names an example (POST /test-movie/ch14_07, its Frame 1: /test-movie/ch14_07/frame) " +
  "or a New movie stage (/test-movie/new-movie/empty), never a file or a path";

// What a request's path asks for: { kind, example, stage? } or { status, error }.
function jobOf(rest, search) {
  const parts = rest.split("/");
  if (search || parts.length > 2 || !parts.every((part) => /^[\w-]+$/.test(part))) return { status: 400, error: REQUEST_FORMS };
  const [name, view] = parts;
  if (name === "new-movie") {
    const stage = view === undefined ? null : findStageChoice(view);
    if (!stage) return { status: 404, error: `no New movie stage named ${JSON.stringify(view ?? "")}` };
    return { kind: "frame", example: { name: NEW_MOVIE.name }, stage };
  }
  const example = findExample(name);
  if (!example) return { status: 404, error: `no example named ${JSON.stringify(name)}` };
  if (view !== undefined && view !== "frame") return { status: 404, error: `${name} has its class (/test-movie/${name}) and its Frame 1 (/test-movie/${name}/frame), no ${JSON.stringify(view)}` };
  return { kind: view === "frame" ? "frame" : "class", example };
}

// The New movie's stage file for a stage choice (web/new-movie.js).
async function stageTextOf(root, stage) {
  const read = (name) => fs.promises.readFile(path.join(root, "fla_equivalents", `${name}.toml`), "utf8");
  return stageFileOf(await read(NEW_MOVIE.name), stage.from ? await read(stage.from) : null);
}

function createTestMovie({ root, timeoutMs = DEFAULT_TIMEOUT_MS, running = 2, waiting = 4, tempRoot, tools }) {
  const queue = createCompileQueue({ running, waiting });
  let compiler = null;
  let toolsFound = null;
  const locateTools = () => {
    toolsFound ??= tools ? Promise.resolve(tools) : findTools(root);
    // A failure (tools not built yet) is not remembered: the reader may build them and retry.
    toolsFound.catch(() => { toolsFound = null; });
    return toolsFound;
  };

  return async function handle(req, res, pathname, search) {
    if (pathname === TEST_MOVIE && (req.method === "GET" || req.method === "HEAD")) {
      answer(res, 200, { testMovie: true, maxSourceBytes: MAX_SOURCE_BYTES, timeoutMs });
      return;
    }
    if (req.method !== "POST") {
      refuse(res, 405, `${req.method} is not allowed here: Test Movie is POST ${TEST_MOVIE}/<example>`, { Allow: "POST" });
      return;
    }
    // Same origin only: another page open in the browser must not run the compiler.
    const origin = req.headers.origin;
    if (origin !== `http://${req.headers.host}`) {
      refuse(res, 403, `Test Movie answers only the page's own origin (http://${req.headers.host}), not ${origin ?? "a request without Origin"}`);
      return;
    }
    const job = jobOf(pathname.slice(TEST_MOVIE.length + 1), search);
    if (job.error) {
      refuse(res, job.status, job.error);
      return;
    }
    const declared = Number(req.headers["content-length"]);
    if (declared > MAX_SOURCE_BYTES) {
      refuse(res, 413, `the class is ${declared} bytes; Test Movie takes at most ${MAX_SOURCE_BYTES} (256 KiB)`, { Connection: "close" });
      return;
    }
    const body = await readBody(req, MAX_SOURCE_BYTES);
    if (body === null) {
      refuse(res, 413, `the class is longer than ${MAX_SOURCE_BYTES} bytes (256 KiB), the most Test Movie takes`, { Connection: "close" });
      return;
    }
    let source;
    try {
      source = new TextDecoder("utf-8", { fatal: true }).decode(body);
    } catch {
      refuse(res, 400, "the class is not UTF-8 text");
      return;
    }
    let toolPaths;
    try {
      toolPaths = await locateTools();
    } catch (error) {
      refuse(res, 503, `Test Movie cannot compile: ${error.message}`);
      return;
    }
    compiler ??= createCompiler({ tools: toolPaths, repoRoot: root, timeoutMs, tempRoot });
    let result;
    try {
      result = await queue.schedule(async () =>
        compiler({ ...job, source, stageText: job.stage ? await stageTextOf(root, job.stage) : undefined }));
    } catch (error) {
      if (error instanceof BusyError) refuse(res, 503, `the compiler is busy (${error.message}); try again`, { "Retry-After": "1" });
      else refuse(res, 500, `Test Movie failed: ${error.message}`);
      return;
    }
    if (result.status === "compiled") {
      answer(res, 200, { ok: true, swf: result.swf.toString("base64"), size: result.swf.length,
        compileMs: result.compileMs, messages: result.messages });
    } else if (result.status === "rejected") {
      answer(res, 200, { ok: false, messages: result.messages, compileMs: result.compileMs });
    } else {
      refuse(res, result.status === "timeout" ? 504 : 500, result.error);
    }
  };
}

function makeHandler({ root, swfDir, port, compile }) {
  const serveRoot = sirv(root, { dev: true, etag: false, dotfiles: false });
  const servePackages = sirv(root, { dev: true, etag: true, dotfiles: false });
  const serveSwf = swfDir ? sirv(swfDir, { dev: true, etag: false, dotfiles: false }) : null;
  const testMovie = createTestMovie({ root, ...compile });
  const bundle = createBundler(root);
  const notFound = (res, pathname) => answer(res, 404, `Not found: ${pathname}\nThe teach-along pages start at /web/index.html.`);

  return (req, res) => {
    if (!hostAllowed(req.headers.host, port())) {
      answer(res, 403, `Forbidden: this server answers only http://127.0.0.1:${port()}/ (or localhost, [::1]), not Host ${JSON.stringify(req.headers.host ?? "")}`);
      return;
    }
    let pathname;
    let search;
    try {
      const url = new URL(req.url, "http://loopback");
      pathname = decodeURIComponent(url.pathname);
      search = url.search;
    } catch {
      answer(res, 400, "Bad request: the path is not a valid URL");
      return;
    }
    if (pathname === TEST_MOVIE || pathname.startsWith(`${TEST_MOVIE}/`)) {
      testMovie(req, res, pathname, search).catch((error) => {
        if (!res.headersSent) refuse(res, 500, `Test Movie failed: ${error.message}`);
      });
      return;
    }
    if (req.method !== "GET" && req.method !== "HEAD") {
      answer(res, 405, `Method ${req.method} not allowed: this server only serves files (GET, HEAD)`, { Allow: "GET, HEAD" });
      return;
    }
    // The teach-along index is the front page, also for a URL cut back to its folder.
    if (FRONT_PAGE_ALIASES.includes(pathname)) {
      res.writeHead(302, { Location: "/web/index.html" });
      res.end();
      return;
    }
    // A page's entry module, or its map; one that does not build is served as it stands.
    if (servesBundle(pathname)) {
      bundle(pathname).then((bundled) => {
        if (bundled) serveBundle(req, res, bundled);
        else if (isPublicPath(pathname)) serveRoot(req, res, () => notFound(res, pathname));
        else notFound(res, pathname);
      });
      return;
    }
    if (!isPublicPath(pathname)) {
      notFound(res, pathname);
      return;
    }
    if (serveSwf && pathname.startsWith("/swf/")) {
      // sirv resolves against req.url, so strip the mount point first.
      req.url = req.url.slice("/swf".length);
      serveSwf(req, res, () => notFound(res, pathname));
      return;
    }
    const serve = pathname.startsWith("/node_modules/") ? servePackages : serveRoot;
    serve(req, res, () => notFound(res, pathname));
  };
}

// A page's entry module as one (server/bundle.js), or its source map, revalidated like the npm
// packages.
function serveBundle(req, res, { body, etag, type }) {
  const headers = { "Content-Type": type, "Cache-Control": "no-cache", ETag: etag };
  if (req.headers["if-none-match"] === etag) {
    res.writeHead(304, headers);
    res.end();
    return;
  }
  res.writeHead(200, { ...headers, "Content-Length": Buffer.byteLength(body) });
  res.end(req.method === "HEAD" ? undefined : body);
}

export function startServer({ port = 0, root = REPO_ROOT, swfDir = null, host = "127.0.0.1", compile = {} } = {}) {
  if (!LOOPBACK_ADDRESSES.includes(host)) {
    return Promise.reject(new Error(`the server listens on a loopback address only (127.0.0.1, ::1), not ${host}`));
  }
  const resolvedRoot = path.resolve(root);
  const resolvedSwfDir = swfDir ? path.resolve(resolvedRoot, swfDir) : null;
  // A root or SWF folder that is not there would serve nothing but 404s: said now, not page by page.
  const isDirectory = (dir) => fs.statSync(dir, { throwIfNoEntry: false })?.isDirectory() ?? false;
  if (!fs.existsSync(path.join(resolvedRoot, "web", "index.html"))) {
    return Promise.reject(new Error(`the root ${resolvedRoot} has no web/index.html: it is not a checkout of this project`));
  }
  if (resolvedSwfDir && !isDirectory(resolvedSwfDir)) {
    return Promise.reject(new Error(`the SWF folder ${resolvedSwfDir} is not a directory`));
  }
  let actualPort = port;
  const server = http.createServer(makeHandler({ root: resolvedRoot, swfDir: resolvedSwfDir, port: () => actualPort, compile }));
  return new Promise((resolve, reject) => {
    const failed = (error) => reject(new Error(`cannot listen on port ${port}: ${error.message}`));
    server.once("error", failed);
    server.listen(port, host, () => {
      server.off("error", failed);
      actualPort = server.address().port;
      const close = () =>
        new Promise((done) => {
          server.close(() => done());
          // Keep-alive connections would otherwise hold close() open.
          server.closeAllConnections?.();
        });
      const shown = host.includes(":") ? `[${host}]` : host;
      resolve({ url: `http://${shown}:${actualPort}/`, close, root: resolvedRoot, port: actualPort });
    });
  });
}

const USAGE = "usage: node server/server.js [--port N] [--root DIR] [--swf-dir DIR]";

function parseArgs(argv) {
  const { values } = readCommandLine(argv, { port: { type: "string" }, root: { type: "string" }, "swf-dir": { type: "string" } });
  const options = {};
  if (values.root !== undefined) options.root = values.root;
  if (values["swf-dir"] !== undefined) options.swfDir = values["swf-dir"];
  if (values.port !== undefined) {
    const port = wholeNumber(values.port);
    if (!(port >= 0 && port <= 65535)) {
      throw new Error(`--port needs a number from 0 to 65535, got ${JSON.stringify(values.port)}`);
    }
    options.port = port;
  }
  return options;
}

async function main() {
  let options;
  try {
    options = parseArgs(process.argv.slice(2));
  } catch (error) {
    console.error(`server/server.js: ${error.message}\n${USAGE}`);
    process.exit(2);
  }
  if (options.port === undefined) options.port = 8080;
  let server;
  try {
    server = await startServer(options);
  } catch (error) {
    console.error(`server/server.js: ${error.message}`);
    process.exit(1);
  }
  console.log(`Serving ${server.root} at ${server.url}`);
  console.log(`The teach-along page: ${server.url}web/index.html   (Ctrl-C stops)`);
  const stop = async () => {
    await server.close();
    process.exit(0);
  };
  process.once("SIGINT", stop);
  process.once("SIGTERM", stop);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main();
}
