//! Fixed chunks of work, each with its own random stream, run on worker threads natively and
//! merged in chunk order: how the samplers give the same set for the same seed whatever the
//! thread count (and in WebAssembly, which runs the chunks one after another).
//!
//! A chunk's draws come from its own xoshiro256++ generator whose state is made from the run's
//! seed and the chunk's stream number, so no chunk's numbers depend on another chunk's or on
//! which thread ran it; the caller merges the chunks' results in chunk order. xoshiro256++ (not
//! ChaCha8, used before) because the samplers draw about 20 numbers an evaluation and it is
//! several times cheaper, natively and even more in WebAssembly; it is plain 64-bit integer
//! arithmetic, so 32-bit WebAssembly and 64-bit native builds draw the same numbers.

pub(crate) use crew::Crew;
use rand::{RngCore, SeedableRng};
use rand_xoshiro::{SplitMix64, Xoshiro256PlusPlus};
pub(crate) use sharing::Sharing;

mod crew;
mod sharing;

/// The samplers' random generator.
pub(crate) type Stream = Xoshiro256PlusPlus;

/// The random stream `stream` of the run seeded `seed` (stream 0 is the run's own sequential
/// stream): two state words from SplitMix64 of the seed, two from SplitMix64 of the stream
/// number, so distinct (seed, stream) pairs give distinct, well-mixed states.
pub(crate) fn chunk_rng(seed: u64, stream: u64) -> Stream {
    let mut a = SplitMix64::seed_from_u64(seed);
    let mut b = SplitMix64::seed_from_u64(stream ^ 0xD1B5_4A32_D192_ED03);
    let words = [a.next_u64(), a.next_u64(), b.next_u64(), b.next_u64()];
    let mut bytes = [0u8; 32];
    for (chunk, w) in bytes.chunks_exact_mut(8).zip(words) {
        chunk.copy_from_slice(&w.to_le_bytes());
    }
    Stream::from_seed(bytes)
}

/// The cores this machine offers (1 where that cannot be told, and in WebAssembly).
pub fn available_threads() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    }
    #[cfg(target_arch = "wasm32")]
    {
        1
    }
}

/// Where chunks run: the calling thread alone, or a pool of worker threads (native only).
#[derive(Default)]
pub struct Workers {
    #[cfg(not(target_arch = "wasm32"))]
    pool: Option<rayon::ThreadPool>,
}

impl Workers {
    /// `threads` worker threads (1: the calling thread alone; more are not started in
    /// WebAssembly, where this is always the calling thread).
    ///
    /// # Errors
    /// `Error::Param` when `threads` is 0 or over 1024, or the threads cannot be started.
    pub fn new(threads: usize) -> crate::Result<Workers> {
        if !(1..=1024).contains(&threads) {
            return Err(crate::Error::param(
                "threads",
                format!("must be in 1..=1024 (got {threads})"),
            ));
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let pool = if threads > 1 {
                Some(rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| {
                    crate::Error::param("threads", format!("cannot start {threads}: {e}"))
                })?)
            } else {
                None
            };
            Ok(Workers { pool })
        }
        #[cfg(target_arch = "wasm32")]
        {
            Ok(Workers {})
        }
    }

    /// How many chunks run at once.
    pub fn threads(&self) -> usize {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.pool.as_ref().map_or(1, |p| p.current_num_threads())
        }
        #[cfg(target_arch = "wasm32")]
        {
            1
        }
    }

    /// Runs `f` with a crew (`streams::crew`) on the worker threads: `f` on one of them, the
    /// merging thread, with the others as helpers held for the whole of `f`, so that a loop of
    /// `Crew::map_merge` calls inside it hands no work back and forth to the calling thread
    /// (woken once, at the end) and reaches helpers already awake. One helper first runs
    /// `beside` (work that speeds `f` up but that `f` does not wait for), told by its flag once
    /// `f` is done so that it stops rather than hold up the result. No more helpers are held
    /// than the machine has cores (a spinning helper without a core of its own only takes one
    /// from the merging thread). Alone (and in WebAssembly) `f` runs here with no helper and
    /// `beside` is not run: there is no idle core to run it on. Nor more than `most_chunks - 1`
    /// (`most_chunks`: the most chunks one `map_merge` inside `f` has): a helper beyond that
    /// never takes a chunk, and spinning it only takes a core from the rest.
    ///
    /// `f` must not make blocking rayon calls on this pool (`install`, `join`, `scope`,
    /// `Workers::map_merge`): the helpers' jobs sit in its queue for the whole of `f`, and such a
    /// call may wait behind them.
    pub(crate) fn crew<R: Send>(
        &self,
        most_chunks: usize,
        f: impl FnOnce(&Crew) -> R + Send,
        beside: impl FnOnce(&std::sync::atomic::AtomicBool) + Send,
    ) -> R {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(pool) = &self.pool {
            let threads = pool.current_num_threads().min(available_threads()).min(most_chunks);
            let helpers = threads.saturating_sub(1);
            if helpers > 0 {
                /// Ends the step for the helpers however `f` ends, returning or panicking.
                struct Finish<'a>(&'a crew::Deck);
                impl Drop for Finish<'_> {
                    fn drop(&mut self) {
                        self.0.finish();
                    }
                }
                let deck = crew::Deck::default();
                let deck = &deck;
                return pool.install(|| {
                    rayon::scope(|s| {
                        let mut beside = Some(beside);
                        for _ in 0..helpers {
                            let b = beside.take();
                            s.spawn(move |_| deck.help(b));
                        }
                        let _finish = Finish(deck);
                        f(&Crew::new(deck, helpers))
                    })
                });
            }
        }
        // (In WebAssembly there is no helper to cap.)
        let _ = most_chunks;
        drop(beside);
        f(&Crew::ALONE)
    }

    /// `merge(k, f(k))` for k = 0, 1, ... in that order, until `merge` returns false. With
    /// worker threads the `f(k)` run on them, and each result is merged as soon as it and
    /// those before it are in, so that merging (which must be in order, on one thread)
    /// overlaps the chunks still running instead of waiting for all of them; the merging
    /// thread is one of the workers and runs chunks itself while nothing is ready to merge,
    /// so N threads keep N cores busy. A result after a stop is dropped. Alone, `f(k + 1)`
    /// starts after `merge(k, ..)` and none runs after a stop.
    pub(crate) fn map_merge<R: Send>(
        &self,
        n: usize,
        f: impl Fn(usize) -> R + Sync + Send,
        mut merge: impl FnMut(usize, R) -> bool + Send,
    ) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(pool) = &self.pool {
            use std::sync::mpsc::TryRecvError;
            let (tx, rx) = std::sync::mpsc::channel();
            let f = &f;
            pool.scope_fifo(move |s| {
                for k in 0..n {
                    let tx = tx.clone();
                    // A send only fails once the merge stopped listening: the result is unwanted.
                    s.spawn_fifo(move |_| drop(tx.send((k, f(k)))));
                }
                drop(tx);
                let mut waiting: Vec<Option<R>> = (0..n).map(|_| None).collect();
                let mut next = 0;
                while next < n {
                    let (k, r) = match rx.try_recv() {
                        Ok(got) => got,
                        // Nothing in: run a chunk here, or wait once none is left to run.
                        Err(TryRecvError::Empty) => match rayon::yield_now() {
                            Some(rayon::Yield::Executed) => continue,
                            _ => match rx.recv() {
                                Ok(got) => got,
                                Err(_) => return,
                            },
                        },
                        Err(TryRecvError::Disconnected) => return,
                    };
                    waiting[k] = Some(r);
                    while let Some(r) = waiting.get_mut(next).and_then(Option::take) {
                        if !merge(next, r) {
                            return;
                        }
                        next += 1;
                    }
                }
            });
            return;
        }
        for k in 0..n {
            if !merge(k, f(k)) {
                return;
            }
        }
    }
}
