// Loads one example's SWF into its stage box and fails loudly: a missing file, a file that is not a
// SWF, a player that never comes up or a probe that never answers all end in a message on the page
// naming the file and what went wrong, after at most timeoutMs (per stage: fetch, then start).

import { checkSwf, startMovie, SwfFileError } from "/web/lib/movie.js";
import { letTabLeave } from "./movie-focus.js";

export const DEFAULT_TIMEOUT_MS = 20000;

export function swfUrl(name) {
  return `/swf/${name}.swf`;
}

// How a reader knows the file: swf/ch14_07.swf, or "the tested movie" for one made by Test Movie.
export function movieLabel(url) {
  return url.startsWith("blob:") ? "the tested movie" : url.replace(/^\//, "");
}

export class MovieLoadError extends Error {
  constructor(url, detail) {
    super(`${movieLabel(url)}: ${detail}`);
    this.url = url;
    this.detail = detail;
  }
}

function withTimeout(promise, ms, onTimeout) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(onTimeout()), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

async function readProbeSafely(movie) {
  try {
    const probe = await movie.readProbe();
    return probe && typeof probe.frame === "number" ? probe : null;
  } catch {
    return null;
  }
}

// url: another SWF than the committed one (a Test Movie's blob: URL); data: its bytes, when the page
// has them (not fetched again); player: the player to load it into; onTrace(line) gets its trace() lines.
export async function openMovie(host, name, { flashvars = {}, timeoutMs = DEFAULT_TIMEOUT_MS, url = swfUrl(name), data = null, player = null, maxExecutionSeconds, onTrace } = {}) {
  // The one look at the file before Ruffle's (movie.js): it says what is wrong with it.
  await checkSwf(url, { timeoutMs, data }).catch((error) => {
    throw error instanceof SwfFileError ? new MovieLoadError(url, error.detail) : error;
  });
  const loading = Promise.resolve()
    .then(() => startMovie(host, url, { width: "100%", height: "100%", flashvars, renderer: "canvas", timeoutMs, onTrace, data, player, maxExecutionSeconds }))
    .catch((error) => { throw new MovieLoadError(url, `Ruffle could not load it (${error?.message ?? error})`); });
  // startMovie resolves once the movie's IkProbe has registered; a reading proves it answers.
  const movie = await withTimeout(loading, timeoutMs,
    () => new MovieLoadError(url, `the player or its probe (IkProbe) did not start within ${timeoutMs / 1000} s`));
  if (!(await readProbeSafely(movie))) throw new MovieLoadError(url, "the movie's probe (IkProbe) gives no reading");
  letTabLeave(movie.player);
  return movie;
}

// The frame alone (movie.readFrame), null when the movie cannot answer.
function readFrameSafely(movie) {
  try {
    return movie.readFrame();
  } catch {
    return null;
  }
}

export { readFrameSafely, readProbeSafely };
