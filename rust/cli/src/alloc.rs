//! Tuning of glibc's allocator for big conversions.
//!
//! glibc gives each allocation above its mmap threshold (128 KiB, rising as such blocks are
//! freed) a mapping of its own and unmaps it when freed. A conversion makes and drops tens of
//! such buffers in turn (model lists, mesh scratch, vertex arrays, the GLB buffer), so each
//! would fault in fresh zeroed pages again. Keeping them in the heap lets the next step reuse
//! pages already touched: on the benchmark sphere that is a fifth of the page faults and a
//! tenth of the time. The cost is that freed memory stays with the process until it exits.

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
