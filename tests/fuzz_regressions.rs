//! Replays every input kept under tests/fuzz/regressions/<target>/ (inputs the fuzzer once found
//! to break the contract, and small hand-made ones) through the same decoder the fuzz targets use,
//! on the stable toolchain, as part of `cargo test`. Also replays the committed seed corpus.
//! Inputs named `slow-*` are replayed only by release builds (`cargo test --release`).

#[path = "support/fmi_calls.rs"]
mod fmi_calls;

use std::path::{Path, PathBuf};

fn inputs(kind: &str, target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz")
        .join(kind)
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    files.retain(|p| p.file_name().is_some_and(|n| !n.to_string_lossy().starts_with('.')));
    files.sort();
    files
}

/// The kept inputs, and with FUZZ_REPLAY_CORPUS=1 the whole local corpus too (tests/fuzz/corpus/,
/// not committed: for valgrind and sanitizer runs over everything a campaign found).
fn replay(target: &str, run: fn(&[u8])) -> usize {
    let mut n = 0;
    let mut kinds = vec!["regressions", "seeds"];
    if std::env::var_os("FUZZ_REPLAY_CORPUS").is_some() {
        kinds.push("corpus");
    }
    for kind in kinds {
        for p in inputs(kind, target) {
            // Inputs named slow-* take seconds in a release build (a hang once, now bounded):
            // replayed by release builds and by the fuzz runs of tests/reliability_ci.sh.
            let slow = p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("slow-"));
            if slow && cfg!(debug_assertions) {
                continue;
            }
            let data = std::fs::read(&p).unwrap();
            let result = std::panic::catch_unwind(|| run(&data));
            assert!(result.is_ok(), "{} breaks the FMI contract", p.display());
            n += 1;
        }
    }
    n
}

#[test]
fn call_sequences_found_by_the_fuzzer_keep_the_contract() {
    assert!(
        replay("calls", |d| {
            fmi_calls::run_calls(d);
        }) > 0,
        "no inputs to replay"
    );
    // The seeds reach stepping: the decoder means what the seeds were written to say.
    for p in inputs("seeds", "calls") {
        let (calls, steps) = fmi_calls::run_calls(&std::fs::read(&p).unwrap());
        assert!(
            calls > 10 && steps >= 10,
            "{}: {calls} calls, {steps} steps",
            p.display()
        );
    }
}

#[test]
fn serialized_states_found_by_the_fuzzer_keep_the_contract() {
    assert!(
        replay("deserialize", fmi_calls::run_deserialize) > 0,
        "no inputs to replay"
    );
}

#[test]
fn resource_locations_found_by_the_fuzzer_keep_the_contract() {
    assert!(replay("uri", fmi_calls::run_uri) > 0, "no inputs to replay");
}

/// Every model's valid state, deserialized and stepped on: the harness's own check of the checks.
#[test]
fn a_valid_state_of_every_model_deserializes_and_steps() {
    for model in 0..marine_fmus::registry::MODELS.len() {
        let mut data = vec![model as u8, 2];
        data.extend(fmi_calls::serialized_state(model, 2));
        fmi_calls::run_deserialize(&data);
    }
}

/// Writes the deserialize target's seeds (a valid state of every model); run by hand with
/// `cargo test --test fuzz_regressions -- --ignored write_deserialize_seeds`.
#[test]
#[ignore]
fn write_deserialize_seeds() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/seeds/deserialize");
    for (model, e) in marine_fmus::registry::MODELS.iter().enumerate() {
        for mode in [0u8, 3] {
            let mut data = vec![model as u8, mode];
            data.extend(fmi_calls::serialized_state(model, 2));
            std::fs::write(dir.join(format!("{}_{mode}", e.info.identifier)), data).unwrap();
        }
    }
}
