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
        // The system's own page size: with 16 or 64 KiB pages a 4 KiB rounding would hand
        // the kernel unaligned ranges, or populate past the end of the buffer.
        let page = linux::page_size();
        let start = addr.next_multiple_of(page);
        let end = (addr + len) / page * page;
        if start < end {
            linux::populate_absent(start, (end - start) / page, page);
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
        fn sysconf(name: i32) -> i64;
    }
    /// glibc's and musl's _SC_PAGESIZE.
    const SC_PAGESIZE: i32 = 30;

    /// Bytes a page, asked once (4096 where the answer is not a power of two).
    pub fn page_size() -> usize {
        static PAGE: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
        *PAGE.get_or_init(|| {
            // SAFETY: sysconf only reads the system's configuration.
            let n = unsafe { sysconf(SC_PAGESIZE) };
            usize::try_from(n).ok().filter(|n| n.is_power_of_two()).unwrap_or(4096)
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicBool;

    #[test]
    fn populating_changes_no_byte_and_stops_when_told() {
        // A buffer holding data, another with only capacity (fresh pages), ranges that start
        // and end inside pages.
        let held: Vec<f64> = (0..300_000).map(|i| i as f64 * 0.5 - 7.0).collect();
        let before = held.clone();
        populate(&held, 3, 299_000);
        assert_eq!(held, before);
        let mut fresh: Vec<u32> = Vec::with_capacity(1 << 20);
        populate(&fresh, 0, fresh.capacity());
        let mut r = Ranges::default();
        r.add(&held, 17, held.capacity());
        r.add(&fresh, 1, fresh.capacity());
        r.run(&AtomicBool::new(false));
        assert_eq!(held, before);
        fresh.extend((0..1000).map(|i| i * 3));
        assert!(fresh.iter().enumerate().all(|(i, &v)| v == i as u32 * 3));
        // Told to stop, it populates nothing more (and returns at once).
        let stopped = AtomicBool::new(true);
        r.run(&stopped);
        // Empty, reversed and zero-sized ranges are no work.
        populate(&held, 10, 10);
        populate(&held, 20, 10);
        populate(&vec![(); 8], 0, 8);
        assert_eq!(held, before);
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn the_page_size_is_the_systems() {
        let page = linux::page_size();
        assert!(page.is_power_of_two() && page >= 4096, "{page}");
    }
}
