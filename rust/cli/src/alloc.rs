//! Tuning of glibc's allocator for big conversions.
//!
//! glibc gives each allocation above its mmap threshold (128 KiB, rising as such blocks are
//! freed) a mapping of its own and unmaps it when freed. A conversion makes and drops tens of
//! such buffers in turn (model lists, mesh scratch, vertex arrays), so each would fault in
//! fresh zeroed pages again. Keeping them in the heap lets the next step reuse pages already
//! touched: on the benchmark sphere that is a fifth of the page faults and a tenth of the time.
//! The cost is that freed memory stays with the process until it exits.
//!
//! What is left is first touch: ~115 MB on the benchmark sphere, 30,000 page faults of 4 KiB,
//! half the conversion's CPU time in the kernel. Big blocks are therefore marked for
//! transparent huge pages (`madvise(MADV_HUGEPAGE)`; the kernel's default THP mode only gives
//! them to regions that ask), which faults them in 2 MiB at a time. glibc's own
//! `glibc.malloc.hugetlb` tunable does this for the main heap only, and only when set in the
//! environment before the process starts; rayon's threads allocate from heaps of their own.

use std::alloc::{GlobalAlloc, Layout, System};

/// Call once, before the big allocations.
pub fn tune() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator parameters; both values are in range (the mmap
    // threshold's maximum is 32 MiB on 64-bit glibc).
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 512 << 20);
    }
}

/// The system allocator, asking for huge pages under blocks of [`HUGE_FROM`] bytes or more.
pub struct Allocator;

const HUGE_FROM: usize = 1 << 20;
const HUGE_PAGE: usize = 2 << 20;

#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn advise(ptr: *mut u8, size: usize) {
    // Rounded outwards, so that big blocks side by side in one heap make one advised range
    // (the edges of a block, and the gaps between blocks, would otherwise stay in 4 KiB pages).
    let start = ptr as usize / HUGE_PAGE * HUGE_PAGE;
    let end = (ptr as usize + size).next_multiple_of(HUGE_PAGE);
    {
        // SAFETY: the range covers a block the allocator just handed out, and at most the rest
        // of the 2 MiB pages it touches; MADV_HUGEPAGE changes how pages are backed, never
        // their contents, and it skips what is not mapped. A refusal (THP off) is fine.
        unsafe {
            libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn advise(_ptr: *mut u8, _size: usize) {}

// SAFETY: every call is passed on to `System` unchanged; `advise` only adds a hint.
unsafe impl GlobalAlloc for Allocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let ptr = System.alloc(layout);
        if layout.size() >= HUGE_FROM && !ptr.is_null() {
            advise(ptr, layout.size());
        }
        ptr
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if layout.size() < HUGE_FROM {
            return System.alloc_zeroed(layout);
        }
        // calloc would touch (zero) recycled memory before the hint could apply.
        let ptr = self.alloc(layout);
        if !ptr.is_null() {
            ptr.write_bytes(0, layout.size());
        }
        ptr
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let new = System.realloc(ptr, layout, new_size);
        if new_size >= HUGE_FROM && !new.is_null() {
            advise(new, new_size);
        }
        new
    }
}
