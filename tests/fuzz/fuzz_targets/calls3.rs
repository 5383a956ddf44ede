//! Fuzz target `calls3`: sequences of fmi3 calls; see tests/support/fmi3_calls.rs (`run_calls`) for
//! what an input means and what is checked. A target of its own rather than a standard byte in
//! `calls`: the committed and local corpora of `calls` keep their meaning, and each standard has its
//! own corpus, coverage figures and CI budget.
#![no_main]

#[path = "../../support/fmi_calls.rs"]
mod fmi_calls;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    fmi_calls::fmi3::run_calls(data);
});
