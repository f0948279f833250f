#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| casteljau_fuzz::mesh::run(data));
