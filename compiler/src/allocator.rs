//! The allocator of a process that lives for milliseconds. The kernel hands it memory a
//! page at a time, and that costs more than most of what the compiler does with it: on this
//! project's machine a fresh 4 KiB page took ~2 µs, a 2 MiB huge page ~130 µs (zeroing it),
//! so touching few huge pages is what counts. mimalloc keeps a 64 KiB page for each size
//! of object, and spread a one-class compile's 1.3 MB over 2 huge pages, an example's 2 MB
//! over 3. So the first 4 MiB are handed out in order, and never reused: the one-class
//! compile and most examples touch 1 huge page. Past them, and to free what it allocated,
//! mimalloc as before.

use std::alloc::{GlobalAlloc, Layout};
use std::sync::atomic::{AtomicUsize, Ordering};

use mimalloc::MiMalloc;

/// A huge page on x86-64 and most arm64 Linux systems.
const HUGE_PAGE_BYTES: usize = 2 << 20;

/// Two huge pages: a one-class compile allocated 1.3 MB in all, an example 1.9 to 2.5 MB
/// (the kernel backs only the huge pages touched).
const REGION_BYTES: usize = 2 * HUGE_PAGE_BYTES;

/// `region` before the first allocation, and when it could not be mapped.
const UNMAPPED: usize = 0;
const UNAVAILABLE: usize = 1;

/// mimalloc behind a first region handed out in order (see the module's comment).
pub struct ShortRun {
    /// The region's address, or [`UNMAPPED`] / [`UNAVAILABLE`].
    region: AtomicUsize,
    /// Bytes of the region handed out so far.
    used: AtomicUsize,
}

impl ShortRun {
    pub const fn new() -> ShortRun {
        ShortRun { region: AtomicUsize::new(UNMAPPED), used: AtomicUsize::new(0) }
    }

    fn start(&self) -> Option<usize> {
        match self.region.load(Ordering::Acquire) {
            UNMAPPED => self.map(),
            UNAVAILABLE => None,
            start => Some(start),
        }
    }

    /// Maps the region on first use. Threads racing here each map one; the first to
    /// publish its own wins and the others unmap theirs.
    fn map(&self) -> Option<usize> {
        let mapped = map_huge_region().unwrap_or(UNAVAILABLE);
        match self.region.compare_exchange(UNMAPPED, mapped, Ordering::AcqRel, Ordering::Acquire) {
            Ok(_) => (mapped != UNAVAILABLE).then_some(mapped),
            Err(published) => {
                if mapped != UNAVAILABLE {
                    unmap_region(mapped);
                }
                (published != UNAVAILABLE).then_some(published)
            }
        }
    }

    fn owns(&self, ptr: *mut u8) -> bool {
        let start = self.region.load(Ordering::Acquire);
        start > UNAVAILABLE && (start..start + REGION_BYTES).contains(&(ptr as usize))
    }

    /// The next `layout.size()` bytes of the region at `layout.align()`, if they fit.
    fn bump(&self, layout: Layout) -> Option<*mut u8> {
        let start = self.start()?;
        let mut used = self.used.load(Ordering::Relaxed);
        loop {
            let offset = (start + used).checked_next_multiple_of(layout.align())? - start;
            let end = offset.checked_add(layout.size()).filter(|&end| end <= REGION_BYTES)?;
            match self.used.compare_exchange_weak(used, end, Ordering::Relaxed, Ordering::Relaxed) {
                Ok(_) => return Some((start + offset) as *mut u8),
                Err(now) => used = now,
            }
        }
    }

    /// Grows the region's last block where it stands, if the region has the room.
    fn grow_last(&self, ptr: *mut u8, old_size: usize, new_size: usize) -> bool {
        let start = self.region.load(Ordering::Acquire);
        let old_end = ptr as usize - start + old_size;
        let new_end = ptr as usize - start + new_size;
        new_end <= REGION_BYTES
            && self.used.compare_exchange(old_end, new_end, Ordering::Relaxed, Ordering::Relaxed).is_ok()
    }
}

impl Default for ShortRun {
    fn default() -> ShortRun {
        ShortRun::new()
    }
}

// SAFETY: every block is either the region's (disjoint ranges, claimed by compare-exchange,
// within the mapping, at the asked alignment, never handed out twice) or mimalloc's, and
// each is given back to the one that made it (`owns`).
unsafe impl GlobalAlloc for ShortRun {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        match self.bump(layout) {
            Some(ptr) => ptr,
            None => MiMalloc.alloc(layout),
        }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // The region is a fresh mapping whose bytes are never reused: still zero.
        match self.bump(layout) {
            Some(ptr) => ptr,
            None => MiMalloc.alloc_zeroed(layout),
        }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if !self.owns(ptr) {
            MiMalloc.dealloc(ptr, layout);
        }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if !self.owns(ptr) {
            return MiMalloc.realloc(ptr, layout, new_size);
        }
        if new_size <= layout.size() || self.grow_last(ptr, layout.size(), new_size) {
            return ptr;
        }
        // SAFETY: `GlobalAlloc::realloc`'s caller guarantees this layout is valid.
        let new = self.alloc(Layout::from_size_align_unchecked(new_size, layout.align()));
        if !new.is_null() {
            std::ptr::copy_nonoverlapping(ptr, new, layout.size());
        }
        new
    }
}

/// An anonymous mapping of [`REGION_BYTES`], aligned so that the kernel backs it with huge pages.
#[cfg(target_os = "linux")]
fn map_huge_region() -> Option<usize> {
    // SAFETY: a fresh private mapping, trimmed to its aligned middle; nothing else sees it.
    unsafe {
        let length = REGION_BYTES + HUGE_PAGE_BYTES;
        let flags = libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_NORESERVE;
        let mapped = libc::mmap(std::ptr::null_mut(), length, libc::PROT_READ | libc::PROT_WRITE, flags, -1, 0);
        if mapped == libc::MAP_FAILED {
            return None;
        }
        let mapped = mapped as usize;
        let start = mapped.next_multiple_of(HUGE_PAGE_BYTES);
        if start > mapped {
            libc::munmap(mapped as *mut libc::c_void, start - mapped);
        }
        libc::munmap((start + REGION_BYTES) as *mut libc::c_void, mapped + length - start - REGION_BYTES);
        // Without the advice (THP off, or only on request) the region is 4 KiB pages: slower, still right.
        libc::madvise(start as *mut libc::c_void, REGION_BYTES, libc::MADV_HUGEPAGE);
        Some(start)
    }
}

#[cfg(target_os = "linux")]
fn unmap_region(start: usize) {
    // SAFETY: `start` is a region this process mapped and never handed out.
    unsafe {
        libc::munmap(start as *mut libc::c_void, REGION_BYTES);
    }
}

#[cfg(not(target_os = "linux"))]
fn map_huge_region() -> Option<usize> {
    None
}

#[cfg(not(target_os = "linux"))]
fn unmap_region(_start: usize) {}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(size: usize, align: usize) -> Layout {
        Layout::from_size_align(size, align).unwrap()
    }

    #[test]
    fn blocks_are_aligned_disjoint_and_zero_then_spill_to_mimalloc() {
        let heap = ShortRun::new();
        let mut blocks = Vec::new();
        for (i, align) in [1, 8, 16, 64, 4096].into_iter().cycle().take(60).enumerate() {
            let size = 1 + i * 977;
            let ptr = unsafe { heap.alloc_zeroed(layout(size, align)) };
            assert_eq!(ptr as usize % align, 0, "block {i} at {ptr:?} aligned to {align}");
            assert!(unsafe { std::slice::from_raw_parts(ptr, size) }.iter().all(|&b| b == 0), "block {i} zeroed");
            unsafe { ptr.write_bytes(i as u8, size) };
            blocks.push((ptr, size, i as u8));
        }
        for &(ptr, size, fill) in &blocks {
            assert!(unsafe { std::slice::from_raw_parts(ptr, size) }.iter().all(|&b| b == fill), "block {fill} kept its bytes");
        }
        let big = unsafe { heap.alloc(layout(REGION_BYTES, 8)) };
        assert!(!big.is_null() && !heap.owns(big), "a block larger than what is left comes from mimalloc");
        unsafe { heap.dealloc(big, layout(REGION_BYTES, 8)) };
        for (ptr, size, _) in blocks {
            unsafe { heap.dealloc(ptr, layout(size, 1)) };
        }
    }

    #[test]
    fn threads_allocating_at_once_get_blocks_of_their_own() {
        let heap = ShortRun::new();
        let all_written = std::sync::Barrier::new(4);
        std::thread::scope(|scope| {
            for fill in 1..=4u8 {
                let (heap, all_written) = (&heap, &all_written);
                scope.spawn(move || {
                    let blocks: Vec<_> = (0..2000).map(|_| unsafe { heap.alloc(layout(100, 4)) }).collect();
                    for &ptr in &blocks {
                        unsafe { ptr.write_bytes(fill, 100) };
                    }
                    all_written.wait();
                    for &ptr in &blocks {
                        let bytes = unsafe { std::slice::from_raw_parts(ptr, 100) };
                        assert!(bytes.iter().all(|&b| b == fill), "thread {fill}'s block at {ptr:?} was overwritten");
                    }
                });
            }
        });
    }

    #[test]
    fn the_last_block_grows_in_place_and_others_move_with_their_bytes() {
        let heap = ShortRun::new();
        let first = unsafe { heap.alloc(layout(16, 8)) };
        let last = unsafe { heap.alloc(layout(16, 8)) };
        unsafe { first.write_bytes(7, 16) };
        let grown = unsafe { heap.realloc(last, layout(16, 8), 4096) };
        assert_eq!(grown, last, "the last block grows where it is");
        let moved = unsafe { heap.realloc(first, layout(16, 8), 64) };
        assert_ne!(moved, first, "a block with another after it moves");
        assert_eq!(unsafe { std::slice::from_raw_parts(moved, 16) }, &[7; 16]);
        let shrunk = unsafe { heap.realloc(moved, layout(64, 8), 8) };
        assert_eq!(shrunk, moved, "shrinking keeps the block");
        let outside = unsafe { heap.realloc(moved, layout(8, 8), 3 * REGION_BYTES) };
        assert!(!heap.owns(outside) && unsafe { *outside } == 7, "past the region, mimalloc takes the bytes along");
        unsafe { heap.dealloc(outside, layout(3 * REGION_BYTES, 8)) };
    }
}
