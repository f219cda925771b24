// Test Movie from the page: sends the edited code to the local server (server/server.js), which
// compiles it as the build does and answers with the SWF or the compiler's messages.

export const TEST_MOVIE_URL = "/test-movie";
export const NEEDS_PLAY = "Test Movie needs the project's own server: run ./ch14 play and open the page it prints.";

// True when the server compiles; a plain static server of the same files answers 404 here.
export async function testMovieAvailable() {
  try {
    const response = await fetch(TEST_MOVIE_URL, { cache: "no-store" });
    if (!response.ok) return false;
    return (await response.json()).testMovie === true;
  } catch {
    return false;
  }
}

function bytesFromBase64(base64) {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

// → { ok: true, swf: Uint8Array, size, compileMs, messages }
//   { ok: false, messages: [compiler lines], compileMs }   the class does not compile
//   { ok: false, error }                                   the request failed (busy, too long, no server …)
// target: what the server compiles the source as: "ch14_07" (the class), "ch14_07/frame" (its
// Frame 1), "new-movie/<stage>" (the New movie).
export async function testMovie(target, source, { timeoutMs = 30000 } = {}) {
  const controller = new AbortController();
  const timer = setTimeout(() => controller.abort(), timeoutMs);
  let response;
  try {
    response = await fetch(`${TEST_MOVIE_URL}/${target.split("/").map(encodeURIComponent).join("/")}`, {
      method: "POST", body: source, headers: { "Content-Type": "text/plain; charset=utf-8" }, signal: controller.signal,
    });
  } catch (error) {
    return { ok: false, error: error.name === "AbortError" ? `no answer from the server in ${timeoutMs / 1000} s` : `the server cannot be reached (${error.message})` };
  } finally {
    clearTimeout(timer);
  }
  let body = null;
  try { body = await response.json(); } catch { /* not the project's server */ }
  if (!body || typeof body.ok !== "boolean") {
    return { ok: false, error: response.status === 404 || response.status === 405 ? NEEDS_PLAY : `HTTP ${response.status} ${response.statusText}`.trim() };
  }
  if (body.ok) return { ...body, swf: bytesFromBase64(body.swf) };
  return body;
}
