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

function parseArgs(argv) {
  const options = {};
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i];
    const value = argv[i + 1];
    if (flag === "--port") {
      const port = Number(value);
      if (!Number.isInteger(port) || port < 0 || port > 65535) {
        throw new Error(`--port needs a number from 0 to 65535, got ${JSON.stringify(value)}`);
      }
      options.port = port;
      i++;
    } else if (flag === "--root") {
      if (!value) throw new Error("--root needs a directory");
      options.root = value;
      i++;
    } else if (flag === "--swf-dir") {
      if (!value) throw new Error("--swf-dir needs a directory");
      options.swfDir = value;
      i++;
    } else {
      throw new Error(`unknown argument ${JSON.stringify(flag)} (usage: node web/server.js [--port N] [--root DIR] [--swf-dir DIR])`);
    }
  }
  return options;
}

async function main() {
  let options;
  try {
    options = parseArgs(process.argv.slice(2));
  } catch (error) {
    console.error(`web/server.js: ${error.message}`);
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
