// Static file server for the teach-along pages and the browser tests.
//
// API (kept stable; the pages and the test suite depend on it):
//
//   import { startServer } from "./web/server.js";
//   const { url, close } = await startServer({ port, root, swfDir, host });
//     port    TCP port; 0 (the default) picks a free one.
//     root    directory served at "/"; default: the repository root, so /swf/,
//             /web/ and /node_modules/@ruffle-rs/ruffle/ are all reachable.
//     swfDir  optional directory served at "/swf/" instead of <root>/swf
//             (lets a page or test play another build's SWFs unchanged).
//     host    default "127.0.0.1"; the server never listens on other interfaces
//             unless told.
//     url     "http://127.0.0.1:<port>/" (always ends with "/").
//     close() resolves once the server has stopped.
//
// Command line:
//   node web/server.js [--port N] [--root DIR] [--swf-dir DIR]
// prints "Serving <root> at <url>" and stops cleanly on SIGINT or SIGTERM.
//
// Files are served uncached (sirv dev mode) because SWFs are rebuilt while a
// page is open; ".wasm" gets application/wasm so Ruffle can stream-compile it.

import http from "node:http";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs as parseCommandLine } from "node:util";
import sirv from "sirv";

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

function notFound(req, res) {
  res.statusCode = 404;
  res.setHeader("Content-Type", "text/plain; charset=utf-8");
  res.end(`Not found: ${req.url}\n`);
}

function makeHandler(root, swfDir) {
  const serveRoot = sirv(root, { dev: true, etag: false });
  const serveSwf = swfDir ? sirv(swfDir, { dev: true, etag: false }) : null;
  return (req, res) => {
    // The teach-along index is the front page.
    if (req.url === "/" || req.url === "/index.html") {
      res.statusCode = 302;
      res.setHeader("Location", "/web/index.html");
      res.end();
      return;
    }
    if (serveSwf && req.url.startsWith("/swf/")) {
      // sirv resolves against req.url, so strip the mount point first.
      const original = req.url;
      req.url = original.slice("/swf".length);
      serveSwf(req, res, () => {
        req.url = original;
        notFound(req, res);
      });
      return;
    }
    serveRoot(req, res, () => notFound(req, res));
  };
}

export function startServer({ port = 0, root = REPO_ROOT, swfDir = null, host = "127.0.0.1" } = {}) {
  const resolvedRoot = path.resolve(root);
  const resolvedSwfDir = swfDir ? path.resolve(resolvedRoot, swfDir) : null;
  const server = http.createServer(makeHandler(resolvedRoot, resolvedSwfDir));
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(port, host, () => {
      server.off("error", reject);
      const actualPort = server.address().port;
      const close = () =>
        new Promise((done) => {
          server.close(() => done());
          // Keep-alive connections would otherwise hold close() open.
          server.closeAllConnections?.();
        });
      resolve({ url: `http://${host}:${actualPort}/`, close, root: resolvedRoot });
    });
  });
}

const USAGE = "usage: node web/server.js [--port N] [--root DIR] [--swf-dir DIR]";

function parseArgs(argv) {
  const { values } = parseCommandLine({
    args: argv,
    options: { port: { type: "string" }, root: { type: "string" }, "swf-dir": { type: "string" } },
    strict: true,
    allowPositionals: false,
  });
  const options = {};
  if (values.root !== undefined) options.root = values.root;
  if (values["swf-dir"] !== undefined) options.swfDir = values["swf-dir"];
  if (values.port !== undefined) {
    const port = Number(values.port);
    if (!Number.isInteger(port) || port < 0 || port > 65535) {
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
    console.error(`web/server.js: ${error.message}\n${USAGE}`);
    process.exit(2);
  }
  if (options.port === undefined) options.port = 8080;
  let server;
  try {
    server = await startServer(options);
  } catch (error) {
    console.error(`web/server.js: cannot listen on port ${options.port}: ${error.message}`);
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
