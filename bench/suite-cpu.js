// Where the browser suite's CPU goes: runs `npx playwright test` (with any arguments given after
// `--`) while it samples every process four times a second, then prints the run's wall time, the
// machine's busy CPU time over it, and the CPU time of each kind of process (Chromium's renderers,
// browser, GPU and network processes; Playwright's Node processes; the test server). A benchmark,
// not a test: it prints figures, the median of --runs runs. Linux only (it reads /proc).
// `node bench/suite-cpu.js --help` gives its usage.
//
// A process's CPU time after its last sample is not seen (it ended in between), so the kinds add up
// to a little less than the machine's busy time; "not attributed" is the rest, other work included.
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { wholeNumber } from "../server/command-line.js";
import { benchCommandLine } from "./command-line.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const SAMPLE_MS = 250;
const TICKS_PER_SECOND = 100; // USER_HZ, 100 on Linux
const ZYGOTE = "Chromium zygote";

const USAGE = "usage: node bench/suite-cpu.js [--runs N] [-- <playwright test arguments>]";

const { values, positionals, usage } = benchCommandLine("bench/suite-cpu.js", USAGE, { runs: { type: "string", default: "1" } }, { allowPositionals: true });
const runs = wholeNumber(values.runs);
if (!(runs >= 1 && runs <= 20)) usage(`--runs must be a whole number from 1 to 20, not ${JSON.stringify(values.runs)}`);
if (os.platform() !== "linux" || !fs.existsSync("/proc/stat")) usage("it reads /proc, so it runs on Linux only");

// The kind of a process, from its command line.
function kindOf(commandLine) {
  if (commandLine === "") return "kernel threads";
  const program = commandLine.split(" ")[0];
  // Chromium starts its helper processes as /proc/self/exe --type=...
  if (/chrom/.test(program) || (program === "/proc/self/exe" && /--type=/.test(commandLine))) {
    const type = /--type=([\w-]+)/.exec(commandLine)?.[1] ?? "browser";
    const service = /--utility-sub-type=[\w.]*?(\w+)(?:\s|$)/.exec(commandLine)?.[1];
    return `Chromium ${type}${service ? ` (${service})` : ""}`;
  }
  if (/server\/server\.js/.test(commandLine)) return "test server (Node)";
  if (/playwright/.test(commandLine)) return "Playwright (Node)";
  return null;
}

function readText(file) {
  try { return fs.readFileSync(file, "utf8"); } catch { return null; }
}

// Seconds of CPU of one process so far (user + system), or null when it has ended.
function cpuOf(pid) {
  const stat = readText(`/proc/${pid}/stat`);
  if (!stat) return null;
  const fields = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
  return (Number(fields[11]) + Number(fields[12])) / TICKS_PER_SECOND;
}

function machineBusySeconds() {
  const [user, nice, system, , , irq, softirq, steal] = readText("/proc/stat").split("\n")[0].trim().split(/\s+/).slice(1).map(Number);
  return (user + nice + system + irq + softirq + steal) / TICKS_PER_SECOND;
}

function runOnce(playwrightArgs) {
  return new Promise((resolve) => {
    const seen = new Map(); // pid → { kind, first, last }
    const sample = () => {
      for (const pid of fs.readdirSync("/proc")) {
        if (!/^\d+$/.test(pid)) continue;
        const known = seen.get(pid);
        if (known === undefined) {
          const kind = kindOf((readText(`/proc/${pid}/cmdline`) ?? "").replaceAll("\0", " "));
          const cpu = kind && cpuOf(pid);
          // A process already running when the run began counts from then; kinds it does not know, never.
          seen.set(pid, kind && cpu !== null ? { kind, first: cpu, last: cpu } : null);
        } else if (known) {
          known.last = cpuOf(pid) ?? known.last;
          // A renderer is forked from the zygote and renames itself after: ask again until it has.
          if (known.kind === ZYGOTE) known.kind = kindOf((readText(`/proc/${pid}/cmdline`) ?? "").replaceAll("\0", " ")) ?? ZYGOTE;
        }
      }
    };
    sample();
    const busyBefore = machineBusySeconds();
    const ownBefore = process.cpuUsage();
    const started = performance.now();
    const child = spawn("npx", ["playwright", "test", ...playwrightArgs], { cwd: ROOT, stdio: ["ignore", "pipe", "inherit"] });
    let summary = "";
    child.stdout.on("data", (chunk) => {
      for (const line of chunk.toString().split("\n")) if (/^\s+\d+ (passed|failed|skipped|flaky)/.test(line)) summary += `${line.trim()}; `;
    });
    const timer = setInterval(sample, SAMPLE_MS);
    child.on("close", (code) => {
      clearInterval(timer);
      sample();
      const byKind = new Map();
      for (const entry of seen.values()) if (entry) byKind.set(entry.kind, (byKind.get(entry.kind) ?? 0) + entry.last - entry.first);
      const own = process.cpuUsage(ownBefore);
      byKind.set("this benchmark's sampling", (own.user + own.system) / 1e6);
      resolve({ code, summary, wall: (performance.now() - started) / 1000, busy: machineBusySeconds() - busyBefore, byKind });
    });
  });
}

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const results = [];
for (let run = 1; run <= runs; run++) {
  const result = await runOnce(positionals);
  results.push(result);
  console.log(`run ${run}: ${result.wall.toFixed(1)} s wall, ${result.busy.toFixed(1)} s of machine CPU (${(result.busy / result.wall).toFixed(2)} cores busy); ${result.summary || "no test summary"}`);
  if (result.code !== 0) {
    console.error(`bench/suite-cpu.js: the suite failed (exit ${result.code}) in run ${run}; its figures are not a measure`);
    process.exit(1);
  }
}

const kinds = [...new Set(results.flatMap((result) => [...result.byKind.keys()]))];
const rows = kinds.map((kind) => [kind, median(results.map((result) => result.byKind.get(kind) ?? 0))])
  .filter(([, seconds]) => seconds >= 0.5)
  .sort((a, b) => b[1] - a[1]);
const busy = median(results.map((result) => result.busy));
const attributed = rows.reduce((sum, [, seconds]) => sum + seconds, 0);
console.log(`\nmedian of ${runs} run${runs > 1 ? "s" : ""}: ${median(results.map((result) => result.wall)).toFixed(1)} s wall, ${busy.toFixed(1)} s of machine CPU`);
for (const [kind, seconds] of [...rows, ["not attributed", busy - attributed]]) {
  console.log(`${seconds.toFixed(1).padStart(8)} s  ${(100 * seconds / busy).toFixed(0).padStart(3)} %  ${kind}`);
}
