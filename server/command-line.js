// How the project's command lines (server/server.js, bench/soak.js, bench/suite-cpu.js) and the
// browser suite's settings read what a user typed. Every mistake is one line saying what is wrong.
import { parseArgs } from "node:util";

// node:util's parseArgs, strict, except that a value starting with "-" is the value of the option
// before it: `--port -1` is then told that -1 is no port, where parseArgs alone answers in three
// lines that the value is "ambiguous". An option followed by another option has no value. After
// "--" every argument is left as it is.
export function readCommandLine(args, options, { allowPositionals = false } = {}) {
  const known = new Set(Object.entries(options).flatMap(([name, { short }]) => (short ? [`--${name}`, `-${short}`] : [`--${name}`])));
  const joined = [];
  for (let i = 0; i < args.length; i++) {
    if (args[i] === "--") {
      joined.push(...args.slice(i));
      break;
    }
    const name = /^--(.+)$/.exec(args[i])?.[1];
    const next = args[i + 1];
    if (options[name]?.type === "string" && next?.startsWith("-")) {
      if (next === "--" || known.has(next.split("=")[0])) throw new Error(`--${name} needs a value`);
      joined.push(`--${name}=${next}`);
      i++;
    } else {
      joined.push(args[i]);
    }
  }
  return parseArgs({ args: joined, options, allowPositionals, strict: true });
}

// The whole number a text writes ("8080", "1e6"), or NaN: a blank text is no number, not 0.
export function wholeNumber(text) {
  const value = typeof text === "string" && text.trim() !== "" ? Number(text) : NaN;
  return Number.isInteger(value) ? value : NaN;
}
