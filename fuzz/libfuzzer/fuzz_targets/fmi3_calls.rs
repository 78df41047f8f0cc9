#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| gannet_fuzz::fmi3_calls::run(data));
