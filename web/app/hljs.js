// highlight.js, self-hosted from node_modules. Its npm package ships the core only as CommonJS
// (the es/ entry re-exports lib/core.js), so the core is evaluated here with a module object of its
// own; the ActionScript grammar is a real ES module.

import actionscript from "/node_modules/highlight.js/es/languages/actionscript.js";
import { fetchWithin } from "./dom.js";

const CORE_URL = "/node_modules/highlight.js/lib/core.js";
let loading = null;

async function evaluateCommonJs(url) {
  const response = await fetchWithin(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  const source = await response.text();
  const module = { exports: {} };
  new Function("module", "exports", `${source}\n//# sourceURL=${url}`)(module, module.exports);
  return module.exports;
}

export function loadHighlighter() {
  loading ??= evaluateCommonJs(CORE_URL).then((hljs) => {
    hljs.registerLanguage("actionscript", actionscript);
    return hljs;
  });
  return loading;
}
