//! Fuzz target: the `.emq` decoder, and the round trip through the encoder.
#![no_main]

#[global_allocator]
static ALLOCATOR: empiq_fuzz::Counting = empiq_fuzz::Counting;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    empiq_fuzz::within_allocation_cap(data, |data| empiq_fuzz::emq_roundtrip(data));
});
