// No keyboard trap (WCAG 2.1.2): Tab and Shift+Tab always leave a movie. Ruffle takes the keys
// while its player has the focus and cancels Tab (a movie's own tab order, for its buttons and text
// fields), so a reader who tabbed or clicked into the movie could not tab out. The chapter's movies
// read no keys: Tab is kept from the player and the browser moves the focus on, as from any element.
// The player's hidden text field (what opens a phone's on-screen keyboard) leaves the tab order too:
// it is where Tab went in, and it is hidden from screen readers.

const PLAYERS = "ruffle-player, ruffle-object, ruffle-embed";
let installed = false;

// A keydown from inside a player reaches the window retargeted to the player element.
function keepTabFromPlayers(event) {
  if (event.key === "Tab" && event.target instanceof Element && event.target.closest(PLAYERS)) event.stopImmediatePropagation();
}

export function letTabLeave(player) {
  if (!installed) {
    // Capture on the window runs before any listener Ruffle has there or below.
    window.addEventListener("keydown", keepTabFromPlayers, { capture: true });
    installed = true;
  }
  player.shadowRoot?.getElementById("virtual-keyboard")?.setAttribute("tabindex", "-1");
}
