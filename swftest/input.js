// input.json, Ruffle's input format (ruffle-rs/ruffle tests/input-format/src/format.rs): a list of
// events, each {"type": ...}, split into one batch per tick at each Wait (injector.rs
// InputInjector::next). Each event is checked as serde reads it and given the browser event the web
// player turns into the same PlayerEvent (web/src/lib.rs, web/src/input.rs).

const BUTTONS = ["Left", "Middle", "Right"];
const CURSORS = ["Arrow", "Hand", "IBeam", "Grab"];
const TEXT_CONTROLS = {
  // web/src/input.rs web_to_ruffle_text_control, read backwards: the key that gives each code.
  MoveLeft: { key: "ArrowLeft" }, MoveLeftWord: { key: "ArrowLeft", ctrlKey: true },
  MoveLeftLine: { key: "Home" }, MoveLeftDocument: { key: "Home", ctrlKey: true },
  MoveRight: { key: "ArrowRight" }, MoveRightWord: { key: "ArrowRight", ctrlKey: true },
  MoveRightLine: { key: "End" }, MoveRightDocument: { key: "End", ctrlKey: true },
  SelectLeft: { key: "ArrowLeft", shiftKey: true }, SelectLeftWord: { key: "ArrowLeft", ctrlKey: true, shiftKey: true },
  SelectLeftLine: { key: "Home", shiftKey: true }, SelectLeftDocument: { key: "Home", ctrlKey: true, shiftKey: true },
  SelectRight: { key: "ArrowRight", shiftKey: true }, SelectRightWord: { key: "ArrowRight", ctrlKey: true, shiftKey: true },
  SelectRightLine: { key: "End", shiftKey: true }, SelectRightDocument: { key: "End", ctrlKey: true, shiftKey: true },
  SelectAll: { key: "a", code: "KeyA", ctrlKey: true }, Copy: { key: "c", code: "KeyC", ctrlKey: true },
  Paste: { paste: true }, Cut: { key: "x", code: "KeyX", ctrlKey: true },
  Backspace: { key: "Backspace" }, Enter: { key: "Enter" }, Delete: { key: "Delete" },
};

// tests/framework/src/runner/automation.rs automated_key_to_descriptor: the physical key of a
// character, as a KeyboardEvent.code.
const CHAR_CODES = {
  "!": "Digit1", "@": "Digit2", "#": "Digit3", $: "Digit4", "%": "Digit5", "^": "Digit6", "&": "Digit7", "*": "Digit8",
  "(": "Digit9", ")": "Digit0", "-": "Minus", _: "Minus", "=": "Equal", "+": "Equal", "[": "BracketLeft", "{": "BracketLeft",
  "]": "BracketRight", "}": "BracketRight", "\\": "Backslash", "|": "Backslash", ";": "Semicolon", ":": "Semicolon",
  "'": "Quote", '"': "Quote", ",": "Comma", "<": "Comma", ".": "Period", ">": "Period", "/": "Slash", "?": "Slash",
  "`": "Backquote", "~": "Backquote", " ": "Space",
};
function charCode(ch) {
  if (/^[a-z]$/i.test(ch)) return `Key${ch.toUpperCase()}`;
  if (/^\d$/.test(ch)) return `Digit${ch}`;
  return CHAR_CODES[ch];
}

const STANDARD = 0, LEFT = 1, RIGHT = 2, NUMPAD = 3; // KeyboardEvent.location
const NAMED_KEYS = {
  ArrowDown: ["ArrowDown", "ArrowDown"], ArrowLeft: ["ArrowLeft", "ArrowLeft"], ArrowRight: ["ArrowRight", "ArrowRight"],
  ArrowUp: ["ArrowUp", "ArrowUp"], Backspace: ["Backspace", "Backspace"], CapsLock: ["CapsLock", "CapsLock"],
  Delete: ["Delete", "Delete"], End: ["End", "End"], Enter: ["Enter", "Enter"], Escape: ["Escape", "Escape"],
  F1: ["F1", "F1"], F2: ["F2", "F2"], F3: ["F3", "F3"], F4: ["F4", "F4"], F5: ["F5", "F5"], F6: ["F6", "F6"],
  F7: ["F7", "F7"], F8: ["F8", "F8"], F9: ["F9", "F9"], Home: ["Home", "Home"], Insert: ["Insert", "Insert"],
  LeftAlt: ["Alt", "AltLeft", LEFT], LeftControl: ["Control", "ControlLeft", LEFT], LeftShift: ["Shift", "ShiftLeft", LEFT],
  NumLock: ["NumLock", "NumLock", NUMPAD], NumpadDelete: ["Delete", "NumpadDecimal", NUMPAD],
  NumpadDown: ["ArrowDown", "Numpad2", NUMPAD], NumpadEnd: ["End", "Numpad1", NUMPAD], NumpadHome: ["Home", "Numpad7", NUMPAD],
  NumpadInsert: ["Insert", "Numpad0", NUMPAD], NumpadLeft: ["ArrowLeft", "Numpad4", NUMPAD],
  NumpadPageDown: ["PageDown", "Numpad3", NUMPAD], NumpadPageUp: ["PageUp", "Numpad9", NUMPAD],
  NumpadRight: ["ArrowRight", "Numpad6", NUMPAD], NumpadUp: ["ArrowUp", "Numpad8", NUMPAD],
  PageDown: ["PageDown", "PageDown"], PageUp: ["PageUp", "PageUp"], Pause: ["Pause", "Pause"],
  RightControl: ["Control", "ControlRight", RIGHT], RightShift: ["Shift", "ShiftRight", RIGHT],
  ScrollLock: ["ScrollLock", "ScrollLock"], Space: [" ", "Space"], Tab: ["Tab", "Tab"], Unknown: ["Unidentified", ""],
};

class InputProblem extends Error {}

// {key, code, location} of a KeyboardEvent for an AutomatedKey ("ArrowUp" or {"Char": "a"}).
function webKey(key, where) {
  if (typeof key === "string" && NAMED_KEYS[key]) {
    const [name, code, location = STANDARD] = NAMED_KEYS[key];
    return { key: name, code, location };
  }
  if (key && typeof key === "object" && Object.keys(key).length === 1) {
    const [kind, ch] = Object.entries(key)[0];
    if ((kind === "Char" || kind === "Numpad") && typeof ch === "string" && [...ch].length === 1) {
      const code = kind === "Numpad" && /^\d$/.test(ch) ? `Numpad${ch}` : charCode(ch);
      // automation.rs: a character it has no physical key for is todo!() there, a panic.
      if (!code) throw new InputProblem(`${where}: Key ${ch} is unmapped in Ruffle's runner`);
      return { key: ch, code, location: kind === "Numpad" ? NUMPAD : STANDARD };
    }
  }
  throw new InputProblem(`${where}: ${JSON.stringify(key)} is not a key of the input format`);
}

function isPosition(pos) {
  return Array.isArray(pos) && pos.length === 2 && pos.every((n) => typeof n === "number");
}

// What the web player makes of one keydown besides the KeyDown (web/src/lib.rs keydown handler).
function webExtra({ key, code }, ctrlKey) {
  const single = [...key].length === 1;
  if (ctrlKey && ["KeyA", "KeyC", "KeyV", "KeyX"].includes(code)) return null;
  if (single) return ctrlKey ? null : { type: "TextInput", codepoint: key };
  const control = { Enter: "Enter", Delete: "Delete", Backspace: "Backspace", ArrowLeft: "MoveLeft", ArrowRight: "MoveRight", Home: "MoveLeftLine", End: "MoveRightLine" }[key];
  return control ? { type: "TextControl", code: control } : null;
}

// Reads input.json's text: {batches, unsupported} where unsupported names what the web player has
// no way to take (the test is then skipped), or throws an Error of one line.
export function readInput(text) {
  let events;
  try {
    events = JSON.parse(text);
  } catch (error) {
    throw new Error(`input.json is not JSON: ${error.message}`);
  }
  if (!Array.isArray(events)) throw new Error("input.json must be a list of events");
  const batches = [[]];
  const unsupported = new Set();
  const held = { ctrlKey: false };
  try {
    for (let i = 0; i < events.length; i++) {
      const event = events[i];
      const where = `input.json event ${i + 1}`;
      const type = event?.type;
      const batch = batches[batches.length - 1];
      switch (type) {
        case "Wait":
          batches.push([]);
          break;
        case "MouseMove":
          if (!isPosition(event.pos)) throw new InputProblem(`${where}: MouseMove needs pos [x, y]`);
          if (event.assert_cursor != null && !CURSORS.includes(event.assert_cursor)) throw new InputProblem(`${where}: unknown cursor ${JSON.stringify(event.assert_cursor)}`);
          batch.push({ type, pos: event.pos, assert_cursor: event.assert_cursor ?? null });
          break;
        case "MouseDown":
        case "MouseUp":
          if (!isPosition(event.pos)) throw new InputProblem(`${where}: ${type} needs pos [x, y]`);
          if (!BUTTONS.includes(event.btn)) throw new InputProblem(`${where}: ${type} needs btn "Left", "Middle" or "Right"`);
          if (type === "MouseDown" && event.assert_handled != null) unsupported.add("MouseDown.assert_handled (the web player does not say whether it handled a press)");
          batch.push({ type, pos: event.pos, btn: event.btn });
          break;
        case "MouseWheel": {
          const lines = typeof event.lines === "number", pixels = typeof event.pixels === "number";
          // automation.rs: "MouseWheel: expected only one of 'lines' or 'pixels'" (a panic there).
          if (lines === pixels) throw new InputProblem(`${where}: MouseWheel: expected only one of 'lines' or 'pixels'`);
          batch.push({ type, lines: lines ? event.lines : null, pixels: pixels ? event.pixels : null });
          break;
        }
        case "KeyDown":
        case "KeyUp": {
          const web = webKey(event.key, where);
          if (typeof event.key === "string" && event.key.endsWith("Control")) held.ctrlKey = type === "KeyDown";
          batch.push({ type, key: typeof event.key === "string" ? event.key : null, web });
          if (type === "KeyDown") {
            // The web player's keydown also types the key's character (or its text control): an
            // event of input.json that does the same right after it is that same keydown.
            // A TextInput right after a key the web player's keydown types no character for (Tab,
            // Escape, Enter: a browser types none for them) is not sent: the page could send it
            // only as a keydown of another key.
            const extra = webExtra(web, held.ctrlKey);
            const following = events[i + 1];
            if (extra && following?.type === extra.type && (following.codepoint ?? following.code) === (extra.codepoint ?? extra.code)) i++;
            else if (extra?.type === "TextInput" && following?.type === "TextInput") {
              // Another character from the same key (a shifted one): the browser's key is that character.
              web.key = following.codepoint;
              i++;
            } else if (extra?.type !== "TextInput" && following?.type === "TextInput") i++;
          }
          break;
        }
        case "TextInput":
          if (typeof event.codepoint !== "string" || [...event.codepoint].length !== 1) throw new InputProblem(`${where}: TextInput needs one character as codepoint`);
          batch.push({ type, web: { key: event.codepoint, code: "" } });
          break;
        case "TextControl": {
          const web = TEXT_CONTROLS[event.code];
          if (!web) throw new InputProblem(`${where}: unknown text control code ${JSON.stringify(event.code)}`);
          const { ctrlKey = false, shiftKey = false, ...key } = web;
          batch.push({ type, web: { code: "", ...key, modifiers: { ctrlKey, shiftKey } } });
          break;
        }
        case "SetClipboardText":
          if (typeof event.text !== "string") throw new InputProblem(`${where}: SetClipboardText needs text`);
          batch.push({ type, text: event.text });
          break;
        case "FocusGained":
        case "FocusLost":
          batch.push({ type });
          break;
        case "ImePreedit":
        case "ImeCommit":
          unsupported.add(`${type} (the web player takes IME text only from the browser's own composition)`);
          break;
        default:
          throw new InputProblem(`${where}: unknown variant ${JSON.stringify(type)}`);
      }
    }
  } catch (error) {
    if (error instanceof InputProblem) throw new Error(error.message);
    throw error;
  }
  return { batches, unsupported: [...unsupported] };
}
