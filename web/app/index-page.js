// The index: all examples in the book's order, grouped by the chapter's parts.

import { BEYOND, COMPARISONS, EXAMPLES, PARTS, compareUrl, exampleTitle, exampleUrl, figureLabel, findExample } from "/web/examples.js";
import { el } from "./dom.js";

function exampleRow(example, number) {
  return el("tr", { "data-example": example.name },
    el("td", { class: "num", text: number }),
    el("td", {}, el("a", { href: exampleUrl(example.name) }, exampleTitle(example)),
      el("div", { class: "muted small" }, el("code", { text: `${example.className}.as` }), ` · swf/${example.name}.swf`)),
    el("td", { class: "figure", text: figureLabel(example) }),
    el("td", { text: example.description }));
}

function catalogueTable(parts, first = 1) {
  let number = first - 1;
  const groups = parts.map((part) => {
    const rows = EXAMPLES.filter((example) => example.part === part).map((example) => exampleRow(example, ++number));
    return [el("tr", { class: "part" }, el("th", { colspan: 4, scope: "colgroup", text: part })), ...rows];
  });
  return el("table", { class: "catalogue" },
    el("thead", {}, el("tr", {},
      el("th", { text: "#" }), el("th", { text: "Section" }), el("th", { text: "Figure" }), el("th", { text: "What it shows" }))),
    el("tbody", {}, groups));
}

function renderCatalogue(container) {
  container.replaceChildren(catalogueTable(PARTS));
}

// The exercises come after the book's examples, numbered on from them.
function renderBeyond(container) {
  const bookCount = EXAMPLES.filter((example) => !example.beyond).length;
  container.replaceChildren(catalogueTable([BEYOND], bookCount + 1));
}

function renderComparisons(list) {
  list.replaceChildren(...COMPARISONS.map(({ a, b, why }) => el("li", {},
    el("a", { href: compareUrl(a, b) }, `${findExample(a).name} ↔ ${findExample(b).name}`),
    el("span", { class: "muted", text: ` — ${why}` }))));
}

renderCatalogue(document.getElementById("catalogue"));
renderBeyond(document.getElementById("beyond-catalogue"));
renderComparisons(document.getElementById("comparisons"));
