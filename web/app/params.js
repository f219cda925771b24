// Parameter controls: the book's variables an example reads from FlashVars (web/parameters.js). The page
// URL holds the current values so a setting can be shared; only values that differ from the book's go
// to FlashVars. A value from the URL or the form goes through the same bounds (checkValue); what was
// not taken as given is said in the notices beside the form.

import { el } from "./dom.js";
import { checkValue } from "/web/parameters.js";

export function flashvarsFor(params, values) {
  const flashvars = {};
  for (const param of params) {
    if (values[param.name] !== param.default) flashvars[param.name] = String(values[param.name]);
  }
  return flashvars;
}

export function searchWith(params, values, search) {
  const query = new URLSearchParams(search);
  for (const param of params) {
    if (values[param.name] === param.default) query.delete(param.name);
    else query.set(param.name, String(values[param.name]));
  }
  return `?${query}`;
}

function noticeList(notices) {
  return el("ul", { id: "param-notices", class: "notices", role: "status", hidden: notices.length === 0 },
    notices.map((text) => el("li", { text })));
}

// What applying does, said where the reader applies.
export const OVERRIDE_NOTE = "Apply reloads the movie with the values that differ from the book's passed as FlashVars, " +
  "which override the values the code gives these variables. (Frame code that sets a variable sets it after FlashVars " +
  "arrive, so there the code's own value stays, as in Flash 8.)";

// Builds the form beside the notices about the URL's values; onApply(values) is called with the new
// values when the reader applies them. → { showPlaying(values) }: values read from the playing movie
// ({ name: Number }, or null when it cannot tell) go into the fields, the book's beside each.
export function createParamsForm(container, params, values, notices, onApply) {
  if (params.length === 0) {
    container.replaceChildren(noticeList(notices), el("p", { class: "muted", text: "This listing has no variables to change." }));
    return { showPlaying: () => {}, say: () => {} };
  }
  const inputs = params.map((param) => el("input", {
    type: "number", name: param.name, id: `param-${param.name}`,
    min: param.min, max: param.max, step: param.step, value: values[param.name],
  }));
  const fields = params.map((param, index) => el("label", { class: "param", for: `param-${param.name}` },
    el("code", { text: param.name }), inputs[index],
    el("span", { class: "muted", text: `book: ${param.default} · ${param.min} to ${param.max}` })));
  const source = el("p", { class: "muted small", id: "params-source", role: "status" });
  // The browser's own validation would silently refuse to submit; checkValue says what it changed.
  const apply = () => {
    const checked = params.map((param, index) => checkValue(param, inputs[index].value));
    checked.forEach(({ value }, index) => { inputs[index].value = value; });
    container.querySelector("#param-notices").replaceWith(noticeList(checked.map(({ notice }) => notice).filter(Boolean)));
    onApply(Object.fromEntries(params.map((param, index) => [param.name, checked[index].value])));
  };
  const form = el("form", { class: "params", id: "params", novalidate: true }, source, fields,
    el("div", { class: "param-buttons" },
      el("button", { type: "submit", id: "apply-params", text: "Apply (reloads the movie)", "aria-describedby": "override-note" }),
      el("button", { type: "button", id: "book-params", text: "Book values",
        onclick: () => { params.forEach((param, index) => { inputs[index].value = param.default; }); apply(); } })),
    el("p", { class: "muted small", id: "override-note", text: OVERRIDE_NOTE }));
  form.addEventListener("submit", (event) => { event.preventDefault(); apply(); });
  container.replaceChildren(noticeList(notices), form);

  function showPlaying(found) {
    params.forEach((param, index) => {
      const value = found?.[param.name];
      const known = typeof value === "number" && Number.isFinite(value);
      if (known) inputs[index].value = String(value);
      inputs[index].dataset.playing = known ? String(value) : "";
    });
    form.dataset.playing = found ? "read" : "unknown";
    source.textContent = found ? "The values the playing movie uses, read from it; the book's beside each." : "";
  }

  // Notices of the page's own about the values (the movie did not take one).
  function say(lines) {
    const list = container.querySelector("#param-notices");
    for (const text of lines) list.append(el("li", { text }));
    list.hidden = list.children.length === 0;
  }

  return { showPlaying, say };
}
