//! Tuning of glibc's allocator for big conversions, and the CLI's global allocator.
//!
//! glibc gives each allocation above its mmap threshold (128 KiB, rising as such blocks are
//! freed) a mapping of its own and unmaps it when freed. A conversion makes and drops tens of
//! such buffers in turn (model lists, mesh scratch, vertex arrays), so each would fault in
//! fresh zeroed pages again. Keeping them in the heap lets the next step reuse pages already
//! touched: on the benchmark sphere that is a fifth of the page faults and a tenth of the time.
//! The cost is that freed memory stays with the process until it exits.
//!
//! Big blocks are not asked to be transparent huge pages (`madvise(MADV_HUGEPAGE)`, as an
//! earlier version did): that cut the page faults by two thirds when conversions ran back to
//! back, but on a virtual machine that hands free memory back to its host (free page
//! reporting, in blocks of 8 MiB here) a huge page is mostly memory the host took back, and
//! the guest's first touch of it waits for the host. A conversion started after a few idle
//! seconds, as in `npm run bench` or a user's, took 0.20–0.33 s on the binary sphere with huge
//! pages and 0.12–0.16 s without (system time 0.14–0.30 s against 0.05–0.09 s).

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

/// The system allocator, except that zeroed blocks are written rather than taken zeroed.
///
/// glibc's `calloc` hands out fresh heap pages untouched, since the kernel zeroes them. A
/// zeroed array that is read before it is written (a sum per vertex, `acc[v] += a`) then
/// faults each page in twice: the read maps the shared zero page, the write copies it, and
/// replacing a mapping another thread of the process may hold in its TLB makes the kernel
/// interrupt every other CPU running the process (`do_wp_page` → `flush_tlb_mm_range`). With
/// the conversion's second thread busy, on a virtual machine where each such interrupt exits
/// to the host, that was a fifth of the binary sphere's profile. Writing the zeros first makes
/// each page fault once, as a plain write.
pub struct WriteFirst;

// SAFETY: every method forwards to `System` with the caller's layout; `alloc_zeroed` only adds
// a write of zeros over the block `System` just returned.
unsafe impl std::alloc::GlobalAlloc for WriteFirst {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        unsafe { std::alloc::System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
        let p = unsafe { std::alloc::System.alloc(layout) };
        if !p.is_null() {
            // black_box keeps the compiler from folding the allocation and the memset back
            // into the calloc this exists to avoid.
            unsafe { std::ptr::write_bytes(std::hint::black_box(p), 0, layout.size()) };
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, new_size: usize) -> *mut u8 {
        unsafe { std::alloc::System.realloc(ptr, layout, new_size) }
    }
}

#[cfg(test)]
mod tests {
    use std::alloc::{GlobalAlloc, Layout};

    use super::WriteFirst;

    #[test]
    fn zeroed_blocks_are_zero_even_where_a_freed_block_left_bytes() {
        // Small and large (above the raised mmap threshold's start) blocks, each written,
        // freed, and asked for again zeroed: whatever block comes back must read as zeros.
        for size in [24, 4096, 1 << 20, 40 << 20] {
            let layout = Layout::from_size_align(size, 16).unwrap();
            // SAFETY: the layouts are non-zero in size; every block is freed with its layout.
            unsafe {
                let dirty = WriteFirst.alloc(layout);
                assert!(!dirty.is_null());
                std::ptr::write_bytes(dirty, 0xA5, size);
                WriteFirst.dealloc(dirty, layout);
                let zeroed = WriteFirst.alloc_zeroed(layout);
                assert!(!zeroed.is_null());
                let bytes = std::slice::from_raw_parts(zeroed, size);
                assert!(bytes.iter().all(|&b| b == 0), "a {size}-byte zeroed block held old bytes");
                WriteFirst.dealloc(zeroed, layout);
            }
        }
    }
}
