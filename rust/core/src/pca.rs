//! PCA (the paper's KL transform) through nalgebra: mean, components, eigenvalues, scores.
