//! The one place the compiler uses more than one core: independent pieces of work (one
//! class's action block each) spread over worker threads, results kept in input order, so
//! the output is the same whatever the number of threads or the order work finishes in.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use crate::stack;

/// Items a worker thread must have to be worth starting: a thread (its deep stack, a heap
/// of the allocator's own) costs about as much as generating a few classes.
const ITEMS_PER_THREAD: usize = 8;

/// How many threads to spread work over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Threads {
    /// This many, at most one an item (`AS2C_THREADS`, tests).
    Exactly(usize),
    /// One a core, and no more than one for each [`ITEMS_PER_THREAD`] items.
    PerCore,
}

impl Threads {
    /// `AS2C_THREADS` when set to a positive number, else one a core.
    pub fn from_env() -> Threads {
        match std::env::var("AS2C_THREADS").ok().and_then(|n| n.parse().ok()) {
            Some(n) if n > 0 => Threads::Exactly(n),
            _ => Threads::PerCore,
        }
    }

    /// The threads to use for `items` pieces of work (the cores are asked only when the
    /// work is worth more than one).
    fn for_items(self, items: usize) -> usize {
        match self {
            Threads::Exactly(n) => n.min(items),
            Threads::PerCore if items < 2 * ITEMS_PER_THREAD => 1,
            Threads::PerCore => {
                let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
                cores.min(items / ITEMS_PER_THREAD)
            }
        }
    }
}

/// `items.iter().map(work).collect()`, on up to `threads` threads. Each thread takes the
/// next unclaimed item; every result lands at its item's index.
pub fn map_in_order<T: Sync, R: Send>(items: &[T], threads: Threads, work: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = threads.for_items(items.len());
    if threads <= 1 {
        return items.iter().map(work).collect();
    }
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<R>>> = Mutex::new(items.iter().map(|_| None).collect());
    let run = || loop {
        let i = next.fetch_add(1, Ordering::Relaxed);
        let Some(item) = items.get(i) else { return };
        let result = work(item);
        results.lock().expect("a worker panicked")[i] = Some(result);
    };
    std::thread::scope(|scope| {
        let helpers: Vec<_> = (1..threads).map(|_| stack::spawn_deep(scope, run)).collect();
        run();
        for helper in helpers {
            if let Err(panic) = helper.join() {
                std::panic::resume_unwind(panic);
            }
        }
    });
    results.into_inner().expect("a worker panicked").into_iter().map(|r| r.expect("every item was done")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_keep_the_order_of_the_items_whatever_the_threads() {
        let items: Vec<u64> = (0..200).collect();
        // Uneven work, so that items finish out of order.
        let work = |&n: &u64| (0..(n % 7) * 1000).fold(n, |a, b| a.wrapping_mul(31).wrapping_add(b));
        let expected: Vec<u64> = items.iter().map(work).collect();
        for threads in [1, 2, 3, 8] {
            assert_eq!(map_in_order(&items, Threads::Exactly(threads), work), expected, "{threads} threads");
        }
    }

    #[test]
    fn a_few_items_take_one_thread_unless_more_are_asked_for() {
        assert_eq!(Threads::PerCore.for_items(0), 1);
        assert_eq!(Threads::PerCore.for_items(2 * ITEMS_PER_THREAD - 1), 1);
        assert!(Threads::PerCore.for_items(2 * ITEMS_PER_THREAD) <= 2);
        assert_eq!(Threads::Exactly(4).for_items(2), 2);
        assert_eq!(Threads::Exactly(4).for_items(100), 4);
    }
}
