//! `as2c`: MTASC's command line. Exit codes: 0 success, 1 compile error, 2 bad usage.

use std::process::ExitCode;

use as2c::options::{usage, Options};

// The compiler allocates many small, short-lived values (tokens, tree nodes, action
// items): mimalloc serves them in a fraction of the system allocator's time, once the
// first 4 MiB, handed out in order, are used up (allocator.rs).
#[global_allocator]
static ALLOCATOR: as2c::allocator::ShortRun = as2c::allocator::ShortRun::new();

/// mimalloc's defaults suit a program that runs for hours; `as2c` runs for milliseconds,
/// and a compile that outgrows its first 4 MiB takes the rest from mimalloc. Its first
/// arena is 1 GiB, whose 2 MiB of page descriptors it zeroes (a huge page of their own,
/// before any object is placed); at 32 MiB, its smallest, they take a few KiB beside the
/// first objects (more arenas follow as a large job needs them). And it hands freed memory
/// back to the system a second later or at exit, which only costs a process about to end.
/// The options must be set before mimalloc's first allocation, which may come before
/// `main`: hence a constructor.
#[cfg(target_os = "linux")]
#[used]
#[link_section = ".init_array"]
static CONFIGURE_ALLOCATOR: extern "C" fn() = {
    // `mi_option_t` values of mimalloc 3's mimalloc.h (libmimalloc-sys 0.1.49).
    const PURGE_DELAY: i32 = 15;
    const ARENA_RESERVE: i32 = 23;
    extern "C" {
        fn mi_option_set(option: i32, value: std::ffi::c_long);
    }
    extern "C" fn configure() {
        // SAFETY: sets two entries of mimalloc's option table, before any other thread exists.
        unsafe {
            mi_option_set(ARENA_RESERVE, 32 << 10); // KiB
            mi_option_set(PURGE_DELAY, -1); // never
        }
    }
    configure
};

fn main() -> ExitCode {
    // The compile runs right here rather than on a thread of its own (see stack.rs).
    as2c::stack::deepen_main_thread();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let options = match Options::parse(&args) {
        Ok(options) => options,
        Err(e) => {
            eprintln!("as2c: {e}");
            eprint!("{}", usage());
            return ExitCode::from(2);
        }
    };
    if options.help {
        print!("{}", usage());
        return ExitCode::SUCCESS;
    }
    if options.files.is_empty() && options.packs.is_empty() && options.timelines.is_empty() && options.output_path().is_none() {
        eprint!("{}", usage());
        return ExitCode::from(2);
    }
    // A panic is a bug in as2c: say so in one line, without a backtrace, and fail.
    std::panic::set_hook(Box::new(|info| {
        let place = info.location().map(|l| format!(" ({}:{})", l.file(), l.line())).unwrap_or_default();
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        eprintln!("as2c: internal error, please report it: {message}{place}");
    }));
    std::panic::catch_unwind(|| run(&options)).unwrap_or(ExitCode::from(1))
}

fn run(options: &Options) -> ExitCode {
    let (result, built) = as2c::compile_keeping(options);
    // The process ends now: its memory goes back whole, without freeing each tree.
    std::mem::forget(built);
    match result {
        Ok(output) => {
            for warning in &output.warnings {
                eprintln!("{warning}");
            }
            for line in &output.verbose {
                println!("{line}");
            }
            if output.written.is_none() {
                eprintln!("as2c: no -swf or -out given: classes checked, no SWF written");
            }
            ExitCode::SUCCESS
        }
        Err(error) => {
            for line in &error.verbose {
                println!("{line}");
            }
            for warning in &error.warnings {
                eprintln!("{warning}");
            }
            eprintln!("{}", error.message);
            ExitCode::from(1)
        }
    }
}
