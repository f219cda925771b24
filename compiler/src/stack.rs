//! Room for deep recursion. The parser, the typer and the code generator all recurse in
//! proportion to nesting, and a debug build spends ~12 KB of stack a level: so the compiler
//! runs on one thread with a large stack, and anything that needs it (a test calling the
//! parser directly) gets such a thread for itself.

use std::cell::Cell;

/// Enough for the parser's deepest accepted nesting in a debug build, with room to spare.
const DEEP_STACK_BYTES: usize = 64 << 20;

thread_local! {
    static ON_DEEP_STACK: Cell<bool> = const { Cell::new(false) };
}

/// Runs `work` on a deep stack: right here when this thread already is one, else on a new
/// thread that is (one thread for a whole compile, not one per file).
pub fn deep<R: Send>(work: impl FnOnce() -> R + Send) -> R {
    if ON_DEEP_STACK.with(Cell::get) {
        return work();
    }
    std::thread::scope(|scope| match spawn_deep(scope, work).join() {
        Ok(result) => result,
        // A panic is a bug: let it surface as one, not as a wrong answer.
        Err(panic) => std::panic::resume_unwind(panic),
    })
}

/// A scoped thread with a deep stack, running `work` (the compiler's thread, and the
/// workers of [`crate::parallel`]).
pub fn spawn_deep<'scope, R: Send + 'scope>(
    scope: &'scope std::thread::Scope<'scope, '_>,
    work: impl FnOnce() -> R + Send + 'scope,
) -> std::thread::ScopedJoinHandle<'scope, R> {
    std::thread::Builder::new()
        .stack_size(DEEP_STACK_BYTES)
        .spawn_scoped(scope, || {
            ON_DEEP_STACK.with(|flag| flag.set(true));
            work()
        })
        .expect("cannot start a compiler thread")
}
