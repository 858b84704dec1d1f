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

use rand::{RngCore, SeedableRng};
use rand_xoshiro::{SplitMix64, Xoshiro256PlusPlus};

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

    /// Runs `f` on one of the worker threads (alone: here), so that a loop of `map_merge`
    /// calls inside it hands no work back and forth to the calling thread: each call from a
    /// worker starts on that worker, and the calling thread is woken once, at the end, instead
    /// of twice a generation.
    pub(crate) fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(pool) = &self.pool {
            return pool.install(f);
        }
        f()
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

/// Whether a GA generation's chunks go to the worker threads or stay on the merging thread,
/// decided by timing both, so that `--threads` at its default (every core) is not slower than
/// one thread where sharing does not pay. A generation's parallel part is about a tenth of a
/// millisecond at the default population, about what waking a sleeping worker took on the
/// 2-core machine this was measured on, and a loaded machine gives the second thread no core
/// at all; the set never depends on the choice. The first generations alternate between the
/// two ways, then the faster (mean of each way's last `KEPT`) is used, with one generation
/// the other way every `PROBE` so that a change in the machine's load is seen.
#[derive(Debug, Default)]
pub(crate) struct Sharing {
    /// The last `KEPT` generations' nanoseconds run alone ([0]) and shared ([1]).
    #[cfg(not(target_arch = "wasm32"))]
    times: [Vec<u64>; 2],
    #[cfg(not(target_arch = "wasm32"))]
    generations: usize,
}

impl Sharing {
    /// Runs one generation `f` on `workers` or on the calling thread alone, as decided above.
    pub fn run<R>(&mut self, workers: &Workers, f: impl FnOnce(&Workers) -> R) -> R {
        if workers.threads() == 1 {
            return f(workers);
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let share = self.choose();
            let alone = Workers::default();
            let start = std::time::Instant::now();
            let r = f(if share { workers } else { &alone });
            self.record(share, start.elapsed().as_nanos() as u64);
            r
        }
        #[cfg(target_arch = "wasm32")]
        f(workers)
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Sharing {
    const TRIAL: usize = 3;
    const KEPT: usize = 4;
    const PROBE: usize = 16;

    fn choose(&mut self) -> bool {
        self.generations += 1;
        let g = self.generations;
        // Generation 0 (draws, not breeding: another cost) is shared and not compared.
        if g <= 1 + 2 * Self::TRIAL {
            return !g.is_multiple_of(2);
        }
        // The mean, not the median: a shared generation now and then waits milliseconds for a
        // worker the machine's load has taken off its core (measured: 8-9 ms against 0.2),
        // and those waits are what sharing costs.
        let mean = |t: &[u64]| t.iter().sum::<u64>() / t.len().max(1) as u64;
        let best = mean(&self.times[1]) <= mean(&self.times[0]);
        if g.is_multiple_of(Self::PROBE) {
            !best
        } else {
            best
        }
    }

    fn record(&mut self, shared: bool, ns: u64) {
        if self.generations > 1 {
            let t = &mut self.times[shared as usize];
            if t.len() == Self::KEPT {
                t.remove(0);
            }
            t.push(ns);
        }
    }
}
