// node swftest/differences.js TITLE RESULTS.json... > docs/ruffle-web-differences.md
// The tests Ruffle's runner expects to pass (no known_failure, not ignored) that failed on the web
// player, from the --results files of ./ch14 swf-test runs, each with its first difference; then
// the known failures that now pass. Markdown, one table per results file.
import fs from "node:fs";

const [title, ...files] = process.argv.slice(2);
if (!title || !files.length) {
  console.error("usage: node swftest/differences.js TITLE RESULTS.json...");
  process.exit(2);
}

const cell = (text) => String(text ?? "").replace(/\|/g, "\\|").replace(/\s+/g, " ").slice(0, 300);

console.log(`# ${title}\n`);
for (const file of files) {
  const results = JSON.parse(fs.readFileSync(file, "utf8"));
  const entries = Object.entries(results).sort(([a], [b]) => (a < b ? -1 : 1));
  const failed = entries.filter(([, r]) => r.outcome.startsWith("failed"));
  const nowPass = entries.filter(([, r]) => r.outcome === "now passes");
  const suite = entries[0]?.[0].split("/")[0] ?? file;
  console.log(`## ${suite}: ${failed.length} of ${entries.length} tests fail on the web player\n`);
  console.log("| test | kind | first difference |\n| --- | --- | --- |");
  for (const [name, r] of failed) console.log(`| \`${name}\` | ${r.outcome.replace("failed: ", "")} | ${cell(r.message)} |`);
  if (nowPass.length) {
    console.log(`\nKnown failures of Ruffle's runner that pass on the web player (${nowPass.length}):\n`);
    for (const [name] of nowPass) console.log(`- \`${name}\``);
  }
  console.log("");
}
