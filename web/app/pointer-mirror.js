// One pointer for several movies: a transparent layer over each movie takes the pointer, and every
// move is replayed on each player's canvas at the same movie coordinates. Ruffle reads the position
// of a pointermove from the event's offsetX/offsetY on its canvas, which the browser derives from
// clientX/clientY for synthetic events too. Only moves are forwarded: the chapter's movies read
// _xmouse/_ymouse and nothing else, and a synthetic pointerdown would ask for pointer capture.

export function playerCanvas(view) {
  return view.movie?.player?.shadowRoot?.querySelector("canvas") ?? null;
}

export function dispatchMove(view, x, y) {
  const canvas = playerCanvas(view);
  if (!canvas) return false;
  const rect = canvas.getBoundingClientRect();
  canvas.dispatchEvent(new PointerEvent("pointermove", {
    clientX: rect.left + x, clientY: rect.top + y,
    bubbles: true, composed: true, pointerId: 1, pointerType: "mouse", isPrimary: true,
  }));
  return true;
}

export function mirrorPointer(views, onMove = () => {}) {
  for (const view of views) {
    const layer = view.pointerLayer;
    layer.addEventListener("pointermove", (event) => {
      const rect = layer.getBoundingClientRect();
      const x = event.clientX - rect.left;
      const y = event.clientY - rect.top;
      for (const target of views) dispatchMove(target, x, y);
      onMove({ x, y, source: view.example.name });
    });
  }
}
