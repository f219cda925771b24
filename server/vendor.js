// The npm packages the pages load, served from node_modules (nothing is fetched from elsewhere):
// Ruffle plays the movies, highlight.js colours the comparison page's code, CodeMirror is the editor
// (the import map in web/example.html names each of its modules).

export const EDITOR_PACKAGES = [
  "@codemirror/commands",
  "@codemirror/language",
  "@codemirror/lint",
  "@codemirror/merge",
  "@codemirror/state",
  "@codemirror/streamparser",
  "@codemirror/view",
  "@lezer/common",
  "@lezer/highlight",
  "@marijn/find-cluster-break",
  "crelt",
  "style-mod",
  "w3c-keyname",
];

export const PAGE_PACKAGES = ["@ruffle-rs/ruffle", "highlight.js", ...EDITOR_PACKAGES];
