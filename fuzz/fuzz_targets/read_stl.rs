//! Fuzz target: the STL reader, and the round trip through its writer.
#![no_main]

#[global_allocator]
static ALLOCATOR: empiq_fuzz::Counting = empiq_fuzz::Counting;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    empiq_fuzz::within_allocation_cap(data, |data| {
        empiq_fuzz::mesh_roundtrip(data, empiq_io::MeshFormat::Stl)
    });
});
