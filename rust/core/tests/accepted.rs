//! The accepted set keeps vectors distinct bit for bit: every new vector is added once, every
//! repeat and every banned vector is refused, through the key table's growth from an empty set
//! (several rebuilds) and in a set reserved for its target; vectors that differ in one bit of
//! one score are both kept.

use eigengait_core::fuzzy::Evaluation;
use eigengait_core::ga::Accepted;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const E: Evaluation = Evaluation { y: 0.5, sample: Some(0) };

fn vectors(n: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(|_| (0..dims).map(|_| rng.gen_range(-3.0..3.0)).collect()).collect()
}

fn check(mut set: Accepted, dims: usize) {
    let xs = vectors(30_000, dims, 5);
    let banned = &xs[..50];
    for b in banned {
        set.ban(b);
    }
    for x in &xs {
        set.insert(x, E);
    }
    assert_eq!(set.len(), xs.len() - banned.len(), "each new vector once, no banned one");
    for (i, x) in xs[banned.len()..].iter().enumerate() {
        assert_eq!(set.row(i), &x[..], "rows in the order accepted");
        assert!(!set.insert(x, E), "a repeat is refused");
    }
    for b in banned {
        assert!(!set.insert(b, E), "a banned vector is refused");
    }
    // One bit apart: a different vector, kept.
    let mut near = xs[100].clone();
    near[dims - 1] = f64::from_bits(near[dims - 1].to_bits() ^ 1);
    assert!(set.insert(&near, E));
    assert!(!set.insert(&near, E));
    // Zero and negative zero differ in their bits: both kept, as the old table did.
    let zero = vec![0.0; dims];
    let mut negative = zero.clone();
    negative[0] = -0.0;
    assert!(set.insert(&zero, E) && set.insert(&negative, E));
    assert_eq!(set.len(), xs.len() - banned.len() + 3);
}

#[test]
fn distinct_from_an_empty_set_through_growth() {
    check(Accepted::new(20), 20);
    check(Accepted::new(3), 3);
}

#[test]
fn distinct_in_a_reserved_set() {
    check(Accepted::with_capacity(20, 30_000), 20);
}
