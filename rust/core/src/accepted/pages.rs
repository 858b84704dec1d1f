//! Bringing in the accepted set's fresh pages many at a time, ahead of its stores.
//!
//! The set reserves its whole target up front (18 MB for 100,000 individuals of 20 scores), and
//! in a process's first run those are fresh pages: each one's first store is a page fault. On
//! this project's 2-core machine (a KVM guest) asking the kernel to make a range present in one
//! call (`madvise(MADV_POPULATE_WRITE)`, Linux 5.14 and later) took 7-9 ms for 18 MB where
//! faulting it page by page took 13-17 ms (docs/figures-ga.md, "Fifth round"). Populating never
//! changes a byte: it only faults the pages in as a write would. Pages already present (a
//! later run reusing the freed heap) are not asked for again: populating them still walks
//! them, 1.8 ms for 18 MB here, where `mincore` tells which are present in a few microseconds.
//! Where this is not available (other systems, WebAssembly, older kernels) nothing is done and
//! the stores fault as before.

/// Byte ranges (address, length) of buffers to populate on another thread while the set
/// fills (`Accepted::pages_beside`): plain addresses, so that the set itself stays with the
/// merging thread.
#[derive(Debug, Default)]
pub(crate) struct Ranges(Vec<(usize, usize)>);

impl Ranges {
    /// Adds the pages holding elements `from..to` of `v`'s buffer (see `populate`).
    pub(super) fn add<T>(&mut self, v: &Vec<T>, from: usize, to: usize) {
        let (to, size) = (to.min(v.capacity()), std::mem::size_of::<T>());
        if from < to {
            self.0.push((v.as_ptr() as usize + from * size, (to - from) * size));
        }
    }

    /// Populates the ranges a piece at a time, from their starts (where the set's next stores
    /// go), until done or `stop` is set (the run is over: the rest is not wanted).
    pub fn run(&self, stop: &std::sync::atomic::AtomicBool) {
        /// Bytes a piece: 64 pages.
        const PIECE: usize = 1 << 18;
        let mut at = 0;
        while self.0.iter().any(|&(_, len)| at < len) {
            for &(addr, len) in &self.0 {
                if stop.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
                if at < len {
                    populate_bytes(addr + at, PIECE.min(len - at));
                }
            }
            at += PIECE;
        }
    }
}

/// Makes the pages holding elements `from..to` of `v`'s buffer (its capacity, initialised or
/// not) present and writable. Only whole pages inside the range that are not present yet are
/// asked for; a failure (an old kernel) is ignored, since the stores then fault them in
/// themselves.
pub(super) fn populate<T>(v: &Vec<T>, from: usize, to: usize) {
    let to = to.min(v.capacity());
    if from >= to || std::mem::size_of::<T>() == 0 {
        return;
    }
    let size = std::mem::size_of::<T>();
    populate_bytes(v.as_ptr() as usize + from * size, (to - from) * size);
}

/// `populate` of the whole pages among the `len` bytes from `addr`, which lie in one of this
/// process's allocations.
fn populate_bytes(addr: usize, len: usize) {
    #[cfg(target_os = "linux")]
    {
        const PAGE: usize = 4096;
        let start = addr.next_multiple_of(PAGE);
        let end = (addr + len) / PAGE * PAGE;
        if start < end {
            linux::populate_absent(start, (end - start) / PAGE, PAGE);
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (addr, len);
}

#[cfg(target_os = "linux")]
mod linux {
    use std::ffi::c_void;
    extern "C" {
        fn madvise(addr: *mut c_void, len: usize, advice: i32) -> i32;
        fn mincore(addr: *mut c_void, len: usize, vec: *mut u8) -> i32;
    }
    /// Linux's MADV_POPULATE_WRITE.
    const POPULATE_WRITE: i32 = 23;

    /// Populates each run of absent pages among the `pages` pages of `size` bytes from `addr`
    /// (page-aligned, inside one of the caller's allocations).
    pub fn populate_absent(addr: usize, pages: usize, size: usize) {
        let mut present = vec![0u8; pages];
        // SAFETY: mincore writes one byte per page of the range into `present`, which has
        // room for them; it reads nothing of the memory itself.
        if unsafe { mincore(addr as *mut c_void, pages * size, present.as_mut_ptr()) } != 0 {
            return;
        }
        let mut p = 0;
        while p < pages {
            if present[p] & 1 == 1 {
                p += 1;
                continue;
            }
            let run = present[p..].iter().take_while(|&&b| b & 1 == 0).count();
            // SAFETY: MADV_POPULATE_WRITE only faults in pages of memory this process has
            // mapped (it fails with ENOMEM otherwise), never changing their contents, so no
            // Rust value can observe it. The result is ignored: see `populate`.
            unsafe {
                madvise((addr + p * size) as *mut c_void, run * size, POPULATE_WRITE);
            }
            p += run;
        }
    }
}
