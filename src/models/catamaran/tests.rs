//! Unit tests of the catamaran model below the FMI layer: equilibrium, state round trip, regimes,
//! failures reported.

use super::*;
use crate::variables::{Value, Values};

fn values(params: &[(u32, f64)]) -> Values {
    let mut v = Values::from_table(VARIABLES);
    for (vr, x) in params {
        *v.get_mut(*vr).unwrap() = Value::Real(*x);
    }
    v
}

fn fresh(params: &[(u32, f64)]) -> (Box<dyn Model>, Values) {
    let mut v = values(params);
    let mut m = construct(None).unwrap();
    m.initialize(&mut v, 0.0, &mut Log::default()).unwrap();
    (m, v)
}

const KN: f64 = 1852.0 / 3600.0;

#[test]
fn the_start_is_in_equilibrium_and_heave_and_trim_balance_at_every_step() {
    let (mut m, mut v) = fresh(&[]);
    let cfg = Config::read(&v, &load_curves(None).unwrap()).unwrap();
    let inp = read_inputs(&v);
    for k in 0..200 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
        let (u, x3, x5) = (v.real(SPEED), v.real(HEAVE), v.real(TRIM));
        let [_, f3, f5] = forces(&cfg, &inp, u, x3, x5).total(x5);
        assert!(
            (f3 - cfg.weight()).abs() < 1e-6 * cfg.weight(),
            "heave residual {} at step {k}",
            f3 - cfg.weight()
        );
        assert!(
            f5.abs() < 1e-6 * cfg.weight() * cfg.lcg,
            "pitch residual {f5} at step {k}"
        );
    }
    assert!(
        v.real(SPEED) > 40.0 * KN,
        "10 s at full throttle: {} kn",
        v.real(SPEED) / KN
    );
}

#[test]
fn the_surge_step_is_backward_euler() {
    // (m + a11)(u1 - u0)/dt = f1(u1, ...): the acceleration output equals the new step's force.
    let (mut m, mut v) = fresh(&[]);
    let cfg = Config::read(&v, &load_curves(None).unwrap()).unwrap();
    for k in 0..40 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
    }
    let (u, x3, x5) = (v.real(SPEED), v.real(HEAVE), v.real(TRIM));
    let [f1, _, _] = forces(&cfg, &read_inputs(&v), u, x3, x5).total(x5);
    let a = v.real(ACCELERATION);
    assert!((a - f1 / (cfg.mass + cfg.added_mass)).abs() < 1e-6, "{a}");
    // Resistance and thrust are what the acceleration says.
    let r = v.real(THRUST) - v.real(RESISTANCE_TOTAL);
    assert!((r - (cfg.mass + cfg.added_mass) * a).abs() < 1e-3 * cfg.weight());
}

#[test]
fn a_restored_state_continues_bit_identically() {
    let (mut m, mut v) = fresh(&[]);
    for k in 0..30 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
    }
    let saved = m.save_state();
    let (mut other, _) = fresh(&[(SPEED_START, 20.0)]);
    other.restore_state(&v, true, &saved).unwrap();
    let mut v2 = v.clone();
    for k in 30..90 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
        other.step(&mut v2, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
    }
    assert_eq!(v, v2);
    assert_eq!(m.save_state(), other.save_state());
    assert!(other.restore_state(&v, true, &saved[..5]).is_err());
    let mut bad = saved.clone();
    bad[2] = f64::NAN;
    assert!(other.restore_state(&v, true, &bad).is_err());
}

#[test]
fn the_regimes_change_in_the_papers_order() {
    // Wetted wing first, then the trailing edge clears, then the chines dry.
    let (mut m, mut v) = fresh(&[]);
    assert!(v.boolean(WING_WETTED) && !v.boolean(DRY_CHINE));
    let (mut cleared, mut dried) = (None, None);
    for k in 0..400 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
        let t = (k + 1) as f64 * 0.05;
        if cleared.is_none() && !v.boolean(WING_WETTED) {
            cleared = Some(t);
        }
        if dried.is_none() && v.boolean(DRY_CHINE) {
            dried = Some(t);
        }
    }
    let (c, d) = (
        cleared.expect("the trailing edge clears"),
        dried.expect("the chines dry"),
    );
    assert!(c < d, "{c} {d}");
    assert_eq!(v.real(CHINE_WETTED_LENGTH), 0.0);
    assert!(v.real(WETTED_BEAM) < 0.96);
}

#[test]
fn finer_internal_steps_converge_to_the_same_run() {
    // Backward Euler is first order: halving the step halves the difference.
    let speed_at = |dt: f64| {
        let (mut m, mut v) = fresh(&[(TIME_STEP, dt)]);
        for k in 0..100 {
            m.step(&mut v, k as f64 * 0.1, 0.1, &mut Log::default()).unwrap();
        }
        v.real(SPEED)
    };
    let (a, b, c) = (speed_at(0.05), speed_at(0.025), speed_at(0.0125));
    let ratio = (a - b) / (b - c);
    assert!((1.6..2.5).contains(&ratio), "{a} {b} {c}: ratio {ratio}");
}

#[test]
fn an_impossible_craft_is_refused_with_a_message() {
    // Ten times heavier: no planing equilibrium within the bounds of the unknowns.
    let mut v = values(&[(MASS, 1.0e6)]);
    let mut m = construct(None).unwrap();
    let e = m.initialize(&mut v, 0.0, &mut Log::default()).unwrap_err();
    assert!(e.contains("no quasi-static heave and trim"), "{e}");
}

#[test]
fn a_step_that_cannot_converge_is_a_discard_and_changes_nothing() {
    let mut v = values(&[]);
    let mut m = Catamaran {
        curves: Arc::new(load_curves(None).unwrap()),
        run: None,
    };
    m.initialize(&mut v, 0.0, &mut Log::default()).unwrap();
    for k in 0..20 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default()).unwrap();
    }
    // The craft suddenly 20 times heavier (as if the planing surfaces lost their lift): no
    // equilibrium near the last one, so the step must fail as a Discard and leave the state as it was.
    m.run.as_mut().unwrap().cfg.mass *= 20.0;
    let before = m.save_state();
    match m.step(&mut v, 1.0, 0.05, &mut Log::default()) {
        Err(StepError::Discard(msg)) => {
            assert!(
                msg.contains("no converged step of eq. (20) at t = 1.0000 s") && msg.contains("speed"),
                "{msg}"
            )
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(m.save_state(), before);
    // A communication step of 20 internal steps is refused as a whole too (the step restores the
    // state it started from, whichever internal step fails).
    match m.step(&mut v, 1.0, 1.0, &mut Log::default()) {
        Err(StepError::Discard(_)) => {}
        other => panic!("{other:?}"),
    }
    assert_eq!(m.save_state(), before);
}

#[test]
fn every_speed_angle_and_throttle_steps_or_discards_and_no_output_is_nan() {
    let mut failures = Vec::new();
    for u_kn in [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 75.0, 90.0, 105.0, 115.0] {
        for angle in [-10.0, -5.0, 0.0, 5.0] {
            for throttle in [0.0, 0.3, 1.0] {
                let mut v = values(&[
                    (SPEED_START, u_kn * KN),
                    (DRIVE_ANGLE, f64::to_radians(angle)),
                    (THROTTLE, throttle),
                ]);
                let mut m = construct(None).unwrap();
                if let Err(e) = m.initialize(&mut v, 0.0, &mut Log::default()) {
                    failures.push(format!("init {u_kn} kn {angle} deg {throttle}: {e}"));
                    continue;
                }
                for k in 0..10 {
                    match m.step(&mut v, k as f64 * 0.2, 0.2, &mut Log::default()) {
                        Ok(()) => {}
                        Err(StepError::Discard(msg)) => {
                            assert!(msg.contains("speed"), "{msg}");
                            failures.push(format!("step {u_kn} kn {angle} deg {throttle}: {msg}"));
                            break;
                        }
                        Err(e) => panic!("{u_kn} kn {angle} deg {throttle}: {e:?}"),
                    }
                    for (i, var) in VARIABLES.iter().enumerate() {
                        if let Some(Value::Real(x)) = v.get(i as u32) {
                            assert!(x.is_finite(), "{} = {x}", var.name);
                        }
                    }
                }
            }
        }
    }
    // Measured: every case converges (Discard is allowed by the contract, but none is expected here).
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_communication_step_too_long_to_compute_is_discarded_at_once() {
    let (mut m, mut v) = fresh(&[]);
    let before = m.save_state();
    match m.step(&mut v, 0.0, 1e9, &mut Log::default()) {
        Err(StepError::Discard(e)) => assert!(
            e.contains("needs 2.000e10 internal steps of time_step = 0.05 s, more than 100000"),
            "{e}"
        ),
        other => panic!("{:?}", other.err()),
    }
    assert_eq!(m.save_state(), before);
}

/// Steps `m` for `seconds` in steps of 0.05 s, every step converged; the speed after each.
fn speeds(m: &mut Box<dyn Model>, v: &mut Values, seconds: f64) -> Vec<f64> {
    let n = (seconds / 0.05).round() as usize;
    (0..n)
        .map(|k| {
            m.step(v, k as f64 * 0.05, 0.05, &mut Log::default())
                .unwrap_or_else(|e| panic!("step {k}: {e:?}"));
            v.real(SPEED)
        })
        .collect()
}

#[test]
fn at_throttle_zero_in_calm_water_the_craft_stays_at_rest() {
    // Measured: 0 to the last bit over 60 s. Savitsky's hydrostatic lift normal to the trimmed
    // bottom without the wetted transom's balance pulls 4.9 kN aft at rest and the craft reaches
    // the -20 m/s bound in 26 s.
    let (mut m, mut v) = fresh(&[(THROTTLE, 0.0)]);
    let u = speeds(&mut m, &mut v, 60.0);
    let worst = u.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    assert!(worst < 1e-9, "largest |speed| {worst} m/s");
    assert!(v.real(ACCELERATION).abs() < 1e-9);
}

#[test]
fn with_no_thrust_the_craft_drifts_to_the_currents_speed_and_stops_relative_to_the_water() {
    // Water and air moving together, from astern (+3 m/s: the water flows from the transom
    // forward, reverse flow) and from ahead (-3 m/s). Measured at 60 s: 0.086 and 0.200 m/s
    // relative to the water (the leading transom's bluff drag, C_D 1, against the trailing one's
    // Holtrop-Mennen c6 = 0.2). Without the transom drag ahead the head current leaves 0.35 m/s;
    // the paper's model (hydrostatic pull, no reverse drag) runs to the -20 m/s bound.
    for current in [3.0, -3.0] {
        let (mut m, mut v) = fresh(&[(THROTTLE, 0.0), (CURRENT_X, current), (WIND_X, current)]);
        let u = speeds(&mut m, &mut v, 60.0);
        let towards = |a: f64, b: f64| (b - a) * current.signum() >= -1e-12;
        assert!(u.windows(2).all(|w| towards(w[0], w[1])), "{current}: not monotone");
        assert!(
            u.iter().all(|x| x.abs() <= current.abs() + 1e-9),
            "{current}: overshoots"
        );
        assert!(
            (u[1199] - current).abs() < 0.1 * current.abs(),
            "{current}: speed {} at 60 s",
            u[1199]
        );
        assert!(
            (u[599] - current).abs() > (u[1199] - current).abs(),
            "{current}: still approaching"
        );
    }
}

#[test]
fn in_a_current_under_still_air_the_craft_settles_where_water_and_air_drag_balance() {
    // current_x = 3 m/s, no wind: the air holds the craft back, so it settles a little below the
    // water's speed, where the water's push (reverse flow) equals the air's drag. Measured: it
    // settles at 2.8495 m/s (2.8493 at 120 s).
    let (mut m, mut v) = fresh(&[(THROTTLE, 0.0), (CURRENT_X, 3.0)]);
    let u = speeds(&mut m, &mut v, 120.0);
    let cfg = Config::read(&v, &load_curves(None).unwrap()).unwrap();
    let inp = read_inputs(&v);
    let f1 = |u: f64| {
        let (x3, x5, _) = equilibrium(&cfg, &inp, u).unwrap();
        forces(&cfg, &inp, u, x3, x5).total(x5)[0]
    };
    let (mut lo, mut hi) = (0.0, 3.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if f1(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let settled = 0.5 * (lo + hi);
    assert!(2.7 < settled && settled < 3.0, "{settled}");
    assert!((u[2399] - settled).abs() < 0.01, "{} against {settled}", u[2399]);
    assert!(u.iter().all(|x| *x <= settled + 1e-9), "overshoots");
}

#[test]
fn reverse_relative_flow_drags_against_the_relative_motion() {
    // At rest, no thrust: the water's earth-x force has the sign of the current and grows with it
    // (friction and the leading transoms' bluff drag); the air's that of the wind.
    let v = values(&[(THROTTLE, 0.0)]);
    let cfg = Config::read(&v, &load_curves(None).unwrap()).unwrap();
    let f1 = |current: f64, wind: f64| {
        let inp = Inputs {
            current,
            wind,
            ..read_inputs(&v)
        };
        let (x3, x5, _) = equilibrium(&cfg, &inp, 0.0).unwrap();
        let f = forces(&cfg, &inp, 0.0, x3, x5);
        (f.hydro.earth(x5)[0], f.aero.earth(x5)[0])
    };
    let mut last = 0.0;
    for current in [0.5, 1.0, 3.0, 10.0] {
        let (ahead, _) = f1(current, 0.0);
        let (astern, _) = f1(-current, 0.0);
        assert!(ahead > last && astern < 0.0, "{current}: {ahead} {astern}");
        last = ahead;
    }
    assert!(f1(0.0, 30.0).1 > 0.0 && f1(0.0, -30.0).1 < 0.0);
    // Measured at 3 m/s from astern: 9.2 kN; a quadratic bluff drag on about 2 m2 of transom.
    let (f3, _) = f1(3.0, 0.0);
    assert!((5e3..15e3).contains(&f3), "{f3}");
    // Without the transoms' bluff drag the bottoms' friction alone still pushes forward (measured
    // 0.30 kN; with its sign flipped the bluff drag hides it from the drift tests).
    let friction_only = Config {
        transom_reverse_drag: 0.0,
        ..cfg.clone()
    };
    let inp = Inputs {
        current: 3.0,
        ..read_inputs(&v)
    };
    let (x3, x5, _) = equilibrium(&friction_only, &inp, 0.0).unwrap();
    let f = forces(&friction_only, &inp, 0.0, x3, x5).hydro.earth(x5)[0];
    assert!(f > 0.0 && f < 0.1 * f3, "{f}");
}

#[test]
fn a_step_across_the_wing_trailing_edges_clearing_converges() {
    // The state of a soak run (tests/python/test_catamaran_low_speed.py, seed 2, t = 3906.85 s)
    // as its trailing edge dips under water, decelerating at 0.1 m/s2. With Blasius' laminar
    // friction on the first millimetre of wetted wing (D ~ sqrt(L)) this step was discarded
    // ("no descent along the Newton direction", residual 3e-7) even with the step halved 3 times.
    let (mut m, mut v) = fresh(&[]);
    let inp = Inputs {
        drive_angle: -0.06954221615545485,
        throttle: 0.28653941736520405,
        current: 5.664894900209099,
        wind: -5.439060190550472,
    };
    let state = State {
        u: 25.16620689709055,
        x3: 0.7684860055521879,
        x5: 0.1055045555749921,
        acceleration: -0.10073879346094827,
        inputs: inp,
        ..Default::default()
    };
    m.restore_state(&v, true, &state.to_vec()).unwrap();
    for (vr, x) in [
        (DRIVE_ANGLE, inp.drive_angle),
        (THROTTLE, inp.throttle),
        (CURRENT_X, inp.current),
        (WIND_X, inp.wind),
    ] {
        v.set_real(vr, x);
    }
    let mut heights = Vec::new();
    for k in 0..4 {
        m.step(&mut v, k as f64 * 0.05, 0.05, &mut Log::default())
            .unwrap_or_else(|e| panic!("step {k}: {e:?}"));
        heights.push(v.real(TRAILING_EDGE_HEIGHT));
    }
    // Measured: the first step lands 7e-8 m under water (the kink), then the trailing edge dips.
    assert!(
        heights[0].abs() < 1e-6 && heights.windows(2).all(|w| w[1] < w[0]) && heights[3] < -5e-5,
        "{heights:?}"
    );
}
