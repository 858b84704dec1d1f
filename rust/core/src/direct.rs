//! An exact uniform sampler of the acceptance region (Y >= threshold), a union of boxes around the samples.
