//! Fuzz target `calls`: see tests/support/fmi_calls.rs (`run_calls`) for what an input means and what
//! is checked.
#![no_main]

#[path = "../../support/fmi_calls.rs"]
mod fmi_calls;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    fmi_calls::run_calls(data);
});
