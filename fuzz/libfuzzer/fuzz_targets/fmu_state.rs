#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| gannet_fuzz::fmu_state::run(data));
