//! Memory stays flat over many cycles (issue 11): per FMU of the registry and per standard, 1e4
//! FMU state get/set/serialize/deserialize/free cycles and 1e3 instantiate/initialise/free cycles
//! (FMI 3.0's alternate co-simulation and model exchange). The resident set size is read from
//! /proc/self/statm after a warm-up and again at the end; one leaked state or instance per cycle
//! would add megabytes. One test in its own binary, so no other test's allocations run beside it.

#[path = "support/fmi_calls.rs"]
mod fmi_calls;

use fmi_calls::fmi3;
use marine_fmus::fmi2::exports::*;
use marine_fmus::fmi3::exports::*;
use marine_fmus::registry::MODELS;
use std::ffi::c_char;
use std::time::Instant;

fn rss_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

/// One save / restore / serialize / deserialize / free cycle.
fn state_cycle(inst: &fmi_calls::Inst) {
    let c = inst.c;
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut s), 0);
    assert_eq!(fmi2SetFMUstate(c, s), 0);
    let mut size = 0;
    assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), 0);
    let mut bytes = vec![0u8; size];
    assert_eq!(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut c_char, size), 0);
    let mut d: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, size, &mut d),
        0
    );
    assert_eq!(fmi2SetFMUstate(c, d), 0);
    assert_eq!(fmi2FreeFMUstate(c, &mut s), 0);
    assert_eq!(fmi2FreeFMUstate(c, &mut d), 0);
}

fn instance_cycle(model: usize) {
    let inst = fmi_calls::instantiate_good(model);
    fmi_calls::init(&inst);
    assert_eq!(fmi2DoStep(inst.c, 0.0, 0.1, 1), 0);
    fmi2FreeInstance(inst.c);
}

/// FMI 3.0's save / restore / serialize / deserialize / free cycle.
fn state_cycle3(inst: &fmi3::Inst) {
    let c = inst.c;
    let mut s: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(fmi3GetFMUState(c, &mut s), 0);
    assert_eq!(fmi3SetFMUState(c, s), 0);
    let mut size = 0;
    assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), 0);
    let mut bytes = vec![0u8; size];
    assert_eq!(fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size), 0);
    let mut d: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut d), 0);
    assert_eq!(fmi3SetFMUState(c, d), 0);
    assert_eq!(fmi3FreeFMUState(c, &mut s), 0);
    assert_eq!(fmi3FreeFMUState(c, &mut d), 0);
}

/// An FMI 3.0 instance made, initialised, advanced once and freed: co-simulation by a step, model
/// exchange by its event iteration and the derivatives in continuous-time mode.
fn instance_cycle3(model: usize, me: bool) {
    let inst = fmi3::instantiate_as(model, me, false);
    fmi3::init(&inst);
    if me {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (true, true, true, true, true, 0.0);
        assert_eq!(
            fmi3UpdateDiscreteStates(inst.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t),
            0
        );
        assert_eq!(fmi3EnterContinuousTimeMode(inst.c), 0);
        let nx = marine_fmus::variables::states(MODELS[model].info.variables).len();
        let mut dx = vec![0.0; nx];
        assert_eq!(fmi3GetContinuousStateDerivatives(inst.c, dx.as_mut_ptr(), nx), 0);
    } else {
        assert_eq!(fmi3::do_step(&inst, 0.0, 0.1), 0);
    }
    fmi3FreeInstance(inst.c);
}

/// Runs `cycle` `warm` times, then `n` times, and gives the growth of the resident set (KiB).
fn growth(n: usize, warm: usize, mut cycle: impl FnMut()) -> i64 {
    for _ in 0..warm {
        cycle();
    }
    let before = rss_kib();
    for _ in 0..n {
        cycle();
    }
    rss_kib() as i64 - before as i64
}

/// Growth allowed over a whole run (KiB): allocator noise, far below one leaked object per cycle
/// (a state is 0.4 to 4 KiB, so 1e4 leaked states are 4 to 40 MiB).
const FLAT_KIB: i64 = 1024;

#[test]
fn state_and_instance_cycles_keep_memory_flat() {
    // The counts in a release build (`cargo test --release --test memory_cycles`); a 50th
    // of them in the debug build of `cargo test --workspace`, where the initialisations (cplane's
    // trim, the flying yacht's steady state) are some 25 times slower: a smoke test there, the
    // release run is the measurement. CYCLES_STATES / CYCLES_INSTANCES override both.
    let scale = if cfg!(debug_assertions) { 50 } else { 1 };
    let states: usize = std::env::var("CYCLES_STATES").map_or(10_000 / scale, |v| v.parse().unwrap());
    let instances: usize = std::env::var("CYCLES_INSTANCES").map_or(1_000 / scale, |v| v.parse().unwrap());
    for (model, e) in MODELS.iter().enumerate() {
        let id = e.info.identifier;
        let inst = fmi_calls::instantiate_good(model);
        fmi_calls::init(&inst);
        assert_eq!(fmi2DoStep(inst.c, 0.0, 0.1, 1), 0);
        flat(id, "FMI 2.0 state", states, || state_cycle(&inst));
        fmi2FreeInstance(inst.c);
        flat(id, "FMI 2.0 instantiate/initialise/step/free", instances, || {
            instance_cycle(model)
        });
        let inst = fmi3::instantiate_as(model, false, false);
        fmi3::init(&inst);
        assert_eq!(fmi3::do_step(&inst, 0.0, 0.1), 0);
        flat(id, "FMI 3.0 state", states, || state_cycle3(&inst));
        fmi3FreeInstance(inst.c);
        let mut k = 0;
        flat(
            id,
            "FMI 3.0 instantiate/initialise/advance/free (CS and ME)",
            instances,
            || {
                k += 1;
                instance_cycle3(model, k % 2 == 0)
            },
        );
    }
}

/// `n` cycles after a warm-up of a tenth grow the resident set by less than [`FLAT_KIB`].
fn flat(id: &str, what: &str, n: usize, cycle: impl FnMut()) {
    let t = Instant::now();
    let g = growth(n, n / 10, cycle);
    eprintln!(
        "{id}: {n} {what} cycles, RSS growth {g} KiB, {:.1} s",
        t.elapsed().as_secs_f64()
    );
    assert!(g < FLAT_KIB, "{id}: {n} {what} cycles grew the RSS by {g} KiB");
}
