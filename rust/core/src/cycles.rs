//! Foot contacts, one gait cycle from a left heel strike to the next, resampled to 64 frames.
