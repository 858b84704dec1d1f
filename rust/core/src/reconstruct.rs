//! Rebuilding a motion from scores: the paper's reconstruction with the winning sample's higher components, or from the mean.
