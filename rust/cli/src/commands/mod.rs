//! One module per command family.
pub mod evaluate;
pub mod export;
pub mod footlock;
pub mod generate;
pub mod metrics;
pub mod model;
pub mod sliding;

/// Every command returns this: a message for the user, printed once by `main`.
pub type CmdResult = Result<(), Box<dyn std::error::Error>>;
