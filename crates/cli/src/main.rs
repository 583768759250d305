//! The empiq command line.
fn main() {}
