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
fn fmi3_call_sequences_found_by_the_fuzzer_keep_the_contract() {
    assert!(
        replay("calls3", |d| {
            fmi_calls::fmi3::run_calls(d);
        }) > 0,
        "no inputs to replay"
    );
    // The seeds reach stepping (doSteps, or model exchange's integrator steps).
    for p in inputs("seeds", "calls3") {
        let (calls, steps) = fmi_calls::fmi3::run_calls(&std::fs::read(&p).unwrap());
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

/// The calls3 target's seeds, each a call sequence in the decoder's bytes
/// (`tests/support/fmi3_calls.rs`, `one_call`): the first byte of a call is its operation, the
/// second the instance slot, then its arguments. Run by hand with
/// `cargo test --test fuzz_regressions -- --ignored write_calls3_seeds`.
#[test]
#[ignore]
fn write_calls3_seeds() {
    // An instance made the right way (operation 1 on an empty slot): model, interface (1 = ME).
    let make = |k: u8, model: u8, me: u8| vec![1, k, model, me];
    // fmi3EnterInitializationMode without tolerance or stop time from t = 0, then Exit.
    let init = |k: u8| vec![2, k, 0, 3, 1, 0, 2, 3, k];
    // Eight fmi3DoSteps of 0.1 s from the instance's time, out-arguments given.
    let steps = |k: u8| {
        let mut v = vec![16, k, 7, 9];
        for _ in 0..8 {
            v.extend([2, 1]);
        }
        v
    };
    // fmi3SetFloat64 of three scalar Float64 references (the decoder's picks 0, 5, 9) at their
    // start values.
    let set = |k: u8| vec![6, k, 3, 0, 5, 9, 3, 10, 10, 10, 0];
    // fmi3GetFloat64 of two references, with the right nValues; every Float64 at once.
    let get = |k: u8| vec![8, k, 2, 1, 7, 3, 31, k];
    // FMU state: get a new one, serialize and deserialize it undamaged, set it back, free it.
    let state = |k: u8| vec![17, k, 1, 20, k, 0, 1, 3, 18, k, 2, 19, k, 2];
    // Model exchange after initialisation: fmi3UpdateDiscreteStates, fmi3EnterContinuousTimeMode,
    // then explicit Euler steps of 1 ms and the event indicators.
    let continuous = |k: u8, n: usize| {
        let mut v = vec![25, k, 1, 1, 25, k, 2];
        for _ in 0..n {
            v.extend([27, k, 6]);
        }
        v.extend([26, k, 1, 4, 1]);
        v
    };
    let mut seeds: Vec<(&str, Vec<u8>)> = Vec::new();
    // Co-simulation of ocean and yacht_pid side by side, with state and values.
    let mut a = [make(0, 0, 0), make(1, 1, 0), init(0), init(1), set(0), set(1)].concat();
    a.extend([steps(0), steps(1), get(0), get(1), state(0), steps(1)].concat());
    seeds.push(("cs_ocean_yacht_pid", a));
    // Co-simulation of the models with arrays (cplane's eigenvalues, the flying yacht's forces).
    let b = [
        make(0, 2, 0),
        make(1, 4, 0),
        init(0),
        init(1),
        get(0),
        get(1),
        steps(0),
        steps(1),
        state(1),
        get(0),
    ]
    .concat();
    seeds.push(("cs_cplane_flying_yacht", b));
    // Model exchange of cplane_depth (event indicators) and the catamaran.
    let c = [
        make(0, 5, 1),
        make(1, 3, 1),
        init(0),
        init(1),
        continuous(0, 6),
        continuous(1, 6),
        get(0),
        state(0),
        get(1),
    ]
    .concat();
    seeds.push(("me_cplane_depth_catamaran", c));
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/seeds/calls3");
    std::fs::create_dir_all(&dir).unwrap();
    for (name, data) in seeds {
        let (calls, steps) = fmi_calls::fmi3::run_calls(&data);
        eprintln!("{name}: {} bytes, {calls} calls, {steps} steps", data.len());
        std::fs::write(dir.join(name), data).unwrap();
    }
}
