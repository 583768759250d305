//! libFuzzer support for empiquency: the invariants (`checks`, shared with the
//! main workspace's `tests/fuzz_replay.rs`) and the counting allocator the
//! targets install (`counting`).

mod checks;
mod counting;

pub use checks::*;
pub use counting::*;
