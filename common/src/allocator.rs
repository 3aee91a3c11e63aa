//! The allocator of every stage's binary: the system's, except that an allocation
//! the system refuses ends the run with one line, `error: not enough memory ...`,
//! and exit code 1, as every other failure of the system does, instead of Rust's
//! default of printing its own words and aborting (exit 134, and a core dump where
//! they are kept). A big allocation that can be foreseen (the image and its
//! buffers) is tried first with `try_reserve`, within [`fallibly`], and its
//! refusal told in the course's own words; this catches the others, such as a
//! model file that holds more triangles than the memory.
//!
//! The one place of the stages' code where `unsafe` is allowed: `GlobalAlloc` is an
//! unsafe trait, and each method only hands the system allocator's answer on.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::io::Write;

thread_local! {
    /// Whether this thread is making an allocation that may fail ([`fallibly`]):
    /// then a refusal is handed back, as `try_reserve` expects. A constant
    /// initialiser and no destructor: reading it allocates nothing.
    static FALLIBLE: Cell<bool> = const { Cell::new(false) };
}

/// Runs `reserve` (a `try_reserve` of the caller's) with refusals handed back to
/// it rather than ending the run: for the allocations the course checks itself,
/// to say what could not be had.
pub fn fallibly<T>(reserve: impl FnOnce() -> T) -> T {
    let before = FALLIBLE.with(|fallible| fallible.replace(true));
    let result = reserve();
    FALLIBLE.with(|fallible| fallible.set(before));
    result
}

/// The system allocator, with a refusal reported as a failure of the system.
/// A stage's `main.rs` installs it:
/// `#[global_allocator] static ALLOCATOR: common::allocator::Reporting = common::allocator::Reporting;`
pub struct Reporting;

// SAFETY: every method calls `System`'s with the caller's own arguments, whose
// contracts are the same, and returns its pointer unchanged; a null pointer is
// never returned, since the process ends first.
unsafe impl GlobalAlloc for Reporting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as above.
        checked(unsafe { System.alloc(layout) }, layout.size())
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as above.
        checked(unsafe { System.alloc_zeroed(layout) }, layout.size())
    }

    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(pointer, layout) }
    }

    unsafe fn realloc(
        &self,
        pointer: *mut u8,
        layout: Layout,
        size: usize,
    ) -> *mut u8 {
        // SAFETY: as above.
        checked(unsafe { System.realloc(pointer, layout, size) }, size)
    }
}

/// `pointer`, unless it is null outside [`fallibly`]: then the run ends, saying how
/// much was asked.
fn checked(pointer: *mut u8, size: usize) -> *mut u8 {
    if pointer.is_null() && !FALLIBLE.with(Cell::get) {
        out_of_memory(size);
    }
    pointer
}

/// Says that `size` bytes could not be had, and ends the process with exit code 1.
/// Nothing here allocates: the number is written into a buffer on the stack.
fn out_of_memory(size: usize) -> ! {
    let mut digits = [0u8; 20];
    let mut at = digits.len();
    let mut rest = size;
    loop {
        at -= 1;
        digits[at] = b'0' + (rest % 10) as u8;
        rest /= 10;
        if rest == 0 {
            break;
        }
    }
    let mut err = std::io::stderr();
    let _ = err.write_all(b"error: not enough memory (the system refused ");
    let _ = err.write_all(&digits[at..]);
    let _ = err.write_all(b" bytes)\n");
    std::process::exit(1)
}
