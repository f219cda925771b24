//! Room for deep recursion. The parser, the typer and the code generator all recurse in
//! proportion to nesting, and a debug build spends ~12 KB of stack a level: so the compiler
//! runs on a thread with a large stack, and anything that needs it (a test calling the
//! parser directly) gets such a thread for itself. `as2c` makes its main thread one
//! ([`deepen_main_thread`]): a thread of its own (its stack, a heap of the allocator's own,
//! one more huge page touched) cost a tenth of a one-class compile.

use std::cell::Cell;

/// Enough for the parser's deepest accepted nesting in a debug build, with room to spare.
const DEEP_STACK_BYTES: usize = 64 << 20;

thread_local! {
    static ON_DEEP_STACK: Cell<bool> = const { Cell::new(false) };
}

/// Lets the calling thread, which must be the process's main thread, grow its stack to
/// [`DEEP_STACK_BYTES`], and marks it deep. Linux grows the main thread's stack on demand,
/// up to the soft `RLIMIT_STACK` as it is at each growth (8 MiB by default), and leaves
/// room for at least 128 MiB below it; so raising that limit is enough. False where the
/// limit cannot be raised (a lower hard limit, another system): compiles then take a
/// thread of their own as before.
pub fn deepen_main_thread() -> bool {
    if !raise_stack_limit() {
        return false;
    }
    ON_DEEP_STACK.with(|flag| flag.set(true));
    true
}

#[cfg(target_os = "linux")]
fn raise_stack_limit() -> bool {
    let mut limit = libc::rlimit { rlim_cur: 0, rlim_max: 0 };
    // SAFETY: getrlimit and setrlimit read and write only `limit`.
    unsafe {
        if libc::getrlimit(libc::RLIMIT_STACK, &mut limit) != 0 {
            return false;
        }
        let wanted = DEEP_STACK_BYTES as libc::rlim_t;
        if limit.rlim_cur == libc::RLIM_INFINITY || limit.rlim_cur >= wanted {
            return true;
        }
        if limit.rlim_max != libc::RLIM_INFINITY && limit.rlim_max < wanted {
            return false;
        }
        limit.rlim_cur = wanted;
        libc::setrlimit(libc::RLIMIT_STACK, &limit) == 0
    }
}

#[cfg(not(target_os = "linux"))]
fn raise_stack_limit() -> bool {
    false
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
