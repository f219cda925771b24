// Parameter controls: the book's variables an example reads from FlashVars. The page URL holds the
// current values so a setting can be shared; only values that differ from the book's go to FlashVars.

import { el } from "./dom.js";

export function paramsFromSearch(params, search) {
  const query = new URLSearchParams(search);
  const values = {};
  for (const param of params) {
    const raw = query.get(param.name);
    const number = raw === null || raw.trim() === "" ? NaN : Number(raw);
    values[param.name] = Number.isFinite(number) ? number : param.default;
  }
  return values;
}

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

// Builds the form; onApply(values) is called with the new values when the reader applies them.
export function createParamsForm(container, params, values, onApply) {
  if (params.length === 0) {
    container.replaceChildren(el("p", { class: "muted", text: "This listing has no variables to change." }));
    return;
  }
  const inputs = params.map((param) => el("input", {
    type: "number", name: param.name, id: `param-${param.name}`,
    min: param.min, max: param.max, step: param.step, value: values[param.name],
  }));
  const fields = params.map((param, index) => el("label", { class: "param", for: `param-${param.name}` },
    el("code", { text: param.name }), inputs[index],
    el("span", { class: "muted", text: `book: ${param.default}` })));
  const read = () => Object.fromEntries(params.map((param, index) => {
    const number = Number(inputs[index].value);
    return [param.name, Number.isFinite(number) && inputs[index].value !== "" ? number : param.default];
  }));
  const form = el("form", { class: "params", id: "params" }, fields,
    el("div", { class: "param-buttons" },
      el("button", { type: "submit", id: "apply-params", text: "Apply (reloads the movie)" }),
      el("button", { type: "button", id: "book-params", text: "Book values",
        onclick: () => { params.forEach((param, index) => { inputs[index].value = param.default; }); onApply(read()); } })));
  form.addEventListener("submit", (event) => { event.preventDefault(); onApply(read()); });
  container.replaceChildren(form);
}
