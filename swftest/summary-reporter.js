// The run's last line, `swf-test: N passed, N failed, N known failures, N now pass, N skipped`,
// after one line per failure and the failures by kind and the skips by reason; and, when
// SWFTEST_SETTINGS names a results file (--results, --compare), each test's outcome, first
// message, duration and output as JSON.
import fs from "node:fs";

export default class SummaryReporter {
  constructor() {
    this.settings = JSON.parse(process.env.SWFTEST_SETTINGS || "{}");
    this.outcomes = new Map();
  }

  printsToStdio() {
    return false;
  }

  onTestEnd(test, result) {
    const verdict = [...result.annotations, ...test.annotations].filter((a) => a.type === "swf-test").map((a) => a.description).pop();
    let outcome;
    if (result.status === "skipped") outcome = "skipped";
    else if (result.status === "passed") outcome = verdict === "known failure" ? "known failure" : "passed";
    else if (verdict === "now passes") outcome = "now passes";
    else if (result.status === "timedOut") outcome = "failed: error";
    else outcome = verdict?.startsWith("failed") ? verdict : "failed: error";
    const reason = result.status === "skipped"
      ? [...result.annotations, ...test.annotations].find((a) => a.type === "skip")?.description ?? "skipped"
      : null;
    const kept = result.attachments.find((a) => a.name === "output")?.path;
    const output = kept && fs.existsSync(kept) ? fs.readFileSync(kept, "utf8") : null;
    const message = result.errors.map((e) => e.message ?? String(e.value)).join("\n")
      .replace(/\u001b\[[0-9;]*m/g, "").split("\n")[0].replace(/^Error: /, "") || null;
    this.outcomes.set(test.title, { outcome, reason, message, durationMs: result.duration, output });
  }

  onEnd() {
    const counts = { passed: 0, failed: 0, "known failure": 0, "now passes": 0, skipped: 0 };
    const kinds = new Map();
    const reasons = new Map();
    for (const { outcome, reason } of this.outcomes.values()) {
      if (outcome.startsWith("failed")) {
        counts.failed++;
        const kind = outcome.slice("failed: ".length);
        kinds.set(kind, (kinds.get(kind) ?? 0) + 1);
      } else counts[outcome]++;
      if (reason) {
        // The reason's head, before its explanation, groups the skips.
        const head = reason.split(":")[0];
        reasons.set(head, (reasons.get(head) ?? 0) + 1);
      }
    }
    const lines = [];
    // Each failure in one line: the test's name and what is wrong.
    for (const [title, { outcome, message }] of this.outcomes) {
      if (outcome.startsWith("failed") || outcome === "now passes") lines.push(`  ${outcome === "now passes" ? "NOW PASSES" : "FAILED"} ${title}: ${message ?? outcome}`);
    }
    if (kinds.size) lines.push(`  failed: ${[...kinds].map(([k, n]) => `${n} ${k}`).join(", ")}`);
    for (const [reason, n] of [...reasons].sort((a, b) => b[1] - a[1])) lines.push(`  skipped ${n}: ${reason}`);
    if (lines.length) console.log(lines.join("\n"));
    console.log(`swf-test: ${counts.passed} passed, ${counts.failed} failed, ${counts["known failure"]} known failures, ` +
      `${counts["now passes"]} now pass, ${counts.skipped} skipped`);
    if (this.settings.resultsFile) {
      fs.writeFileSync(this.settings.resultsFile, JSON.stringify(Object.fromEntries(this.outcomes), null, 1));
    }
  }
}
