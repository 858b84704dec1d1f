//! Whether a GA generation's chunks go to the worker threads or stay on the merging thread,
//! decided by timing both, so that `--threads` at its default (every core) is not slower than
//! one thread where sharing does not pay.
//!
//! A generation's parallel part is about a tenth of a millisecond at the default population,
//! about what waking a sleeping worker took on the 2-core machine this was measured on, and a
//! loaded machine gives the second thread no core at all; the set never depends on the choice.
//! The first generations alternate between the two ways, then the faster is used, with one
//! generation the other way now and then so that a change in the machine's load is seen.
//! The crew's helpers spin only while sharing is used or about to be timed, and sleep while
//! generations run alone (probes of running alone included, so that spinning helpers do not
//! slow the probe), so that a way that does not pay costs no core (`streams::crew`).
//!
//! Sharing also needs the helpers to take chunks: a spinning helper that the machine's other
//! work leaves without a core takes none, and the generation's own timing does not show what it
//! costs (it is runnable, so the scheduler gives it a share of the cores, which is taken from
//! the merging thread in slices of milliseconds, across generations). Measured on the 2-core
//! machine with one or two other busy processes: helpers took 5-105 of a run's 792 chunks,
//! where with a core they take 4 of a generation's 8, and a run on 2 threads took up to twice
//! as long as on one. So sharing is chosen only while the helpers took, over the shared way's last
//! three generations, at least two chunks a generation; while they do not, the shared way is
//! probed as seldom as a way twice as slow (each probe wakes a helper, which may then hold a
//! chunk the merging thread must wait for while the helper waits for a core).

use super::Crew;

/// The two ways' recent timings, and which to use next (native only: WebAssembly has one way).
#[derive(Debug, Default)]
pub(crate) struct Sharing {
    /// The last `KEPT` generations' nanoseconds run alone ([0]) and shared ([1]).
    #[cfg(not(target_arch = "wasm32"))]
    times: [Vec<u64>; 2],
    #[cfg(not(target_arch = "wasm32"))]
    generations: usize,
    /// Generations since the way not chosen last ran.
    #[cfg(not(target_arch = "wasm32"))]
    since_other: usize,
    /// Chunks the helpers ran in each of the shared way's last `HELPED` generations.
    #[cfg(not(target_arch = "wasm32"))]
    helped: Vec<usize>,
    /// Whether the next generation may be shared: the helpers are kept awake for it now, since
    /// waking a sleeping one takes about as long as a generation's parallel part.
    #[cfg(not(target_arch = "wasm32"))]
    next_may_share: bool,
}

impl Sharing {
    /// Runs one generation `f` on `crew` or on the calling thread alone, as decided above.
    pub fn run<R>(&mut self, crew: &Crew, f: impl FnOnce(&Crew) -> R) -> R {
        if crew.threads() == 1 {
            return f(crew);
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let share = self.choose();
            crew.keep_awake(share || self.next_may_share);
            let (start, before) = (std::time::Instant::now(), crew.helped());
            let r = f(if share { crew } else { &Crew::ALONE });
            let helped = before.zip(crew.helped()).map(|(a, b)| b - a);
            self.record(share, start.elapsed().as_nanos() as u64, helped);
            r
        }
        #[cfg(target_arch = "wasm32")]
        f(crew)
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Sharing {
    /// Generations each way runs at the start, alternating.
    const TRIAL: usize = 3;
    /// Timings kept per way.
    const KEPT: usize = 5;
    /// Shared generations whose helpers' chunk counts are kept: few, so that one probe on a
    /// core come free (about 3 chunks of 8) is enough to share again.
    const HELPED: usize = 3;
    /// Chunks a generation the helpers must take for sharing to be chosen: with a core free
    /// a helper took 4 of a generation's 8 (a temporary count, 2 threads); under load, when it
    /// took any, 1 now and then. Taking fewer than 2, it gives less than a tenth of a generation
    /// and still costs the merging thread its share of the cores.
    const HELPING: usize = 2;
    /// How often the other way runs: every `PROBE` generations, or every `WIDE` while it is
    /// at least twice as slow (a probe then costs more and is less likely to change anything).
    const PROBE: usize = 16;
    const WIDE: usize = 64;

    /// A way's cost: the mean of its kept timings less the largest. The mean, not the median:
    /// a shared generation now and then waits milliseconds for a worker the machine's load has
    /// taken off its core (measured: 8-9 ms against 0.2), and waits that recur are what
    /// sharing costs; but one wait alone is dropped, so that it does not keep the losing way
    /// (which runs once in `PROBE` generations) out for the next `KEPT` probes.
    fn cost(t: &[u64]) -> u64 {
        let (sum, max) = (t.iter().sum::<u64>(), t.iter().copied().max().unwrap_or(0));
        match t.len() {
            0 => 0,
            1 | 2 => sum / t.len() as u64,
            n => (sum - max) / (n - 1) as u64,
        }
    }

    fn choose(&mut self) -> bool {
        self.generations += 1;
        let g = self.generations;
        // Generation 0 (draws, not breeding: another cost) is shared and not compared.
        if g <= 1 + 2 * Self::TRIAL {
            self.next_may_share = true;
            return !g.is_multiple_of(2);
        }
        let (alone, shared) = (Self::cost(&self.times[0]), Self::cost(&self.times[1]));
        let helping = self.helped.iter().sum::<usize>() >= Self::HELPING * self.helped.len();
        let best = shared <= alone && helping;
        let gap_is_wide = !helping || alone.max(shared) >= 2 * alone.min(shared);
        let every = if gap_is_wide { Self::WIDE } else { Self::PROBE };
        self.since_other += 1;
        if self.since_other >= every {
            self.since_other = 0;
            // A probe of running alone is timed with the helpers parked: spinning, they would
            // take cores from it under load, and alone would look as slow as shared. The next
            // shared generation wakes them (`Crew::keep_awake`).
            self.next_may_share = !best;
            !best
        } else {
            // This generation's timing may change `best`; sharing stays likely while it is best,
            // and is certain when the next generation probes it.
            self.next_may_share = best || self.since_other + 1 >= every;
            best
        }
    }

    /// One generation's timing, and for a shared one how many chunks the helpers ran (`None`
    /// while they were busy beside: not counted).
    fn record(&mut self, shared: bool, ns: u64, helped: Option<usize>) {
        if self.generations > 1 {
            keep(&mut self.times[shared as usize], ns, Self::KEPT);
            if let (true, Some(helped)) = (shared, helped) {
                keep(&mut self.helped, helped, Self::HELPED);
            }
        }
    }
}

/// Appends `x`, dropping the oldest beyond `kept`.
#[cfg(not(target_arch = "wasm32"))]
fn keep<T>(v: &mut Vec<T>, x: T, kept: usize) {
    if v.len() == kept {
        v.remove(0);
    }
    v.push(x);
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::Sharing;

    /// Which way each of `n` generations took, with generation g's timing `ns(g, shared)`, the
    /// helpers taking 3 of a shared generation's chunks.
    fn ways(n: usize, ns: impl Fn(usize, bool) -> u64) -> Vec<bool> {
        ways_helped(n, ns, |_| Some(3))
    }

    /// The same, the helpers taking `helped(g)` chunks of shared generation g (`None`: busy
    /// beside).
    fn ways_helped(
        n: usize,
        ns: impl Fn(usize, bool) -> u64,
        helped: impl Fn(usize) -> Option<usize>,
    ) -> Vec<bool> {
        let mut s = Sharing::default();
        (0..n)
            .map(|g| {
                let share = s.choose();
                s.record(share, ns(g, share), if share { helped(g) } else { Some(0) });
                share
            })
            .collect()
    }

    #[test]
    fn helpers_are_parked_while_running_alone_is_probed() {
        // Sharing is faster: every generation after the trials that runs alone is a probe, and
        // the helpers must not spin through it (`run` keeps them awake for `share ||
        // next_may_share`).
        let mut s = Sharing::default();
        let mut probes = 0;
        for _ in 0..400 {
            let share = s.choose();
            if s.generations > 1 + 2 * Sharing::TRIAL && !share {
                probes += 1;
                assert!(!s.next_may_share, "helpers spin through an alone probe");
            }
            s.record(share, if share { 200_000 } else { 300_000 }, Some(3));
        }
        assert!(probes > 10, "{probes} alone probes");
    }

    fn shared_share(w: &[bool]) -> f64 {
        w.iter().filter(|&&s| s).count() as f64 / w.len() as f64
    }

    #[test]
    fn the_faster_way_is_used_and_the_other_still_probed() {
        for faster_shared in [true, false] {
            let w = ways(400, |_, s| if s == faster_shared { 200_000 } else { 300_000 });
            let late = &w[7..];
            let share = shared_share(late);
            let (lo, hi) = if faster_shared { (0.9, 0.99) } else { (0.01, 0.1) };
            assert!(share > lo && share < hi, "faster shared {faster_shared}: {share}");
        }
        // A wide gap probes the other way less often, but still.
        let w = ways(400, |_, s| if s { 100_000 } else { 400_000 });
        let alone = w[7..].iter().filter(|&&s| !s).count();
        assert!((3..=8).contains(&alone), "{alone} generations alone of 393");
    }

    #[test]
    fn one_wait_does_not_decide_the_rest_of_a_run() {
        // Sharing is faster, but its first generation after the trials waits 8 ms for a
        // preempted worker.
        let w = ways(100, |g, s| match (s, g) {
            (true, 7) => 8_000_000,
            (true, _) => 200_000,
            (false, _) => 400_000,
        });
        assert!(w[7], "generation 7 is shared");
        let share = shared_share(&w[8..]);
        assert!(share > 0.9, "shared in {share} of the generations after the wait");
    }

    #[test]
    fn waits_that_recur_count_against_sharing() {
        // Every third shared generation waits 8 ms: sharing is slower on the whole.
        let w = ways(300, |g, s| match (s, g % 3) {
            (true, 0) => 8_000_000,
            (true, _) => 200_000,
            (false, _) => 400_000,
        });
        let share = shared_share(&w[7..]);
        assert!(share < 0.2, "shared in {share} of the generations");
    }

    #[test]
    fn helpers_that_take_no_chunk_do_not_make_sharing_pay() {
        // Level timings, but the helpers have no core: they take a chunk now and then.
        let idle = |g: usize| Some(usize::from(g.is_multiple_of(40)));
        let w = ways_helped(400, |_, _| 200_000, idle);
        let share = shared_share(&w[7..]);
        assert!(share < 0.1, "shared in {share} of the generations");
        // A core comes free at generation 200: sharing is taken up again within a few probes.
        let w = ways_helped(
            400,
            |g, s| if s && g >= 200 { 150_000 } else { 200_000 },
            |g| {
                if g >= 200 {
                    Some(3)
                } else {
                    idle(g)
                }
            },
        );
        assert!(shared_share(&w[7..200]) < 0.1);
        assert!(shared_share(&w[340..]) > 0.9, "{}", shared_share(&w[340..]));
        // Helpers busy populating the set's pages for the first 40 generations take no chunk
        // then, and that does not count: sharing, faster by its timing, is used throughout.
        let w = ways_helped(
            200,
            |_, s| if s { 150_000 } else { 200_000 },
            |g| if g < 40 { None } else { Some(3) },
        );
        assert!(shared_share(&w[7..]) > 0.9, "{}", shared_share(&w[7..]));
    }
}
