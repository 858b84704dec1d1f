//! A box's uniform offsets drawn a row at a time: the same numbers, in the same order, as one
//! `rand::distributions::Uniform::new_inclusive(-h_i, h_i)` (rand 0.8) sampled per dimension,
//! but with the row's random words taken first and turned into offsets in a second pass.
//!
//! Why: drawn one `Uniform` at a time, each dimension's conversion (shift, exponent, subtract,
//! scale, shift by the low side, add the centre) sat in the generator's serial loop, about 22
//! instructions a dimension (perf: a quarter of the direct sampler's chunk loop). Taken apart,
//! the generator's loop is only its own steps, and the conversion is one loop without a
//! dependency between dimensions, which compilers vectorise (4 f64 a vector with AVX2). The
//! arithmetic of each value is unchanged (tested against `Uniform` below). Four words drawn
//! then turned into values at a time, in registers, measured slower natively (21.4 against
//! 20.2 ms for the direct sampler's 100,000, medians of 5 rounds: docs/figures-ga.md).

use rand::RngCore;

/// The bits of 1.0: a word's top 52 bits under this exponent are a value in [1, 2).
const ONE: u64 = 0x3FF0_0000_0000_0000;

/// Uniform offsets in [-h_i, h_i] per dimension i, as `Uniform::new_inclusive` makes them:
/// value = (v - 1) * scale_i + low_i with v in [1, 2) from a word's top 52 bits.
pub(super) struct Offsets {
    /// The low side, -h_i (score units).
    low: Vec<f64>,
    /// rand's scale: (h_i - low_i) / max_rand, stepped down an ulp at a time while the top
    /// value (max_rand, just under 1, times it, plus low) is past h_i.
    scale: Vec<f64>,
}

impl Offsets {
    /// Offsets within +- `half[i]` (each finite and >= 0).
    pub(super) fn new(half: &[f64]) -> Offsets {
        // The value just under 1 that the largest word gives: (2 - 2^-52) - 1.
        let max_rand = f64::from_bits((u64::MAX >> 12) | ONE) - 1.0;
        let scale = half
            .iter()
            .map(|&h| {
                debug_assert!(h.is_finite() && h >= 0.0, "half-width {h}");
                let (low, high) = (-h, h);
                let mut scale = (high - low) / max_rand;
                // As rand does: step the scale down an ulp at a time until the top value fits.
                // For these symmetric ranges it never steps (none of a million half-widths
                // from 1e-300 to 1e300 did), so no test reaches it; kept so that the arithmetic
                // is rand's in every case.
                while scale * max_rand + low > high {
                    scale = f64::from_bits(scale.to_bits() - 1);
                }
                scale
            })
            .collect();
        Offsets { low: half.iter().map(|&h| -h).collect(), scale }
    }

    /// Fills `words` from `rng`, one word a dimension in dimension order (as many as the
    /// per-dimension draws took).
    #[inline(always)]
    pub(super) fn words(rng: &mut impl RngCore, words: &mut [u64]) {
        for w in words {
            *w = rng.next_u64();
        }
    }

    /// x_i = centre_i + the offset of `words[i]`: the same sum, in the same order, as
    /// `centre_i + Uniform::sample`; and in the same pass the normalised point u_i = x_i
    /// `inv_width[i]` (as `Rules::normalise` makes it), so that x is not stored and read back.
    /// Every row a slice (not the centre as a closure): then the compiler knows that the rows
    /// written do not overlap the rows read, and checks no overlap at run time (which cost
    /// WebAssembly about 50 instructions a proposal).
    #[inline(always)]
    pub(super) fn place(
        &self,
        words: &[u64],
        centre: &[f64],
        inv_width: &[f64],
        x: &mut [f64],
        u: &mut [f64],
    ) {
        let n = x.len();
        let (words, low, scale) = (&words[..n], &self.low[..n], &self.scale[..n]);
        let (centre, inv_width, u) = (&centre[..n], &inv_width[..n], &mut u[..n]);
        for i in 0..n {
            let v = f64::from_bits((words[i] >> 12) | ONE) - 1.0;
            x[i] = centre[i] + (v * scale[i] + low[i]);
            u[i] = x[i] * inv_width[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::distributions::{Distribution, Uniform};
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    /// A generator that hands out given words, to reach the ends of the range.
    struct Words(std::vec::IntoIter<u64>);
    impl RngCore for Words {
        fn next_u32(&mut self) -> u32 {
            self.next_u64() as u32
        }
        fn next_u64(&mut self) -> u64 {
            self.0.next().expect("enough words")
        }
        fn fill_bytes(&mut self, _: &mut [u8]) {
            unreachable!()
        }
        fn try_fill_bytes(&mut self, _: &mut [u8]) -> Result<(), rand::Error> {
            unreachable!()
        }
    }

    #[test]
    fn offsets_are_uniforms_values_bit_for_bit() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        // Half-widths as the sampler makes them, odd ones, and the degenerate 0.
        let mut half: Vec<f64> =
            (0..200).map(|i| (1.0 - 0.8) * (0.01 + i as f64 * 0.37) * (1.0 - 1e-12)).collect();
        half.extend([0.0, 1e-300, 3.0e-5, 1.0, 2.5, 1e6, f64::MIN_POSITIVE, 0.1 + 0.2]);
        let uniforms: Vec<_> = half.iter().map(|&h| Uniform::new_inclusive(-h, h)).collect();
        let centre: Vec<f64> = (0..half.len()).map(|i| (i as f64 * 0.731).sin() * 3.0).collect();
        let n = half.len();
        let edges = [0, u64::MAX, 1 << 12, (1 << 12) - 1, u64::MAX - (1 << 12), 1 << 63];
        let mut rows: Vec<Vec<u64>> = edges.iter().map(|&w| vec![w; n]).collect();
        rows.extend((0..300).map(|_| (0..n).map(|_| rng.next_u64()).collect()));
        for row in rows {
            for n in [n, 20, 7, 3, 1] {
                let mut x = vec![0.0; n];
                let offsets = Offsets::new(&half[..n]);
                let (mut words, mut u) = (vec![0; n], vec![0.0; n]);
                let inv_width: Vec<f64> = (0..n).map(|i| 1.0 / (0.5 + i as f64)).collect();
                Offsets::words(&mut Words(row.clone().into_iter()), &mut words);
                offsets.place(&words, &centre, &inv_width, &mut x, &mut u);
                let mut from = Words(row.clone().into_iter());
                for (i, un) in uniforms[..n].iter().enumerate() {
                    let want = centre[i] + un.sample(&mut from);
                    assert_eq!(
                        x[i].to_bits(),
                        want.to_bits(),
                        "dimension {i} of {n}, half {}",
                        half[i]
                    );
                    assert_eq!(u[i].to_bits(), (want * inv_width[i]).to_bits());
                }
            }
        }
    }
}
