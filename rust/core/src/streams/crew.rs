//! A crew: the pool's threads held for a whole GA step, so that a generation's chunks reach a
//! helper that is already awake instead of one that must first be woken.
//!
//! A GA generation's parallel part is about a tenth of a millisecond at the default population
//! (8 chunks of 128 children), and waking a sleeping pool thread took about as long on the
//! 2-core machine this was measured on: with rayon's fork and join the second thread ran 17-60
//! of a run's 792 chunks (docs/figures-ga.md, "Sixth round: threads"). Here the merging thread
//! publishes each generation (its chunk function and count) and takes chunks itself, by one
//! atomic counter, while nothing is ready to merge; helpers that are awake take chunks by the
//! same counter, and between generations spin on a word the merging thread writes once a
//! generation, giving the core away at each turn. A helper still costs a core while it spins,
//! so it spins only while `Sharing` says that sharing pays (or is about to be timed), and
//! otherwise sleeps (parked) until told.
//!
//! Which thread runs a chunk never changes its result, and the merge is in chunk order on the
//! merging thread: the set is the same whatever the crew does.
//!
//! WebAssembly has one thread: there the crew is always `Crew::ALONE`, and the rest is compiled
//! but never started.
#![cfg_attr(target_arch = "wasm32", allow(dead_code))]

use std::cell::Cell;
use std::marker::PhantomData;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::thread::Thread;

/// Keeps a field on its own cache lines (the helpers' spinning reads must not share a line with
/// what the merging thread writes for every chunk).
#[repr(align(128))]
#[derive(Default)]
struct Line<T>(T);

/// What the merging thread and its helpers share for one step.
#[derive(Default)]
pub(crate) struct Deck {
    /// The generation published, or null between generations.
    job: Line<AtomicPtr<Job>>,
    /// Bumped at each publication: what a spinning helper watches.
    epoch: Line<AtomicUsize>,
    /// Helpers that may hold a pointer to the job: the merging thread waits for 0 before the
    /// job (on its stack) goes.
    inside: Line<AtomicUsize>,
    /// Whether helpers spin between generations (else they park).
    awake: AtomicBool,
    /// The step is over.
    quit: AtomicBool,
    /// A chunk panicked on a helper (its result will never come).
    panicked: AtomicBool,
    /// Chunks the helpers ran this step (`Sharing` asks whether they take any).
    helped: Line<AtomicUsize>,
    /// The helpers, to unpark.
    helpers: Mutex<Vec<Thread>>,
}

/// One published generation: `run(k)` computes chunk k and stores its result.
struct Job {
    /// Borrowed from the merging thread's `map_merge` frame, which outlives every use (`Close`).
    run: *const (dyn Fn(usize) + Sync),
    n: usize,
    next: Line<AtomicUsize>,
}

/// A chunk's result, handed from the thread that ran it to the merging thread.
struct Slot<R> {
    ready: AtomicBool,
    value: Mutex<Option<R>>,
}

/// The merging thread's handle: with no deck, every chunk runs on the calling thread. Not
/// `Sync`, so that a chunk function (which must be) cannot capture it and call `map_merge` from
/// a helper: the helpers would wait for a job the merging thread never publishes.
pub(crate) struct Crew<'a> {
    deck: Option<&'a Deck>,
    helpers: usize,
    not_sync: PhantomData<Cell<()>>,
}

impl Crew<'_> {
    /// The calling thread alone.
    pub const ALONE: Crew<'static> = Crew { deck: None, helpers: 0, not_sync: PhantomData };

    pub(super) fn new(deck: &Deck, helpers: usize) -> Crew<'_> {
        Crew { deck: Some(deck), helpers, not_sync: PhantomData }
    }

    /// How many threads take chunks.
    pub fn threads(&self) -> usize {
        1 + self.helpers
    }

    /// Chunks the helpers have run so far this step, or `None` while one of them is still on
    /// its work beside (the set's pages, in a process's first run): it takes no chunk then
    /// because it is busy, not for want of a core.
    pub fn helped(&self) -> Option<usize> {
        let deck = self.deck?;
        let ready = deck.helpers.lock().unwrap_or_else(|e| e.into_inner()).len();
        (ready == self.helpers).then(|| deck.helped.0.load(Ordering::Relaxed))
    }

    /// Whether the helpers should spin between generations (true) or sleep (false).
    pub fn keep_awake(&self, awake: bool) {
        let Some(deck) = self.deck else { return };
        if deck.awake.swap(awake, Ordering::SeqCst) != awake && awake {
            deck.unpark();
        }
    }

    /// `merge(k, f(k))` for k = 0, 1, ... in that order, until `merge` returns false; the
    /// `f(k)` run on this thread and on the helpers awake, and each result is merged as soon
    /// as it and those before it are in. A result after a stop is dropped.
    pub fn map_merge<R: Send>(
        &self,
        n: usize,
        f: impl Fn(usize) -> R + Sync,
        mut merge: impl FnMut(usize, R) -> bool,
    ) {
        let Some(deck) = self.deck else {
            for k in 0..n {
                if !merge(k, f(k)) {
                    return;
                }
            }
            return;
        };
        let slots: Vec<Slot<R>> = (0..n)
            .map(|_| Slot { ready: AtomicBool::new(false), value: Mutex::new(None) })
            .collect();
        let run = |k: usize| {
            let r = f(k);
            *slots[k].value.lock().unwrap_or_else(|e| e.into_inner()) = Some(r);
            slots[k].ready.store(true, Ordering::Release);
        };
        let run: &(dyn Fn(usize) + Sync) = &run;
        let epoch = deck.epoch.0.load(Ordering::Relaxed) + 1;
        let job = Job {
            // SAFETY: only the lifetime is erased; `Close` below waits until no helper can
            // reach the job before `run` (and what it borrows) goes.
            run: unsafe {
                std::mem::transmute::<
                    *const (dyn Fn(usize) + Sync + '_),
                    *const (dyn Fn(usize) + Sync),
                >(run)
            },
            n,
            next: Line(AtomicUsize::new(0)),
        };
        deck.job.0.store(&job as *const Job as *mut Job, Ordering::SeqCst);
        deck.epoch.0.store(epoch, Ordering::Release);
        let _close = Close { deck, job: &job };
        let mut next = 0;
        let mut spins = 0u32;
        while next < n {
            if slots[next].ready.load(Ordering::Acquire) {
                let r = slots[next].value.lock().unwrap_or_else(|e| e.into_inner()).take();
                if !merge(next, r.expect("a ready slot holds its chunk")) {
                    return;
                }
                next += 1;
                spins = 0;
                continue;
            }
            let k = job.next.0.fetch_add(1, Ordering::Relaxed);
            if k < n {
                run(k);
                continue;
            }
            // A helper holds chunk `next`: wait for it.
            if deck.panicked.load(Ordering::Relaxed) {
                panic!("a chunk panicked on a worker thread");
            }
            wait(&mut spins);
        }
    }
}

/// Withdraws a job (however `map_merge` ends) and waits until no helper is inside it.
struct Close<'a> {
    deck: &'a Deck,
    job: &'a Job,
}

impl Drop for Close<'_> {
    fn drop(&mut self) {
        self.job.next.0.store(self.job.n, Ordering::SeqCst);
        self.deck.job.0.store(std::ptr::null_mut(), Ordering::SeqCst);
        let mut spins = 0u32;
        while self.deck.inside.0.load(Ordering::SeqCst) != 0 {
            wait(&mut spins);
        }
    }
}

/// One turn of the merging thread's wait for a helper: a few turns on the pause instruction (a
/// chunk takes tens of microseconds), then the core given away at each turn, in case the
/// helper waits for this very core.
fn wait(spins: &mut u32) {
    *spins += 1;
    if *spins < 64 {
        std::hint::spin_loop();
    } else {
        std::thread::yield_now();
    }
}

impl Deck {
    fn unpark(&self) {
        for t in self.helpers.lock().unwrap_or_else(|e| e.into_inner()).iter() {
            t.unpark();
        }
    }

    /// Ends the step: helpers return (also when the generations end by panicking).
    pub(super) fn finish(&self) {
        self.quit.store(true, Ordering::SeqCst);
        self.unpark();
    }

    /// A helper's whole step: `beside` first (work that speeds the step up, stopped when the
    /// step ends), then chunks of each generation published, spinning or parked in between.
    pub(super) fn help(&self, beside: Option<impl FnOnce(&AtomicBool)>) {
        if let Some(beside) = beside {
            beside(&self.quit);
        }
        self.helpers.lock().unwrap_or_else(|e| e.into_inner()).push(std::thread::current());
        let mut seen = 0;
        while !self.quit.load(Ordering::SeqCst) {
            let epoch = self.epoch.0.load(Ordering::Acquire);
            if epoch != seen {
                seen = epoch;
                self.take_chunks();
            } else if self.awake.load(Ordering::Relaxed) {
                // Spinning by giving the core away each time (a system call, well under a
                // microsecond when nothing else wants it): beside one other busy process, a
                // helper spinning on the CPU's pause instruction took its share of the cores
                // from the merging thread and made two threads about twice as slow as one, one
                // that yields kept them level (docs/figures-ga.md, "Sixth round"). With more
                // load a yielding helper still gets its share, so `Sharing` also asks whether
                // the helpers take chunks at all.
                std::thread::yield_now();
            } else {
                std::thread::park();
            }
        }
    }

    /// Runs chunks of the job published, if any, until none is left.
    fn take_chunks(&self) {
        self.inside.0.fetch_add(1, Ordering::SeqCst);
        // Seen after `inside` went up, a job stays until `inside` is back down (`Close`).
        let job = self.job.0.load(Ordering::SeqCst);
        // SAFETY: the `Close` protocol: `inside` went up before this load, so a job seen here
        // is not withdrawn and dropped (nor what its `run` borrows) until `inside` is back down.
        if let Some(job) = unsafe { job.as_ref() } {
            loop {
                let k = job.next.0.fetch_add(1, Ordering::Relaxed);
                if k >= job.n {
                    break;
                }
                self.helped.0.fetch_add(1, Ordering::Relaxed);
                // SAFETY: `run` lives as long as the job (`Close` protocol, above).
                if catch_unwind(AssertUnwindSafe(|| unsafe { (*job.run)(k) })).is_err() {
                    self.panicked.store(true, Ordering::Relaxed);
                    break;
                }
            }
        }
        self.inside.0.fetch_sub(1, Ordering::SeqCst);
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests;
