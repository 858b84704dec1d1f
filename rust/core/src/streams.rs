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

    /// `f(0), f(1), ..., f(n - 1)`, in that order whatever thread ran each.
    pub(crate) fn map<R: Send>(&self, n: usize, f: impl Fn(usize) -> R + Sync + Send) -> Vec<R> {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(pool) = &self.pool {
            use rayon::prelude::*;
            return pool.install(|| (0..n).into_par_iter().map(&f).collect());
        }
        (0..n).map(f).collect()
    }
}
