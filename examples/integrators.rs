//! Cost and accuracy of each integrator on paper 000's Test 1 (cplane, 720 s, 1 s communication
//! steps), through the `Model` trait without an FMI host in between:
//! `cargo run --release --example integrators` (`-- 0 3`: only those methods). Prints, per method
//! and tolerance setting, the stepping CPU time (the best of five runs), the work counters and the
//! largest deviation of the height from a tight reference solution (Dormand-Prince at rtol 1e-12).

use marine_fmus::model::{Log, Model};
use marine_fmus::variables::{Value, Values};
#[path = "../tests/support/in_process.rs"]
#[allow(unused)]
mod in_process;

use in_process::cpu_seconds;

fn vr(name: &str) -> u32 {
    in_process::vr("cplane", name)
}

fn set(v: &mut Values, name: &str, value: Value) {
    *v.get_mut(vr(name)).unwrap() = value;
}

fn start(parameters: &[(&str, Value)]) -> (Box<dyn Model>, Values) {
    in_process::start("cplane", parameters)
}

fn trim(height: f64) -> (f64, f64) {
    let (_, v) = start(&[("height_start", Value::Real(height))]);
    (v.real(vr("trim_delta_wingtip")), v.real(vr("trim_delta_canard")))
}

/// Test 1; returns the height at every communication point and the stepping time (s).
fn test1(parameters: &[(&str, Value)], high: (f64, f64), low: (f64, f64)) -> (Vec<f64>, f64, Values) {
    let (mut model, mut v) = start(parameters);
    let mut log = Log::default();
    let mut heights = vec![v.real(vr("height"))];
    let clock = cpu_seconds();
    for k in 0..720 {
        let (tips, canard) = if k < 360 { high } else { low };
        set(&mut v, "delta_wingtip_port", Value::Real(tips));
        set(&mut v, "delta_wingtip_starboard", Value::Real(tips));
        set(&mut v, "delta_canard", Value::Real(canard));
        model.step(&mut v, k as f64, 1.0, &mut log).unwrap();
        heights.push(v.real(vr("height")));
    }
    (heights, cpu_seconds() - clock, v)
}

fn main() {
    let (high, low) = (trim(5.0), trim(3.5));
    let tight = [
        ("integrator", Value::Integer(1)),
        ("rtol", Value::Real(1e-12)),
        ("atol", Value::Real(1e-12)),
    ];
    // `-- 0 2` runs only those methods (indices into METHODS), e.g. for a profiler.
    let only: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let (reference, _, _) = test1(&tight, high, low);
    let methods = marine_fmus::numerics::ode::METHODS;
    // Each method at the cplane defaults (rtol 1e-7, atol 1e-8) and at the previous ones (1e-6,
    // 1e-7): the Rosenbrock (2,3) pair at 1e-6 / 1e-7 is the accuracy to match.
    let settings = [(1e-7, 1e-8), (1e-6, 1e-7)];
    println!("paper 000 Test 1, 720 s simulated, 1 s communication steps");
    println!(
        "{:<40} {:>6} {:>6} {:>8} {:>7} {:>8} {:>11}",
        "integrator", "rtol", "atol", "cpu ms", "steps", "rhs", "max |dh| m"
    );
    for (index, (name, _)) in methods
        .iter()
        .enumerate()
        .filter(|(i, _)| only.is_empty() || only.contains(i))
    {
        for &(rtol, atol) in &settings {
            let mut best = f64::INFINITY;
            let mut result = None;
            let parameters = [
                ("integrator", Value::Integer(index as i32)),
                ("rtol", Value::Real(rtol)),
                ("atol", Value::Real(atol)),
            ];
            // The explicit method is slow: one run of it, five of the others (the best CPU time).
            for _ in 0..if *name == "DormandPrince45" { 1 } else { 5 } {
                let (h, seconds, v) = test1(&parameters, high, low);
                best = best.min(seconds);
                result = Some((h, v));
            }
            let (h, v) = result.unwrap();
            let err = h.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            println!(
                "{:<40} {:>6.0e} {:>6.0e} {:>8.1} {:>7} {:>8} {:>11.2e}",
                name,
                rtol,
                atol,
                best * 1e3,
                v.real(vr("internal_steps")),
                v.real(vr("rhs_evaluations")),
                err
            );
        }
    }
}
