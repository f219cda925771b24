// Tiny DOM helpers, so the page modules read as what they build.

export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (value === null || value === undefined || value === false) continue;
    if (key === "class") node.className = value;
    else if (key === "text") node.textContent = value;
    else if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
    else node.setAttribute(key, value === true ? "" : value);
  }
  for (const child of children.flat(Infinity)) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

// Writes a node's text only when it changes: a write, even of the same text, makes the browser lay
// the page out again, and the live readouts are written many times a second.
export function setText(node, text) {
  if (node.textContent !== text) node.textContent = text;
}

export function query(name, search = location.search) {
  return new URLSearchParams(search).get(name);
}

// A visible, specific failure: which file, what went wrong. Never a blank panel.
export function showFailure(container, what, detail) {
  container.replaceChildren(
    el("div", { class: "failure", role: "alert" },
      el("strong", { text: what }),
      el("p", { text: detail })),
  );
}

// fetch that gives up after ms, so a stalled request ends in a message instead of a spinner.
export async function fetchWithin(url, ms = 15000) {
  const controller = new AbortController();
  const timer = setTimeout(() => controller.abort(), ms);
  try {
    return await fetch(url, { signal: controller.signal });
  } catch (error) {
    throw new Error(error.name === "AbortError" ? `${url}: no answer from the server in ${ms / 1000} s` : `${url}: ${error.message}`);
  } finally {
    clearTimeout(timer);
  }
}
