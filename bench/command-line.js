// A benchmark's command line: read as the server's is (server/command-line.js), with --help; a
// mistake is one line naming the script, then the usage, and exit status 2.
//   const { values, positionals, usage } = benchCommandLine("bench/x.js", USAGE, { runs: {...} });
//   usage("what is wrong")   (for the checks a script makes of the values itself)
import { readCommandLine } from "../server/command-line.js";

export function benchCommandLine(script, usageText, options, settings) {
  const usage = (problem) => {
    console.error(`${script}: ${problem}\n${usageText}`);
    process.exit(2);
  };
  let parsed;
  try {
    parsed = readCommandLine(process.argv.slice(2), { ...options, help: { type: "boolean", short: "h" } }, settings);
  } catch (error) {
    usage(error.message);
  }
  if (parsed.values.help) {
    console.log(usageText);
    process.exit(0);
  }
  return { values: parsed.values, positionals: parsed.positionals, usage };
}
