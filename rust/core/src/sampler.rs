//! The sigma-multiplier sampler (paper section 3) and the walk-run blend.
