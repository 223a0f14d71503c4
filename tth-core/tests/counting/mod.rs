//! A global allocator that counts each thread's allocations and forwards them to the system
//! allocator, for the tests that check that a step allocates nothing (the engine's and, by
//! including this file, the Q-learner's). Counting per thread keeps the test harness's own
//! threads out of the count.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    // A `const` initialiser and a type without a destructor: reading it never allocates, so
    // the allocator may use it.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// The workspace denies unsafe code; this test opts out for the one thing that needs it, an
// allocator that only counts and forwards to the system allocator.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The allocations `f` makes on this thread.
pub fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}
