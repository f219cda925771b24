// A row of tabs (WAI-ARIA's tabs pattern): role tablist/tab, the selected one in the Tab order,
// the arrow keys, Home and End move between them and select the one they land on.

import { el } from "./dom.js";

// tabs: [{ id, label, title? }]; onSelect(id) runs when the reader picks another tab. The panel
// they control is given by panelId.
export function createTabs(tabs, { label, panelId, selected = tabs[0].id, onSelect = () => {} }) {
  const buttons = tabs.map((tab) => el("button", {
    type: "button", role: "tab", id: `tab-${tab.id}`, "data-view": tab.id, "aria-controls": panelId, title: tab.title,
    text: tab.label, onclick: () => select(tab.id, true),
  }));
  const list = el("div", { role: "tablist", class: "tabs", "aria-label": label }, buttons);
  let current = null;

  function select(id, byReader = false) {
    if (id === current) return;
    current = id;
    buttons.forEach((button) => {
      const on = button.dataset.view === id;
      button.setAttribute("aria-selected", String(on));
      button.tabIndex = on ? 0 : -1;
    });
    if (byReader) onSelect(id);
  }

  list.addEventListener("keydown", (event) => {
    const at = buttons.indexOf(document.activeElement);
    if (at < 0) return;
    const to = { ArrowRight: at + 1, ArrowLeft: at - 1, Home: 0, End: buttons.length - 1 }[event.key];
    if (to === undefined) return;
    event.preventDefault();
    const button = buttons[(to + buttons.length) % buttons.length];
    button.focus();
    select(button.dataset.view, true);
  });
  select(selected);
  return { list, select: (id) => select(id, false), get selected() { return current; } };
}
