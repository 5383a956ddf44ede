//! Soak: every FMU of the registry runs a long simulated time (24 h by default) through the
//! exported C functions, with its Real inputs on a seeded random walk inside their declared ranges
//! (changed every communication step), on several instances in parallel threads. It stops with an
//! error at the first fmi2Error, fmi2Discard or non-finite Real; it reports the resident memory
//! at 10 % of the run and at its end, and checks that two threads given the same seed compute the
//! same outputs bit for bit (a hash of every Real read).
//!
//! ```sh
//! cargo run --release --example soak -- [--hours 24] [--threads 3] [--seed 1] [--model ID]...
//!     [--integer NAME=VALUE]... [--real NAME=VALUE]...
//! ```
//!
//! `--integer` and `--real` set a parameter of that name before initialisation, in every FMU that
//! has it (e.g. `--integer integrator=3`).
//!
//! Inputs without a declared range walk within start +- 10 max(|start|, 1) (yacht_pid's
//! measurements, ocean's query point). Integer and Boolean inputs keep their start values. The step
//! is the model's default experiment step.

#[path = "../tests/support/fmi_calls.rs"]
#[allow(unused)]
mod fmi_calls;

use marine_fmus::fmi2::exports::*;
use marine_fmus::hash::{fnv1a64, FNV_BASIS};
use marine_fmus::numerics::rng::SplitMix64;
use marine_fmus::registry::MODELS;
use marine_fmus::variables::{Causality, VarType};
use std::io::Write;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;

struct Walk {
    vr: u32,
    lo: f64,
    hi: f64,
    sigma: f64,
    x: f64,
}

/// The Real inputs of `model` and their ranges.
fn walks(model: usize) -> Vec<Walk> {
    MODELS[model]
        .info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input && v.var_type() == VarType::Real)
        .map(|(vr, v)| {
            let start = match v.start {
                marine_fmus::variables::Start::Real(Some(s)) => s,
                _ => 0.0,
            };
            let span = 10.0 * start.abs().max(1.0);
            let (lo, hi) = (v.min.unwrap_or(start - span), v.max.unwrap_or(start + span));
            Walk {
                vr: vr as u32,
                lo,
                hi,
                sigma: 0.002 * (hi - lo),
                x: start.clamp(lo, hi),
            }
        })
        .collect()
}

/// A standard normal number (Box-Muller).
fn normal(rng: &mut SplitMix64) -> f64 {
    let u1 = rng.next_f64().max(1e-300);
    let u2 = rng.next_f64();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// One instance's run; returns the hash of every Real it read. `done` counts communication steps.
fn run(model: usize, seed: u64, steps: u64, h: f64, sets: &[(String, f64)], done: &AtomicU64) -> Result<u64, String> {
    let id = MODELS[model].info.identifier;
    // loggingOn: a discarded step's message reaches the logger and the report.
    let inst = fmi_calls::instantiate_logging(model, true);
    // logCalls off: its messages (each call's arguments and results, formatted) are left out of
    // the report anyway, and formatting them took about a sixth of flying_yacht's soak (callgrind).
    let calls = std::ffi::CString::new(marine_fmus::fmi2::Category::Calls.name()).unwrap();
    assert_eq!(
        fmi2SetDebugLogging(inst.c, 0, 1, &calls.as_ptr()),
        0,
        "{id}: fmi2SetDebugLogging"
    );
    let variables = MODELS[model].info.variables;
    for (name, value) in sets {
        let Some(vr) = variables.iter().position(|v| &v.name == name) else {
            continue;
        };
        let vr = vr as u32;
        let s = match variables[vr as usize].var_type() {
            VarType::Integer => fmi2SetInteger(inst.c, &vr, 1, &(*value as i32)),
            VarType::Real => fmi2SetReal(inst.c, &vr, 1, value),
            other => panic!("{name}: --integer / --real for a {other:?} variable"),
        };
        assert_eq!(s, 0, "{id}: setting {name} = {value}");
    }
    fmi_calls::init(&inst);
    let mut rng = SplitMix64::new(seed);
    let mut walk = walks(model);
    let reals: Vec<u32> = (0..MODELS[model].info.variables.len() as u32)
        .filter(|&vr| MODELS[model].info.variables[vr as usize].var_type() == VarType::Real)
        .collect();
    let mut out = vec![0.0; reals.len()];
    let mut hash = FNV_BASIS;
    let fail = |what: String| -> String {
        let msgs = inst.messages.lock().unwrap();
        let told: Vec<&str> = msgs
            .iter()
            .filter(|m| m.1 != "logCalls")
            .map(|m| m.2.as_str())
            .collect();
        format!("{id} seed {seed}: {what}; the FMU said: {told:?}")
    };
    for k in 0..steps {
        for w in &mut walk {
            let mut x = w.x + w.sigma * normal(&mut rng);
            if x > w.hi {
                x = 2.0 * w.hi - x;
            }
            if x < w.lo {
                x = 2.0 * w.lo - x;
            }
            w.x = x.clamp(w.lo, w.hi);
        }
        let vrs: Vec<u32> = walk.iter().map(|w| w.vr).collect();
        let xs: Vec<f64> = walk.iter().map(|w| w.x).collect();
        let s = fmi2SetReal(inst.c, vrs.as_ptr(), vrs.len(), xs.as_ptr());
        if s != 0 {
            return Err(fail(format!("fmi2SetReal answered {s} at step {k}")));
        }
        let t = k as f64 * h;
        let s = fmi2DoStep(inst.c, t, h, 1);
        if s != 0 {
            return Err(fail(format!("fmi2DoStep answered {s} at t = {t} s, inputs {xs:?}")));
        }
        let s = fmi2GetReal(inst.c, reals.as_ptr(), reals.len(), out.as_mut_ptr());
        if s != 0 {
            return Err(fail(format!("fmi2GetReal answered {s} at t = {t} s")));
        }
        if let Some(i) = out.iter().position(|x| !x.is_finite()) {
            return Err(fail(format!("vr {} = {} at t = {t} s", reals[i], out[i])));
        }
        for x in &out {
            hash = fnv1a64(hash, &x.to_le_bytes());
        }
        inst.messages.lock().unwrap().clear();
        done.fetch_add(1, Ordering::Relaxed);
    }
    assert_eq!(fmi2Terminate(inst.c), 0);
    fmi2FreeInstance(inst.c);
    Ok(hash)
}

fn rss_mib() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: f64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(0.0);
    pages * 4096.0 / (1024.0 * 1024.0)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let opt = |name: &str| args.iter().position(|a| a == name).map(|i| args[i + 1].clone());
    let hours: f64 = opt("--hours").map_or(24.0, |v| v.parse().expect("--hours"));
    let threads: usize = opt("--threads").map_or(3, |v| v.parse().expect("--threads"));
    let seed: u64 = opt("--seed").map_or(1, |v| v.parse().expect("--seed"));
    let sets: Vec<(String, f64)> = args
        .windows(2)
        .filter(|w| w[0] == "--integer" || w[0] == "--real")
        .map(|w| {
            let (name, value) = w[1].split_once('=').expect("--integer / --real NAME=VALUE");
            (name.to_string(), value.parse().expect("a number"))
        })
        .collect();
    let sets = Arc::new(sets);
    let chosen: Vec<String> = args
        .windows(2)
        .filter(|w| w[0] == "--model")
        .map(|w| w[1].clone())
        .collect();
    let mut failed = false;
    for (model, e) in MODELS.iter().enumerate() {
        let id = e.info.identifier;
        if !chosen.is_empty() && !chosen.iter().any(|c| c == id) {
            continue;
        }
        let h = e.info.default_experiment.step;
        let steps = (hours * 3600.0 / h).round() as u64;
        let done = Arc::new(AtomicU64::new(0));
        let start = Instant::now();
        // Threads 0 and 1 share a seed (the determinism check); the others have their own.
        let handles: Vec<_> = (0..threads)
            .map(|i| {
                let (done, sets) = (done.clone(), sets.clone());
                let s = seed * 1000 + i.saturating_sub(1) as u64;
                std::thread::spawn(move || (s, run(model, s, steps, h, &sets, &done)))
            })
            .collect();
        let total = steps * threads as u64;
        let mut rss_early = None;
        while handles.iter().any(|t| !t.is_finished()) {
            std::thread::sleep(std::time::Duration::from_millis(500));
            let d = done.load(Ordering::Relaxed);
            let frac = d as f64 / total as f64;
            if rss_early.is_none() && frac >= 0.1 {
                rss_early = Some(rss_mib());
            }
            let bar = "#".repeat((frac * 40.0) as usize);
            eprint!(
                "\r{id:<12} [{bar:<40}] {:5.1} %  {:6.2} h simulated per instance  {:6.0} s  RSS {:.1} MiB ",
                100.0 * frac,
                d as f64 / threads as f64 * h / 3600.0,
                start.elapsed().as_secs_f64(),
                rss_mib()
            );
            let _ = std::io::stderr().flush();
        }
        eprintln!();
        let rss_end = rss_mib();
        let results: Vec<(u64, Result<u64, String>)> = handles.into_iter().map(|t| t.join().unwrap()).collect();
        for (s, r) in &results {
            match r {
                Ok(hash) => {
                    println!("{id}: seed {s}: {hours} h in {steps} steps of {h} s: ok, output hash {hash:016x}")
                }
                Err(e) => {
                    println!("{id}: FAILED: {e}");
                    failed = true;
                }
            }
        }
        if threads >= 2 {
            if let (Ok(a), Ok(b)) = (&results[0].1, &results[1].1) {
                if a == b {
                    println!("{id}: same seed, same outputs (bit for bit) on two threads");
                } else {
                    println!("{id}: FAILED: the same seed gave different outputs on two threads");
                    failed = true;
                }
            }
        }
        println!(
            "{id}: {threads} instances, {:.0} s wall, RSS {:.1} MiB at 10 % of the run and {rss_end:.1} MiB at its end",
            start.elapsed().as_secs_f64(),
            rss_early.unwrap_or(rss_end)
        );
    }
    if failed {
        std::process::exit(1);
    }
}
