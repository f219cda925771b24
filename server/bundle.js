// The pages' entry modules, served as one module each with everything they import inlined.
//
// The pages are written as plain ES modules (no build step: edit a file, reload the page), and a
// plain static server serves them as they are. A page's load then asks for some forty files, each
// revalidated, and those requests cost more than the code they bring: an example page took about
// half a second more of the browser's CPU to load that way than as one module. So this server
// answers an entry module's URL with the same module bundled by esbuild: bare names resolved by the
// page's own import map, "/web/..." and "/node_modules/..." as the browser resolves them, no syntax
// changed.
// It is rebuilt whenever one of its files has changed since (their times and sizes are checked on
// every request), so an edit shows on the next reload. A module that does not build is served as it
// stands, so the browser reports its error where it is. Its source map (the entry's URL + ".map",
// fetched only by the browser's developer tools) leads them back to the files as written.
import fs from "node:fs/promises";
import path from "node:path";
import { createHash } from "node:crypto";
import { build } from "esbuild";

// Each entry module, with the page that loads it (whose import map resolves its bare names).
export const PAGE_ENTRIES = {
  "/web/app/example-page.js": "web/example.html",
  "/web/app/compare-page.js": "web/compare.html",
  "/web/app/index-page.js": "web/index.html",
  "/web/app/new-movie-page.js": "web/new.html",
};

// The import map of an HTML page ({} when it has none).
export function importMapOf(html) {
  const text = /<script type="importmap">([\s\S]*?)<\/script>/.exec(html)?.[1];
  return text ? JSON.parse(text).imports ?? {} : {};
}

// An entry module's URL, or its source map's.
export function servesBundle(url) {
  return Object.hasOwn(PAGE_ENTRIES, url.replace(/\.map$/, ""));
}

// → bundle(url): { body, etag, type } for an entry module's URL or its source map's, or null when it
// is neither or does not build.
export function createBundler(root) {
  const built = new Map(); // url → Promise of { code, map, etag, inputs: [{ file, stamp }] }

  async function stampOf(file) {
    const stat = await fs.stat(file).catch(() => null);
    return stat ? `${stat.size}:${stat.mtimeMs}` : "missing";
  }

  async function fresh(entry) {
    const stamps = await Promise.all(entry.inputs.map(({ file }) => stampOf(file)));
    return stamps.every((stamp, i) => stamp === entry.inputs[i].stamp);
  }

  async function bundleOf(url) {
    const page = path.join(root, PAGE_ENTRIES[url]);
    const imports = importMapOf(await fs.readFile(page, "utf8"));
    const result = await build({
      entryPoints: [path.join(root, url)],
      // Not written: it names the map, whose sources are then relative to the entry's own URL.
      outfile: path.join(root, url),
      bundle: true,
      format: "esm",
      sourcemap: "linked",
      sourcesContent: false,
      write: false,
      metafile: true,
      logLevel: "silent",
      plugins: [{ name: "as-the-browser-resolves", setup: (plugin) => resolveAsTheBrowser(plugin, root, imports) }],
    });
    const output = (extension) => result.outputFiles.find((file) => file.path.endsWith(extension)).text;
    const code = output(".js");
    const files = [page, ...Object.keys(result.metafile.inputs).map((input) => path.resolve(input))];
    const inputs = await Promise.all(files.map(async (file) => ({ file, stamp: await stampOf(file) })));
    return { code, map: output(".js.map"), etag: `"${createHash("sha256").update(code).digest("base64url").slice(0, 27)}"`, inputs };
  }

  return async function bundle(url) {
    if (!servesBundle(url)) return null;
    const map = url.endsWith(".map");
    const module = map ? url.slice(0, -".map".length) : url;
    let entry = await built.get(module)?.catch(() => null);
    if (!entry || !(await fresh(entry))) {
      const building = bundleOf(module);
      built.set(module, building);
      entry = await building.catch(() => null);
    }
    if (!entry) return null;
    return map
      ? { body: entry.map, etag: `${entry.etag.slice(0, -1)}.map"`, type: "application/json" }
      : { body: entry.code, etag: entry.etag, type: "text/javascript" };
  };
}

// Module names as the page's browser reads them: "/..." from the server's root, a bare name through
// the import map (one it does not map fails the build, as it fails the page), the rest relative.
function resolveAsTheBrowser(plugin, root, imports) {
  plugin.onResolve({ filter: /^\// }, ({ path: url, kind }) => (kind === "entry-point" ? undefined : { path: path.join(root, url) }));
  plugin.onResolve({ filter: /^[^./]/ }, ({ path: name }) =>
    Object.hasOwn(imports, name) ? { path: path.join(root, imports[name]) } : { errors: [{ text: `${name} is not in the page's import map` }] });
}
