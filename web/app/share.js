// Share an edit as a link: the text compressed (the browser's CompressionStream, deflate-raw) and
// written in the URL's fragment, which never reaches a server: #edit/<view>/<base64url>.
// A link carries at most MAX_LINK_CHARS characters of fragment; a text that comes out longer is
// refused with a message saying so, and a fragment that is not one of ours, damaged or too large
// is one line and loads nothing.

export const MAX_LINK_CHARS = 8000;
// As much text as Test Movie takes; a fragment inflating to more is refused before it is all read.
export const MAX_TEXT_BYTES = 256 * 1024;
const PREFIX = "#edit/";

export class ShareError extends Error {}

async function pipeBytes(bytes, stream, limit = Infinity) {
  const reader = new Blob([bytes]).stream().pipeThrough(stream).getReader();
  const chunks = [];
  let size = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    size += value.length;
    if (size > limit) {
      await reader.cancel();
      throw new ShareError(`its text is longer than ${limit / 1024} KiB`);
    }
    chunks.push(value);
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const chunk of chunks) { out.set(chunk, at); at += chunk.length; }
  return out;
}

function toBase64Url(bytes) {
  let binary = "";
  for (const byte of bytes) binary += String.fromCharCode(byte);
  return btoa(binary).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64Url(text) {
  const binary = atob(text.replace(/-/g, "+").replace(/_/g, "/"));
  return Uint8Array.from(binary, (char) => char.charCodeAt(0));
}

// → the fragment for text in view ("frame" or "class"); throws ShareError past the limit.
export async function fragmentOf(view, text) {
  const packed = await pipeBytes(new TextEncoder().encode(text), new CompressionStream("deflate-raw"));
  const fragment = `${PREFIX}${view}/${toBase64Url(packed)}`;
  if (fragment.length > MAX_LINK_CHARS) {
    throw new ShareError(`this edit makes a link of ${fragment.length} characters, and a link carries at most ${MAX_LINK_CHARS}: ` +
      "use Download .as to keep it instead");
  }
  return fragment;
}

// hash: location.hash. → null when there is none, { view, text } for one of ours, or
// { error: "one line" } for a fragment that cannot be loaded.
export async function editFromFragment(hash, views) {
  if (!hash || hash === "#") return null;
  const refuse = (why) => ({ error: `This link's #… ${why}: nothing was loaded.` });
  if (!hash.startsWith(PREFIX)) return refuse("is not an edit of this page");
  if (hash.length > MAX_LINK_CHARS) return refuse(`is ${hash.length} characters long, more than the ${MAX_LINK_CHARS} a link may carry`);
  const match = /^([a-z]+)\/([A-Za-z0-9_-]+)$/.exec(hash.slice(PREFIX.length));
  if (!match || !views.includes(match[1])) return refuse(`names no view of this page (it has ${views.join(", ")})`);
  let bytes;
  try {
    bytes = await pipeBytes(fromBase64Url(match[2]), new DecompressionStream("deflate-raw"), MAX_TEXT_BYTES);
  } catch (error) {
    return refuse(error instanceof ShareError ? `is too large (${error.message})` : "is damaged (its edit does not decompress)");
  }
  try {
    return { view: match[1], text: new TextDecoder("utf-8", { fatal: true }).decode(bytes) };
  } catch {
    return refuse("is damaged (its edit is not UTF-8 text)");
  }
}
