// A mouse pointer moved from the page's own script, delivering to the elements under it the pointer
// events Chromium delivers for a real mouse move (measured on Chromium 156, with Playwright's
// page.mouse.move): pointerrawupdate on the element under the point; when that element changed,
// pointerout and pointerleave on what it left, pointerover and pointerenter on what it entered
// (through shadow roots, as the browser's hit test goes); then pointermove. The position is the
// browser's: a 32-bit float in client pixels. A point outside the window leaves every element and
// moves nothing.
//
// Ruffle 0.6 reads the pointer from these events only (offsetX, offsetY, pointerId, buttons,
// modifier keys, relatedTarget), never from mouse events, so mouse events are not sent. Lets a page
// (the test harness) move the pointer and step its movie in one go, without a round trip through
// the browser's input queue, which waits for a display frame before each move.
//
//   import { createPointer } from "/web/lib/pointer.js";
//   const pointer = createPointer();
//   pointer.move(clientX, clientY);   // page pixels
//   pointer.reset();                  // over nothing, as in a page no pointer has entered yet

const BASE = { pointerId: 1, pointerType: "mouse", isPrimary: true, button: -1, buttons: 0, width: 1, height: 1, pressure: 0 };
const CROSSING = { bubbles: true, cancelable: true, composed: true };
const ENTER_LEAVE = { bubbles: false, cancelable: false, composed: false };
const RAW = { bubbles: true, cancelable: false, composed: true };

// The innermost element at (x, y), looking into open shadow roots; null outside the window.
function elementAt(x, y) {
  if (x < 0 || y < 0 || x >= window.innerWidth || y >= window.innerHeight) return null;
  let element = document.elementFromPoint(x, y);
  while (element?.shadowRoot) {
    const inner = element.shadowRoot.elementFromPoint(x, y);
    if (!inner || inner === element) break;
    element = inner;
  }
  return element;
}

// The element, its ancestors across shadow boundaries, and the document, innermost first.
function chainOf(element) {
  const chain = [];
  for (let node = element; node; node = node.parentNode ?? node.host ?? null) {
    if (node.nodeType === Node.ELEMENT_NODE || node.nodeType === Node.DOCUMENT_NODE) chain.push(node);
  }
  return chain;
}

export function createPointer() {
  let over = null;

  function send(target, type, flags, position, relatedTarget = null) {
    target.dispatchEvent(new PointerEvent(type, { ...BASE, ...flags, ...position, relatedTarget, view: window }));
  }

  function move(x, y) {
    const position = { clientX: Math.fround(x), clientY: Math.fround(y) };
    const target = elementAt(position.clientX, position.clientY);
    if (target) send(target, "pointerrawupdate", RAW, position);
    if (target !== over) {
      const left = over?.isConnected ? chainOf(over) : [];
      const entered = target ? chainOf(target) : [];
      if (left.length) {
        send(over, "pointerout", CROSSING, position, target);
        for (const node of left.filter((n) => !entered.includes(n))) send(node, "pointerleave", ENTER_LEAVE, position, target);
      }
      if (target) {
        send(target, "pointerover", CROSSING, position, left.length ? over : null);
        for (const node of entered.filter((n) => !left.includes(n)).reverse()) {
          send(node, "pointerenter", ENTER_LEAVE, position, left.length ? over : null);
        }
      }
      over = target;
    }
    if (target) send(target, "pointermove", CROSSING, position);
  }

  return { move, reset: () => { over = null; } };
}
