// The reader's edits, kept per example in the browser (localStorage) across reloads. Only a text that
// differs from the book's is kept; the book's own text clears the entry.

const KEY_PREFIX = "ch14.edit.";

function storage() {
  try { return window.localStorage; } catch { return null; }
}

export function loadEdit(exampleName) {
  return storage()?.getItem(KEY_PREFIX + exampleName) ?? null;
}

export function saveEdit(exampleName, text, bookText) {
  const store = storage();
  if (!store) return;
  try {
    if (text === bookText) store.removeItem(KEY_PREFIX + exampleName);
    else store.setItem(KEY_PREFIX + exampleName, text);
  } catch { /* full or forbidden: the edit lives until the page closes */ }
}
