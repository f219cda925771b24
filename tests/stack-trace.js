// What no command may print, for the tests that run commands as a user does (tests/ant/, tests/unit/).
import assert from "node:assert/strict";

// A Java or Node stack trace: "\tat org.apache..." or "    at file:///...:12:3".
const STACK_TRACE = /^\s+at \S+.*(\(.*\)|:\d+:\d+)$|^Exception in thread|^\S+Exception: /m;

export function assertNoStackTrace(output, what) {
  const trace = STACK_TRACE.exec(output);
  assert.equal(trace, null, `${what} printed a stack trace:\n${output}`);
}
