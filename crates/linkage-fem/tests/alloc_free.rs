//! The step loop does not allocate: a run's allocation count does not grow with M.
// A counting global allocator needs `unsafe impl GlobalAlloc`; it only forwards to `System`.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use linkage_fem::{Mechanism, SimOptions, Simulator};

struct Counting;

thread_local! {
    // Per thread: the test harness's main thread (and any other) allocates
    // while the test runs (its output capture, timers), and a global counter
    // saw those too: the counts of two identical runs differed by a few
    // ([11, 15]) in about half of the runs. A const-initialized `Cell` needs
    // no lazy allocation, so the allocator may touch it.
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: during thread teardown the slot may be gone; such
    // allocations are not the measured thread's.
    let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
}

fn allocations() -> usize {
    ALLOCS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn run_allocations_do_not_depend_on_step_count() {
    let m = Mechanism::builder()
        .node(1, 0.0, 0.0)
        .node(2, 1.0, 0.0)
        .node(3, 1.0, 3.0)
        .node(4, 3.0, 0.0)
        .node(5, 4.0, 2.0)
        .node(6, 5.0, 4.0)
        .node(7, 6.0, 2.0)
        .ground(1)
        .ground(4)
        .ground(7)
        .crank(1, 2)
        .binary(2, 3)
        .ternary(4, 3, 5)
        .binary(5, 6)
        .binary(7, 6)
        .output(7, 6)
        .build()
        .unwrap();
    let mut counts = Vec::new();
    for steps in [90, 720] {
        let mut sim = Simulator::new(&m, &SimOptions::default().with_steps(steps)).unwrap();
        let before = allocations();
        let c = sim.run();
        counts.push(allocations() - before);
        assert_eq!(c.len(), steps, "a complete cycle: {:?}", c.outcome);
    }
    // Only the output Cycle's vectors (and the final classification) allocate.
    assert_eq!(counts[0], counts[1], "{counts:?}");
    assert!(counts[0] < 20, "{counts:?}");
}
