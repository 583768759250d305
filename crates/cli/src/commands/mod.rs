//! One module per subcommand; each has an `Args` struct (clap derive, with an
//! example in its help) and a `run` function returning an exit code.

pub mod check;
pub mod decompose;
pub mod demo;
pub mod export;
pub mod filter;
pub mod info;
pub mod param;
pub mod reconstruct;
pub mod render;
pub mod view;

/// Settings shared by every subcommand.
pub struct Context {
    /// No progress bars, no chatter.
    pub quiet: bool,
}
