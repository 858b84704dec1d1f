//! Fixed chunks of work, each with its own random stream, run on worker threads natively and
//! merged in chunk order: how the samplers give the same set for the same seed whatever the
//! thread count (and in WebAssembly, which runs the chunks one after another).
//!
//! A chunk's draws come from ChaCha8 keyed by the run's seed on stream `stream` (ChaCha's
//! 64-bit stream number), so no chunk's numbers depend on another chunk's or on which thread
//! ran it; the caller merges the chunks' results in chunk order.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The random stream of one chunk: ChaCha8 keyed by `seed`, on stream `stream` (stream 0 is the
/// run's own sequential stream).
pub(crate) fn chunk_rng(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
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
