//! Tuning of glibc's allocator for big conversions.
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
