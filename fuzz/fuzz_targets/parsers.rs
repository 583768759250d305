//! Fuzz target: the `--stop`, `--imfs` and `--gain` parsers.
#![no_main]

#[global_allocator]
static ALLOCATOR: empiq_fuzz::Counting = empiq_fuzz::Counting;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    empiq_fuzz::within_allocation_cap(data, |data| empiq_fuzz::parsers(data));
});
