//! The targets' counting allocator and the allocation cap it enforces.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// An input may make the code hold this multiple of its own size at once...
pub const ALLOCATION_FACTOR: usize = 64;
/// ...plus this many bytes.
pub const ALLOCATION_SLACK: usize = 1 << 20;

/// Bytes allocated and not yet freed, and the most at any time since [`reset_peak`].
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

/// The targets' global allocator: the system's, counting live bytes.
pub struct Counting;

// SAFETY: every call is forwarded unchanged to the system allocator; the
// counters only observe sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            let live = LIVE.fetch_add(new_size, Ordering::Relaxed) + new_size;
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }
}

/// Runs `check` on `input` and fails if it allocated more than
/// [`ALLOCATION_FACTOR`] × the input's size + [`ALLOCATION_SLACK`] at once
/// (only meaningful with [`Counting`] as the global allocator).
pub fn within_allocation_cap(input: &[u8], check: impl FnOnce(&[u8])) {
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    check(input);
    let used = PEAK.load(Ordering::Relaxed).saturating_sub(base);
    let cap = ALLOCATION_FACTOR * input.len() + ALLOCATION_SLACK;
    assert!(
        used <= cap,
        "{used} bytes allocated for an input of {} bytes",
        input.len()
    );
}
