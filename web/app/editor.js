// The code editor of an example page: CodeMirror 6 with ActionScript 2 colours, line numbers, the
// book's lines marked as in the read-only listing, compiler messages marked where they point, and
// an optional view of what changed against the book's listing. Ctrl+Enter (Cmd+Enter) is Test Movie.

import { Compartment, EditorState, Prec, RangeSetBuilder, StateField } from "@codemirror/state";
import { Decoration, EditorView, drawSelection, highlightActiveLine, highlightActiveLineGutter, keymap, lineNumbers } from "@codemirror/view";
import { defaultKeymap, history, historyKeymap } from "@codemirror/commands";
import { bracketMatching, indentOnInput, syntaxHighlighting } from "@codemirror/language";
import { lintGutter, setDiagnostics } from "@codemirror/lint";
import { unifiedMergeView } from "@codemirror/merge";
import { actionscript2 } from "./as2-language.js";
import { classifyLines } from "./book-lines.js";
import { readableHighlightStyle } from "./code-colours.js";

const LINE_CLASS = { book: "line-book", from: "line-from", marker: "line-marker" };

function lineDecorations(doc, kinds) {
  const builder = new RangeSetBuilder();
  kinds.forEach((kind, index) => {
    if (kind && index < doc.lines) builder.add(doc.line(index + 1).from, doc.line(index + 1).from, Decoration.line({ class: LINE_CLASS[kind] }));
  });
  return builder.finish();
}

// A class marks the book's lines with comments: recomputed on every change, so a line typed
// inside the markers is marked as the book's too.
const markedLines = StateField.define({
  create: (state) => lineDecorations(state.doc, classifyLines(state.doc.toString().split("\n"))),
  update: (decorations, transaction) => (transaction.docChanged
    ? lineDecorations(transaction.state.doc, classifyLines(transaction.state.doc.toString().split("\n"))) : decorations),
  provide: (field) => EditorView.decorations.from(field),
});

// Frame 1 has no markers: its lines' kinds come with it, and follow the lines as they are edited
// (the book's text put back gets them back whole). An edit kept from before starts with each line
// that is one of original's lines marked as that line was.
function keptLines(original, kinds) {
  const byText = new Map(original.split("\n").map((line, i) => [line, kinds[i]]).filter(([line, kind]) => kind && line.trim()));
  const kindsOf = (doc) => (doc.toString() === original ? kinds : doc.toString().split("\n").map((line) => byText.get(line) ?? null));
  return StateField.define({
    create: (state) => lineDecorations(state.doc, kindsOf(state.doc)),
    update: (decorations, transaction) => {
      if (!transaction.docChanged) return decorations;
      if (transaction.state.doc.toString() === original) return lineDecorations(transaction.state.doc, kinds);
      return decorations.map(transaction.changes);
    },
    provide: (field) => EditorView.decorations.from(field),
  });
}

// lineKinds: the kind of each of original's lines ("book", "from" or null) when the text has no
// markers of its own (Frame 1); label: the editor's accessible name.
export function createEditor(parent, { doc, original, lineKinds = null, label = "ActionScript source", onChange = () => {}, onTestMovie = () => {} }) {
  const diff = new Compartment();
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        history(),
        drawSelection(),
        indentOnInput(),
        bracketMatching(),
        highlightActiveLine(),
        syntaxHighlighting(readableHighlightStyle),
        actionscript2,
        lineKinds ? keptLines(original, lineKinds) : markedLines,
        lintGutter(),
        Prec.highest(keymap.of([{ key: "Mod-Enter", preventDefault: true, run: () => { onTestMovie(); return true; } }])),
        keymap.of([...defaultKeymap, ...historyKeymap]),
        // tabindex as an attribute: the text is already reached by Tab (it is editable), and so
        // checkers see that the scrolling box around it has something to focus.
        EditorView.contentAttributes.of({ "aria-label": label, tabindex: "0" }),
        EditorView.updateListener.of((update) => { if (update.docChanged) onChange(update.state.doc.toString()); }),
        diff.of([]),
      ],
    }),
  });

  function text() {
    return view.state.doc.toString();
  }

  // Replaces the whole text as one undoable change.
  function setText(next) {
    view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: next } });
  }

  // diagnostics: [{ from, to, severity, message }]; the first error (or warning) is scrolled into view.
  function showDiagnostics(diagnostics) {
    const spec = setDiagnostics(view.state, diagnostics);
    const first = diagnostics.find((entry) => entry.severity === "error") ?? diagnostics[0];
    view.dispatch(first ? { ...spec, effects: [...[spec.effects].flat(), EditorView.scrollIntoView(first.from, { y: "center" })] } : spec);
  }

  function showChanges(shown) {
    view.dispatch({ effects: diff.reconfigure(shown ? unifiedMergeView({ original, mergeControls: false, gutter: true }) : []) });
  }

  // Scrolls the editor alone: where the code panel is below the movie (a phone), the page stays
  // where it is.
  function scrollToLine(number) {
    view.scrollDOM.scrollTop = view.lineBlockAt(view.state.doc.line(number).from).top;
  }

  return { view, text, setText, showDiagnostics, showChanges, scrollToLine, focus: () => view.focus() };
}
