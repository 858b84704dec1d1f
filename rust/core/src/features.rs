//! The feature vector of one gait cycle (layout in docs/CONTRACTS.md) and back.
