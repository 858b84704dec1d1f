//! Finding the trials in a data folder, their labels, and which trial counts once across formats.
