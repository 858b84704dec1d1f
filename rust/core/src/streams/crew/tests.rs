//! The crew's unit tests: order, stops, sleeping and waking helpers, panics on either thread.

use crate::streams::Workers;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

#[test]
fn chunks_merge_in_order_awake_or_asleep_and_a_stop_ends_the_merge() {
    let workers = Workers::new(3).unwrap();
    let beside_ran = AtomicBool::new(false);
    let merged = workers.crew(
        64,
        |crew| {
            let mut merged = vec![];
            for g in 0..300 {
                // Helpers spin for some generations, sleep for others, are woken again.
                crew.keep_awake(g % 7 < 4);
                let mut got = vec![];
                crew.map_merge(
                    1 + g % 9,
                    |k| (g, k),
                    |k, r| {
                        assert_eq!(r, (g, k), "chunk {k} of generation {g}");
                        got.push(k);
                        true
                    },
                );
                assert_eq!(got, (0..1 + g % 9).collect::<Vec<_>>());
                merged.push(got.len());
            }
            merged
        },
        |stop| {
            beside_ran.store(true, Ordering::Relaxed);
            while !stop.load(Ordering::Relaxed) {
                std::hint::spin_loop();
            }
        },
    );
    assert_eq!(merged.iter().sum::<usize>(), (0..300).map(|g| 1 + g % 9).sum::<usize>());
    // With a helper (this machine has a second core), `beside` ran and was stopped.
    if crate::streams::available_threads() > 1 {
        assert!(beside_ran.load(Ordering::Relaxed));
    }
    // A stop: nothing after chunk 3 is merged, and no chunk runs after the call.
    let ran = AtomicUsize::new(0);
    workers.crew(
        64,
        |crew| {
            crew.keep_awake(true);
            let mut last = None;
            crew.map_merge(
                64,
                |k| {
                    ran.fetch_add(1, Ordering::Relaxed);
                    k
                },
                |k, _| {
                    last = Some(k);
                    k < 3
                },
            );
            assert_eq!(last, Some(3));
            let after = ran.load(Ordering::Relaxed);
            std::thread::sleep(std::time::Duration::from_millis(5));
            assert_eq!(ran.load(Ordering::Relaxed), after, "a chunk ran after the merge ended");
        },
        |_| {},
    );
}

/// Runs generations of 8 chunks on 2 threads, helpers awake, until a chunk panics on the
/// merging thread (`on_helper` false) or on a helper (true), or for at most 30 s: returns the
/// step's panic message, `None` if it did not panic.
fn panic_of_a_chunk(workers: &Workers, on_helper: bool) -> Option<String> {
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        workers.crew(
            8,
            |crew| {
                crew.keep_awake(true);
                let merging = std::thread::current().id();
                let start = std::time::Instant::now();
                while start.elapsed() < std::time::Duration::from_secs(30) {
                    crew.map_merge(
                        8,
                        |k| {
                            // Long enough (some microseconds) for a helper to come for a chunk.
                            let mut x = k as u64;
                            for i in 0..2_000 {
                                x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(i));
                            }
                            let here = std::thread::current().id() == merging;
                            assert!(here == on_helper, "chunk {k} fails");
                            x
                        },
                        |_, _| true,
                    );
                }
            },
            |_| {},
        )
    }));
    let e = r.err()?;
    let message = e.downcast_ref::<String>().cloned();
    Some(message.or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default())
}

#[test]
fn a_chunk_that_panics_ends_the_step_with_a_panic_not_a_hang() {
    let workers = Workers::new(2).unwrap();
    // On the merging thread: its own panic comes out.
    let message = panic_of_a_chunk(&workers, false).expect("the step panicked");
    assert!(message.contains("fails"), "{message}");
    // On a helper (with a second core, one takes chunks within the 30 s): the merging thread
    // sees the chunk will never come and panics, instead of waiting for it.
    if crate::streams::available_threads() > 1 {
        let message = panic_of_a_chunk(&workers, true).expect("the step panicked");
        assert!(message.contains("worker thread"), "{message}");
    }
    // The pool still works afterwards.
    let n = workers.crew(
        8,
        |crew| {
            let mut n = 0;
            crew.map_merge(
                8,
                |k| k,
                |_, k| {
                    n += k;
                    true
                },
            );
            n
        },
        |_| {},
    );
    assert_eq!(n, 28);
}
