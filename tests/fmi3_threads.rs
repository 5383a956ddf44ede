//! Many FMI 3.0 instances on many threads (the FMI 3.0 counterpart of c_api.rs's
//! `instances_on_threads_are_independent`): every model, in co-simulation and in model exchange,
//! two instances each with different step sizes, run one after another and then all at once on
//! one thread each; every Float64 after every step is the same bits either way.

#[path = "support/fmi_calls.rs"]
mod fmi_calls;

use fmi_calls::fmi3::{self, Inst};
use fmi_calls::Held;
use marine_fmus::fmi3::exports::*;
use marine_fmus::registry::MODELS;
use marine_fmus::variables::states;

const STEPS: usize = 20;

/// Every Float64 (time and the event indicators too) as bits, read with fmi3OK.
fn outputs(inst: &Inst) -> Vec<u64> {
    let (s, xs) = inst.all_reals();
    assert_eq!(s, 0, "{:?}", inst.messages.lock().unwrap());
    xs.iter().map(|(_, x)| x.to_bits()).collect()
}

/// One instance's run: co-simulation by fmi3DoStep of 0.05 (variant + 1) s, model exchange by
/// explicit Euler steps of 1 (variant + 1) ms; the outputs after every step.
fn run(model: usize, me: bool, variant: usize) -> Vec<u64> {
    let inst = fmi3::instantiate_as(model, me, false);
    fmi3::init(&inst);
    let mut out = Vec::new();
    if me {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (true, true, true, true, true, 0.0);
        assert_eq!(
            fmi3UpdateDiscreteStates(inst.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t),
            0
        );
        assert_eq!(fmi3EnterContinuousTimeMode(inst.c), 0);
        let nx = states(MODELS[model].info.variables).len();
        let h = 1e-3 * (variant + 1) as f64;
        let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
        for k in 0..STEPS {
            assert_eq!(fmi3GetContinuousStates(inst.c, x.as_mut_ptr(), nx), 0);
            assert_eq!(fmi3GetContinuousStateDerivatives(inst.c, dx.as_mut_ptr(), nx), 0);
            assert_eq!(fmi3SetTime(inst.c, (k + 1) as f64 * h), 0);
            let next: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + h * d).collect();
            assert_eq!(fmi3SetContinuousStates(inst.c, next.as_ptr(), nx), 0);
            let (mut event, mut terminate) = (true, true);
            assert_eq!(fmi3CompletedIntegratorStep(inst.c, true, &mut event, &mut terminate), 0);
            out.extend(outputs(&inst));
        }
    } else {
        let h = 0.05 * (variant + 1) as f64;
        for k in 0..STEPS {
            assert_eq!(
                fmi3::do_step(&inst, k as f64 * h, h),
                0,
                "{:?}",
                inst.messages.lock().unwrap()
            );
            out.extend(outputs(&inst));
        }
    }
    inst.free();
    out
}

#[test]
fn many_fmi3_instances_on_many_threads_are_independent() {
    // Plain loops (a nested flat_map over bool arrays here made valgrind see an uninitialised
    // read inside the iterator adapters of the test itself).
    let mut runs: Vec<(usize, bool, usize)> = Vec::new();
    for m in 0..MODELS.len() {
        for me in [false, true] {
            for v in 0..2 {
                runs.push((m, me, v));
            }
        }
    }
    let alone: Vec<Vec<u64>> = runs.iter().map(|&(m, me, v)| run(m, me, v)).collect();
    let together: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = runs.iter().map(|&(m, me, v)| s.spawn(move || run(m, me, v))).collect();
        handles.into_iter().map(|t| t.join().unwrap()).collect()
    });
    for (i, &(m, me, v)) in runs.iter().enumerate() {
        let id = MODELS[m].info.identifier;
        assert_eq!(alone[i], together[i], "{id} (ME {me}, variant {v}) differs on a thread");
    }
    // The two variants of each model and interface differ: a mix-up between instances would show.
    for pair in alone.chunks(2) {
        assert_ne!(pair[0], pair[1]);
    }
    assert_eq!(runs.len(), 4 * MODELS.len());
}
