#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| gannet_fuzz::fmi2_calls::run(data));
