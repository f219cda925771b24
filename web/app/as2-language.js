// ActionScript 2 for CodeMirror: a small stream tokenizer (no npm package carries AS2). It colours
// what a reader of the chapter needs told apart: keywords, type annotations, the player's built-in
// names, numbers, strings and comments, including block comments that run over several lines.

import { StreamLanguage } from "@codemirror/language";

const KEYWORDS = new Set([
  "break", "case", "catch", "class", "continue", "default", "delete", "do", "dynamic", "else", "extends",
  "finally", "for", "function", "get", "if", "implements", "import", "in", "instanceof", "interface",
  "intrinsic", "new", "private", "public", "return", "set", "static", "super", "switch", "this", "throw",
  "try", "typeof", "var", "void", "while", "with",
]);
const ATOMS = new Set(["true", "false", "null", "undefined", "NaN", "Infinity"]);
// The player's globals and the timeline's own properties the chapter uses.
const BUILTINS = new Set([
  "Math", "trace", "_root", "_parent", "_global", "_level0", "getTimer", "attachMovie", "hitTest",
  "Number", "String", "Boolean", "Array", "Object", "MovieClip", "Stage", "Key", "Mouse", "isNaN", "parseInt", "parseFloat",
]);

function tokenBlockComment(stream, state) {
  while (!stream.eol()) {
    if (stream.match("*/")) {
      state.inComment = false;
      return "blockComment";
    }
    stream.next();
  }
  return "blockComment";
}

function tokenString(stream, quote) {
  let escaped = false;
  while (!stream.eol()) {
    const ch = stream.next();
    if (ch === quote && !escaped) break;
    escaped = !escaped && ch === "\\";
  }
  return "string";
}

export const actionscript2 = StreamLanguage.define({
  name: "actionscript2",
  startState: () => ({ inComment: false, afterColon: false }),
  token(stream, state) {
    if (state.inComment) return tokenBlockComment(stream, state);
    if (stream.eatSpace()) return null;
    if (stream.match("//")) {
      stream.skipToEnd();
      return "lineComment";
    }
    if (stream.match("/*")) {
      state.inComment = true;
      return tokenBlockComment(stream, state);
    }
    const ch = stream.peek();
    if (ch === '"' || ch === "'") {
      stream.next();
      state.afterColon = false;
      return tokenString(stream, ch);
    }
    if (stream.match(/^0x[0-9a-f]+/i) || stream.match(/^(\d+\.?\d*|\.\d+)(e[+-]?\d+)?/i)) {
      state.afterColon = false;
      return "number";
    }
    if (stream.match(/^[A-Za-z_$][\w$]*/)) {
      const word = stream.current();
      const typed = state.afterColon;
      state.afterColon = false;
      // AS2's types are capitalised (Number, MovieClip, Void); {tx:tx} is an object literal.
      if (typed && /^[A-Z]/.test(word)) return "typeName";
      if (KEYWORDS.has(word)) return "keyword";
      if (ATOMS.has(word)) return "atom";
      if (BUILTINS.has(word) || /^_[a-z]+$/.test(word)) return "variableName.standard";
      return "variableName";
    }
    // `name:Type`, `function f():Void` — but not `cond ? a : b`, where the colon is spaced.
    if (ch === ":") {
      stream.next();
      state.afterColon = !/\s/.test(stream.peek() ?? " ");
      return "punctuation";
    }
    state.afterColon = false;
    if (stream.match(/^[+\-*/%=<>!&|^~?]+/)) return "operator";
    stream.next();
    return "punctuation";
  },
  languageData: { commentTokens: { line: "//", block: { open: "/*", close: "*/" } } },
});
