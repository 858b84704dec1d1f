//! Naturalness measured: foot skating, ground penetration, joint range, loop jump.
