// One pointer for several movies: a transparent layer over each movie takes the pointer, and every
// move is replayed on each player's canvas at the same movie coordinates. Ruffle reads the position
// of a pointermove from the event's offsetX/offsetY on its canvas, which the browser derives from
// clientX/clientY for synthetic events too. Only moves are forwarded: the chapter's movies read
// _xmouse/_ymouse and nothing else, and a synthetic pointerdown would ask for pointer capture.
// The page may show a movie smaller than its stage (a phone's column): a point is carried over in
// movie pixels, each side through its own box's scale.

import { STAGE } from "/web/examples.js";

// Movie pixels per CSS pixel of a box that shows the whole stage.
const movieScale = (rect) => STAGE.width / rect.width;

export function playerCanvas(view) {
  return view.movie?.player?.shadowRoot?.querySelector("canvas") ?? null;
}

export function dispatchMove(view, x, y) {
  const canvas = playerCanvas(view);
  if (!canvas) return false;
  const rect = canvas.getBoundingClientRect();
  canvas.dispatchEvent(new PointerEvent("pointermove", {
    clientX: rect.left + x / movieScale(rect), clientY: rect.top + y / movieScale(rect),
    bubbles: true, composed: true, pointerId: 1, pointerType: "mouse", isPrimary: true,
  }));
  return true;
}

export function mirrorPointer(views, onMove = () => {}) {
  for (const view of views) {
    const layer = view.pointerLayer;
    layer.addEventListener("pointermove", (event) => {
      const rect = layer.getBoundingClientRect();
      const x = (event.clientX - rect.left) * movieScale(rect);
      const y = (event.clientY - rect.top) * movieScale(rect);
      for (const target of views) dispatchMove(target, x, y);
      onMove({ x, y, source: view.example.name });
    });
  }
}
