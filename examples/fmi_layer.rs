//! The FMI layer's own cost per call, without a host language in between: `fmi2DoStep` and
//! `fmi3DoStep` through the exported C functions, against the model's step called directly through
//! the `Model` trait (what the layer adds: the trampoline, the table of calls, the undo record, the
//! output checks; FMI 3.0 also its out-arguments). `cargo run --release --example fmi_layer`; CPU
//! time, the best of seven rounds of 200 000 calls.

use marine_fmus::fmi2::exports::*;
use marine_fmus::fmi3::exports::*;
use marine_fmus::model::Log;
use marine_fmus::registry::MODELS;
use std::ffi::CString;
#[path = "../tests/support/fmi_calls.rs"]
#[allow(unused)]
mod fmi_calls;
#[path = "../tests/support/in_process.rs"]
#[allow(unused)]
mod in_process;

use in_process::cpu_seconds;

const CALLS: usize = 200_000;

fn best(mut round: impl FnMut() -> f64) -> f64 {
    (0..7).map(|_| round()).fold(f64::INFINITY, f64::min) / CALLS as f64
}

fn main() {
    println!(
        "{:10} {:>16} {:>16} {:>14} {:>16} {:>14}",
        "FMU", "model step (ns)", "fmi2DoStep (ns)", "layer (ns)", "fmi3DoStep (ns)", "layer (ns)"
    );
    for (index, e) in MODELS.iter().enumerate() {
        let id = e.info.identifier;
        if !matches!(id, "ocean" | "yacht_pid") {
            continue; // the vehicles' steps cost microseconds to milliseconds: the layer is noise there
        }
        let h = e.info.default_experiment.step;
        let (mut model, mut values) = in_process::start(id, &[]);
        let mut t = 0.0;
        let direct = best(|| {
            let clock = cpu_seconds();
            for _ in 0..CALLS {
                model.step(&mut values, t, h, &mut Log::default()).unwrap();
                t += h;
            }
            cpu_seconds() - clock
        });
        let inst = fmi_calls::instantiate_good(index);
        fmi_calls::init(&inst);
        let mut t = 0.0;
        let through = best(|| {
            let clock = cpu_seconds();
            for _ in 0..CALLS {
                fmi2DoStep(inst.c, t, h, 1);
                t += h;
            }
            cpu_seconds() - clock
        });
        let token = CString::new(marine_fmus::registry::token_of(e.info)).unwrap();
        let name = CString::new("bench").unwrap();
        let null = std::ptr::null_mut();
        let c3 = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            null,
            None,
            None,
        );
        assert_eq!(fmi3EnterInitializationMode(c3, false, 0.0, 0.0, false, 0.0), 0);
        assert_eq!(fmi3ExitInitializationMode(c3), 0);
        let mut t = 0.0;
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        let through3 = best(|| {
            let clock = cpu_seconds();
            for _ in 0..CALLS {
                fmi3DoStep(c3, t, h, true, &mut event, &mut terminate, &mut early, &mut last);
                t += h;
            }
            cpu_seconds() - clock
        });
        fmi3FreeInstance(c3);
        println!(
            "{id:10} {:16.1} {:16.1} {:14.1} {:16.1} {:14.1}",
            direct * 1e9,
            through * 1e9,
            (through - direct) * 1e9,
            through3 * 1e9,
            (through3 - direct) * 1e9
        );
    }
}
