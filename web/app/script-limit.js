// A tested movie's script that never ends (`while (true) {}`): the player stops it after
// TESTED_SCRIPT_SECONDS, and the stage says so in the player's words, until the next load.
// (Flash 8 waited 15 s and asked; a reader testing code is better served by the quick answer.)

import { onScriptTimeout } from "/web/lib/movie.js";

export const TESTED_SCRIPT_SECONDS = 5;

export function sayScriptTimeouts(view) {
  return onScriptTimeout((said) => view.warn(`The player stopped a script that ran too long: "${said}" ` +
    "No more actions run in this movie: change the code and press Test Movie again."));
}
