//! Tests of both integrators against closed forms and classic stiff problems.

use super::dormand_prince45::{DP_A, DP_C, DP_E};
use super::*;

/// Any closure `f(t, x, dxdt)` as a system.
struct Sys<F: FnMut(f64, &[f64], &mut [f64])> {
    n: usize,
    f: F,
}

impl<F: FnMut(f64, &[f64], &mut [f64])> OdeSystem for Sys<F> {
    fn dim(&self) -> usize {
        self.n
    }
    fn rhs(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) {
        (self.f)(t, x, dxdt)
    }
}

fn sys<F: FnMut(f64, &[f64], &mut [f64])>(n: usize, f: F) -> Sys<F> {
    Sys { n, f }
}

fn tol(rtol: f64, atol: f64) -> Tolerances {
    Tolerances {
        rtol,
        atol,
        ..Default::default()
    }
}

/// Runs either integrator with one call over [t0, t1].
/// Runs the Rosenbrock method proper (a fresh J every step) or DP45 with one call over [t0, t1].
fn run(stiff: bool, s: &mut dyn OdeSystem, t1: f64, x: &mut [f64], tl: &Tolerances) -> Stats {
    if stiff {
        let mut r = Rosenbrock23::with_policy(x.len(), JacobianPolicy::EveryStep);
        r.integrate(s, 0.0, t1, x, tl).unwrap();
        r.stats().clone()
    } else {
        let mut d = DormandPrince45::new(x.len());
        d.integrate(s, 0.0, t1, x, tl).unwrap();
        d.stats().clone()
    }
}

#[test]
fn dormand_prince_tableau_is_consistent() {
    for s in 0..7 {
        let row: f64 = DP_A[s].iter().sum();
        assert!((row - DP_C[s]).abs() < 1e-14, "row {s}");
    }
    assert!(DP_E.iter().sum::<f64>().abs() < 1e-15);
}

/// Observed exponent p in `global error ~ tol^p` between the first and
/// last of the tolerances. Error-per-step control gives p ~ q/(q+1) for a
/// method of order q: 2/3 for Rosenbrock23, about 1 for DP45 (5th-order
/// solution, 4th-order estimate).
fn tolerance_exponent(errs: &[f64], tols: &[f64]) -> f64 {
    let k = errs.len() - 1;
    (errs[0] / errs[k]).ln() / (tols[0] / tols[k]).ln()
}

/// Bounds on the global error: at most `factor * tol^p_expected` and
/// the observed exponent within `p_range`.
fn check_scaling(stiff: bool, errs: &[f64], tols: &[f64]) {
    let (p_lo, p_hi, p_nominal, factor) = if stiff {
        (0.5, 0.9, 2.0 / 3.0, 10.0)
    } else {
        (0.8, 1.3, 1.0, 50.0)
    };
    let p = tolerance_exponent(errs, tols);
    assert!(p > p_lo && p < p_hi, "stiff={stiff}: exponent {p}, errors {errs:?}");
    for (e, t) in errs.iter().zip(tols) {
        assert!(*e < factor * t.powf(p_nominal), "stiff={stiff}: error {e} at tol {t}");
    }
}

#[test]
fn fixed_steps_show_the_order_of_each_method() {
    // With h_min = h_max = h and loose tolerances every step is h: halving
    // it divides the error by 2^order.
    for (stiff, order) in [(true, 2.0), (false, 5.0)] {
        let mut errs = Vec::new();
        for h in [0.1, 0.05] {
            let mut s = sys(1, |_, x, d| d[0] = -2.0 * x[0]);
            let mut x = [1.0];
            let tl = Tolerances {
                rtol: 1.0,
                atol: 1.0,
                atol_scale: Vec::new(),
                h_min: h,
                h_max: h,
                h_initial: h,
            };
            let st = run(stiff, &mut s, 1.0, &mut x, &tl);
            assert_eq!(st.steps as f64, (1.0 / h).round());
            errs.push((x[0] - (-2.0f64).exp()).abs());
        }
        let observed = (errs[0] / errs[1]).log2();
        assert!(
            (observed - order).abs() < 0.3,
            "stiff={stiff}: observed order {observed}"
        );
    }
}

#[test]
fn exponential_decay_error_scales_with_tolerance() {
    let tols = [1e-4, 1e-6, 1e-8];
    for stiff in [true, false] {
        let mut errs = Vec::new();
        for rtol in tols {
            let mut s = sys(1, |_, x, d| d[0] = -2.0 * x[0]);
            let mut x = [1.0];
            run(stiff, &mut s, 5.0, &mut x, &tol(rtol, 1e-14));
            let exact = (-10.0f64).exp();
            errs.push((x[0] - exact).abs() / exact);
        }
        check_scaling(stiff, &errs, &tols);
    }
}

#[test]
fn harmonic_oscillator_matches_exact_solution() {
    let w = 2.0;
    let tols = [1e-4, 1e-6, 1e-8];
    for stiff in [true, false] {
        let mut errs = Vec::new();
        for rtol in tols {
            let mut s = sys(2, |_, x, d| {
                d[0] = x[1];
                d[1] = -w * w * x[0];
            });
            let mut x = [1.0, 0.0];
            run(stiff, &mut s, 10.0, &mut x, &tol(rtol, rtol));
            let (c, sn) = ((w * 10.0f64).cos(), (w * 10.0f64).sin());
            errs.push((x[0] - c).abs().max((x[1] + w * sn).abs()));
        }
        check_scaling(stiff, &errs, &tols);
    }
}

fn robertson() -> Sys<impl FnMut(f64, &[f64], &mut [f64])> {
    // Robertson (1966) chemical kinetics, the classic stiff test.
    sys(3, |_, y, d| {
        d[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
        d[2] = 3e7 * y[1] * y[1];
        d[1] = -d[0] - d[2];
    })
}

#[test]
fn robertson_stiff_fewer_steps_and_matches_reference() {
    let t1 = 40.0;
    // Reference: explicit DP45 at very tight tolerances (independent method).
    let mut reference = [1.0, 0.0, 0.0];
    run(false, &mut robertson(), t1, &mut reference, &tol(1e-11, 1e-16));
    // Published value (Hairer & Wanner, Solving ODEs II, sec. IV.10) as a cross-check.
    assert!((reference[0] - 0.715_827_068_7).abs() < 1e-8, "{reference:?}");

    let tl = tol(1e-5, 1e-11);
    let mut xr = [1.0, 0.0, 0.0];
    let sr = run(true, &mut robertson(), t1, &mut xr, &tl);
    let mut xd = [1.0, 0.0, 0.0];
    let sd = run(false, &mut robertson(), t1, &mut xd, &tl);
    assert!(
        sr.steps * 50 < sd.steps,
        "Rosenbrock {} steps vs DP45 {}",
        sr.steps,
        sd.steps
    );
    assert_eq!(sr.jacobians, sr.steps, "one Jacobian per accepted step");
    for i in 0..3 {
        let rel = (xr[i] - reference[i]).abs() / reference[i];
        assert!(rel < 1e-4, "component {i}: {} vs {}", xr[i], reference[i]);
    }
}

#[test]
fn stiff_linear_system_matches_matrix_exponential() {
    // A = V diag(l1, l2) V^-1 with V = [[1, 1], [1, -1]], so
    // exp(A t) x0 = V diag(e^{l1 t}, e^{l2 t}) V^-1 x0.
    let (l1, l2) = (-1.0, -1e5);
    let a = [[0.5 * (l1 + l2), 0.5 * (l1 - l2)], [0.5 * (l1 - l2), 0.5 * (l1 + l2)]];
    let mut s = sys(2, move |_, x, d| {
        d[0] = a[0][0] * x[0] + a[0][1] * x[1];
        d[1] = a[1][0] * x[0] + a[1][1] * x[1];
    });
    let mut r = Rosenbrock23::new(2);
    let tl = tol(1e-8, 1e-12);
    let mut x = [1.0, 0.0];
    let mut t = 0.0;
    for t_next in [1e-4, 0.01, 1.0, 5.0] {
        r.integrate(&mut s, t, t_next, &mut x, &tl).unwrap();
        t = t_next;
        let (e1, e2) = ((l1 * t).exp(), (l2 * t).exp());
        let exact = [0.5 * (e1 + e2), 0.5 * (e1 - e2)];
        for i in 0..2 {
            let err = (x[i] - exact[i]).abs();
            assert!(
                err < 1e-5 * exact[i].abs() + 1e-10,
                "t={t} x{i}: {} vs {}",
                x[i],
                exact[i]
            );
        }
    }
    // Explicit stability would need > 5 / 3.3e-5 = 150000 steps.
    assert!(r.stats().steps < 2000, "{:?}", r.stats());
}

#[test]
fn stiff_time_dependent_forcing_uses_df_dt() {
    // x' = -1000 (x - sin t) + cos t, x(0) = 0: exact x = sin t.
    let mut s = sys(1, |t, x, d| d[0] = -1000.0 * (x[0] - t.sin()) + t.cos());
    let mut x = [0.0];
    let st = run(true, &mut s, 10.0, &mut x, &tol(1e-6, 1e-9));
    assert!((x[0] - 10.0f64.sin()).abs() < 1e-5, "{} vs {}", x[0], 10.0f64.sin());
    assert!(st.steps < 5000, "{st:?}");
}

#[test]
fn stops_exactly_at_t1_and_keeps_controller_step() {
    for stiff in [true, false] {
        let mut max_t = f64::NEG_INFINITY;
        let t1 = 0.7;
        {
            let mut s = sys(1, |t, _, d| {
                max_t = max_t.max(t);
                d[0] = 1.0;
            });
            let mut x = [0.0];
            run(stiff, &mut s, t1, &mut x, &tol(1e-6, 1e-9));
            assert!((x[0] - t1).abs() < 1e-14, "x = {}", x[0]);
        }
        assert_eq!(max_t, t1, "stiff={stiff}");

        // A tiny tail interval must not shrink the suggestion to its size.
        let mut s = sys(1, |_, x, d| d[0] = -x[0]);
        let tl = tol(1e-3, 1e-6);
        let mut x = [1.0];
        let (h_before, h_after) = if stiff {
            let mut r = Rosenbrock23::new(1);
            r.integrate(&mut s, 0.0, 1.0, &mut x, &tl).unwrap();
            let hb = r.step_size();
            r.integrate(&mut s, 1.0, 1.0 + 1e-9, &mut x, &tl).unwrap();
            (hb, r.step_size())
        } else {
            let mut d = DormandPrince45::new(1);
            d.integrate(&mut s, 0.0, 1.0, &mut x, &tl).unwrap();
            let hb = d.step_size();
            d.integrate(&mut s, 1.0, 1.0 + 1e-9, &mut x, &tl).unwrap();
            (hb, d.step_size())
        };
        assert!(h_before > 1e-2, "stiff={stiff}: h = {h_before}");
        assert_eq!(h_after, h_before, "stiff={stiff}");
    }
}

/// A forced van der Pol oscillator (time-dependent, mildly stiff).
fn forced_vdp() -> Sys<impl FnMut(f64, &[f64], &mut [f64])> {
    sys(2, |t, x, d| {
        d[0] = x[1];
        d[1] = 20.0 * (1.0 - x[0] * x[0]) * x[1] - x[0] + (1.3 * t).sin();
    })
}

#[test]
fn restored_integrator_state_reproduces_bit_identically() {
    // For every method: what `save` gives (the step size, and a kept Jacobian) is all a run
    // carries from one call to the next.
    let tl = tol(1e-6, 1e-8);
    for (name, make) in METHODS {
        let mut s = forced_vdp();
        let mut integrator = make(2);
        let mut x = [2.0, 0.0];
        integrator.integrate(&mut s, 0.0, 1.0, &mut x, &tl).unwrap();
        let (snapshot, saved) = (x, integrator.save());
        integrator.integrate(&mut s, 1.0, 2.3, &mut x, &tl).unwrap();
        let (xa, after) = (x, integrator.save());
        // Disturb the integrator, then restore.
        let mut y = [0.1, 0.1];
        integrator.set_step_size(1e-5);
        integrator.integrate(&mut s, 0.0, 0.37, &mut y, &tl).unwrap();
        integrator.restore(&saved).unwrap();
        let mut x = snapshot;
        integrator.integrate(&mut s, 1.0, 2.3, &mut x, &tl).unwrap();
        assert_eq!(xa.map(f64::to_bits), x.map(f64::to_bits), "{name}");
        assert_eq!(after, integrator.save(), "{name}");
        // A malformed saved state is refused and changes nothing.
        assert!(integrator.restore(&saved[..0]).is_err(), "{name}");
        let mut longer = saved.clone();
        longer.push(1.0);
        assert!(integrator.restore(&longer).is_err(), "{name}");
        assert_eq!(after, integrator.save(), "{name}");
    }
}

/// A chain of `n` masses on stiff springs and dampers between two walls, with a cubic
/// hardening: a stiff system whose Jacobian is expensive (n = 2 x masses calls) and changes slowly.
fn stiff_chain(masses: usize) -> Sys<impl FnMut(f64, &[f64], &mut [f64])> {
    sys(2 * masses, move |_, x, d| {
        let (k, c) = (1e4, 20.0);
        let pos = |i: isize| {
            if i < 0 || i >= masses as isize {
                0.0
            } else {
                x[i as usize]
            }
        };
        let vel = |i: isize| {
            if i < 0 || i >= masses as isize {
                0.0
            } else {
                x[masses + i as usize]
            }
        };
        for i in 0..masses as isize {
            let spring = |a: f64, b: f64| k * (a - b) * (1.0 + (a - b) * (a - b));
            d[i as usize] = vel(i);
            d[masses + i as usize] =
                -spring(pos(i), pos(i - 1)) - spring(pos(i), pos(i + 1)) - c * (2.0 * vel(i) - vel(i - 1) - vel(i + 1));
        }
    })
}

#[test]
fn a_kept_jacobian_saves_work_at_the_same_accuracy() {
    // The stiff chain (eigenvalues to about -80 and frequencies to 200 rad/s, 20 states): the
    // W-method (J kept) and the Rosenbrock method proper (J every step) reach the same accuracy
    // against a tight reference; the kept J takes a fraction of the Jacobians and of the calls.
    let start: Vec<f64> = (0..20)
        .map(|i| if i < 10 { 0.05 * (i as f64 * 0.7).sin() } else { 0.0 })
        .collect();
    let mut reference = start.clone();
    run(false, &mut stiff_chain(10), 2.0, &mut reference, &tol(1e-12, 1e-14));
    let tl = tol(1e-6, 1e-9);
    let mut stats = Vec::new();
    for policy in [JacobianPolicy::EveryStep, JacobianPolicy::Reuse { max_age: 20 }] {
        let mut r = Rosenbrock23::with_policy(20, policy);
        let mut x = start.clone();
        r.integrate(&mut stiff_chain(10), 0.0, 2.0, &mut x, &tl).unwrap();
        let err = x.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        eprintln!("{policy:?}: error {err:e}, {:?}", r.stats());
        stats.push((r.stats().clone(), err));
    }
    let ((every, err_every), (kept, err_kept)) = (&stats[0], &stats[1]);
    // Same accuracy: within a factor 2 of each other, both well below the 0.05 amplitude.
    assert!(
        *err_kept < 2.0 * err_every && *err_every < 2.0 * err_kept,
        "{err_kept:e} vs {err_every:e}"
    );
    assert!(err_every.max(*err_kept) < 1e-4);
    assert_eq!(every.jacobians, every.steps);
    assert!(kept.jacobians * 4 < kept.steps, "{kept:?}");
    assert!(kept.rhs_evals * 2 < every.rhs_evals, "{kept:?} vs {every:?}");
}

#[test]
fn a_kept_jacobian_stays_accurate_where_it_does_not_pay() {
    // Robertson's kinetics (3 states, J cheap, changing fast): the kept J must still be right, even
    // though it costs more calls there (measured: 3700 against 2167).
    let t1 = 40.0;
    let mut reference = [1.0, 0.0, 0.0];
    run(false, &mut robertson(), t1, &mut reference, &tol(1e-11, 1e-16));
    let mut r = Rosenbrock23::new(3);
    let mut x = [1.0, 0.0, 0.0];
    r.integrate(&mut robertson(), 0.0, t1, &mut x, &tol(1e-5, 1e-11))
        .unwrap();
    for i in 0..3 {
        assert!(
            (x[i] - reference[i]).abs() < 2e-4 * reference[i].abs() + 1e-10,
            "x{i} {}",
            x[i]
        );
    }
}

#[test]
fn nan_rhs_gives_error_and_leaves_x_unchanged() {
    for stiff in [true, false] {
        let mut s = sys(1, |t, x, d| d[0] = if t > 0.5 { f64::NAN } else { -x[0] });
        let mut x = [1.0f64];
        let before = x[0].to_bits();
        let msg = if stiff {
            let mut r = Rosenbrock23::new(1);
            r.set_step_size(0.1);
            let e = r
                .integrate(&mut s, 0.0, 1.0, &mut x, &Tolerances::default())
                .unwrap_err();
            assert_eq!(r.step_size(), 0.1, "step size must be restored");
            e
        } else {
            let mut d = DormandPrince45::new(1);
            d.integrate(&mut s, 0.0, 1.0, &mut x, &Tolerances::default())
                .unwrap_err()
        };
        assert_eq!(x[0].to_bits(), before, "x changed");
        assert!(
            msg.contains("t = ") && msg.contains("h = ") && msg.contains("NaN"),
            "{msg}"
        );
    }
}

#[test]
fn recovers_from_non_finite_trial_states() {
    // x' = -sqrt(x) is NaN for x < 0; a first step of 5 overshoots.
    // Exact: sqrt(x) = 1 - t/2, so x(1) = 0.25.
    for stiff in [true, false] {
        let mut s = sys(1, |_, x, d| d[0] = -x[0].sqrt());
        let tl = Tolerances {
            h_initial: 5.0,
            ..tol(1e-8, 1e-12)
        };
        let mut x = [1.0];
        let st = run(stiff, &mut s, 1.0, &mut x, &tl);
        assert!(st.rejected > 0, "stiff={stiff}: no rejection exercised");
        assert!((x[0] - 0.25).abs() < 1e-6, "stiff={stiff}: {}", x[0]);
    }
}

#[test]
fn bad_arguments_are_errors() {
    let mut s = sys(2, |_, _, d| d.fill(0.0));
    let mut r = Rosenbrock23::new(2);
    let mut x = [1.0, 2.0];
    let bad = Tolerances {
        atol: 0.0,
        ..Default::default()
    };
    assert!(r
        .integrate(&mut s, 0.0, 1.0, &mut x, &bad)
        .unwrap_err()
        .contains("atol"));
    let ok = Tolerances::default();
    assert!(r.integrate(&mut s, 1.0, 0.0, &mut x, &ok).is_err());
    assert!(r.integrate(&mut s, 0.0, f64::NAN, &mut x, &ok).is_err());
    let mut x3 = [1.0, 2.0, 3.0];
    assert!(r.integrate(&mut s, 0.0, 1.0, &mut x3, &ok).unwrap_err().contains("3"));
    let mut xn = [f64::NAN, 0.0];
    assert!(DormandPrince45::new(2)
        .integrate(&mut s, 0.0, 1.0, &mut xn, &ok)
        .is_err());
    assert!(r.set_jacobian_scale(&[1.0]).is_err());
    assert!(r.set_jacobian_scale(&[1.0, -1.0]).is_err());
    r.set_step_size(f64::NAN);
    assert_eq!(r.step_size(), 0.0);
    assert!(Tolerances::default().validate().is_ok());
    assert_eq!(x, [1.0, 2.0]);
}

#[test]
fn each_state_can_have_its_own_absolute_tolerance() {
    // Error 1e-6 on both states, at zero: within atol 1e-6 for a state scaled by 1, twice over the
    // budget of a state scaled by 0.5.
    let mut tl = tol(0.0, 1e-6);
    assert!((tl.error_norm(&[1e-6, 1e-6], &[0.0; 2], &[0.0; 2]) - 1.0).abs() < 1e-12);
    tl.atol_scale = vec![1.0, 0.5];
    let expected = ((1.0 + 4.0) / 2.0f64).sqrt();
    assert!((tl.error_norm(&[1e-6, 1e-6], &[0.0; 2], &[0.0; 2]) - expected).abs() < 1e-12);
    assert!(tl.validate().is_ok());
    tl.atol_scale = vec![1.0, 0.0];
    assert!(tl.validate().is_err());
    // A scale per state or none: any other length is refused by the integrators.
    tl.atol_scale = vec![1.0];
    let mut x = [1.0, 1.0];
    let mut s = sys(2, |_, x, d| d.copy_from_slice(&[-x[0], -x[1]]));
    assert!(Rosenbrock23::new(2).integrate(&mut s, 0.0, 1.0, &mut x, &tl).is_err());
}

/// A linear system x' = A x that hands the integrator `factor` times its true Jacobian as the
/// analytic one: a wrong J, to check that a W-method keeps its order whatever J it is given.
struct LinearWithJacobian {
    a: [[f64; 2]; 2],
    factor: f64,
}

impl OdeSystem for LinearWithJacobian {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) {
        for i in 0..2 {
            d[i] = self.a[i][0] * x[0] + self.a[i][1] * x[1];
        }
    }
    fn jacobian(&mut self, _t: f64, _x: &[f64], jac: &mut nalgebra::DMatrix<f64>) -> Option<Result<(), String>> {
        for i in 0..2 {
            for j in 0..2 {
                jac[(i, j)] = self.factor * self.a[i][j];
            }
        }
        Some(Ok(()))
    }
    fn autonomous(&self) -> bool {
        true
    }
}

#[test]
fn ros34pw2_has_order_three_with_any_jacobian() {
    // Fixed steps on a damped oscillator (eigenvalues -0.5 +- 1.94i): halving h divides the error
    // by 2^3 with the exact J, with half of it and with none (J = 0, an explicit method then), the
    // W-method property of Rang & Angermann's tableau. A wrong coefficient breaks it (tried:
    // alpha_32 changed by 1e-4 gives an observed order of 0.7, gamma_43 by 1e-4 2.6; b_hat,
    // which only the error estimate uses, does not enter).
    let a = [[0.0, 1.0], [-4.0, -1.0]];
    let exact = {
        // x(t) of x'' + x' + 4 x = 0, x(0) = 1, x'(0) = 0, at t = 1.
        let (s, w): (f64, f64) = (-0.5, 15.0f64.sqrt() / 2.0);
        let t: f64 = 1.0;
        let x = (s * t).exp() * ((w * t).cos() - s / w * (w * t).sin());
        let v =
            (s * t).exp() * (s * (w * t).cos() - w * (w * t).sin() - s / w * (s * (w * t).sin() + w * (w * t).cos()));
        [x, v]
    };
    for factor in [1.0, 0.5, 0.0] {
        let mut errs = Vec::new();
        for h in [0.05, 0.025] {
            let mut r = Ros34pw2::with_policy(2, JacobianPolicy::EveryStep);
            let mut x = [1.0, 0.0];
            let tl = Tolerances {
                rtol: 1.0,
                atol: 1.0,
                atol_scale: Vec::new(),
                h_min: h,
                h_max: h,
                h_initial: h,
            };
            r.integrate(&mut LinearWithJacobian { a, factor }, 0.0, 1.0, &mut x, &tl)
                .unwrap();
            assert_eq!(r.stats().steps as f64, (1.0 / h).round());
            errs.push((x[0] - exact[0]).abs().max((x[1] - exact[1]).abs()));
        }
        let observed = (errs[0] / errs[1]).log2();
        assert!(
            (observed - 3.0).abs() < 0.3,
            "J x {factor}: observed order {observed} ({errs:?})"
        );
    }
}

#[test]
fn ros34pw2_solves_stiff_problems_with_a_kept_jacobian() {
    // Robertson's kinetics against the tight explicit reference, and the stiff chain: at the same
    // tolerances far more accurate than the Rosenbrock (2,3) pair with a kept J, and at a 100
    // times looser tolerance still as accurate, for fewer calls.
    let t1 = 40.0;
    let mut reference = [1.0, 0.0, 0.0];
    run(false, &mut robertson(), t1, &mut reference, &tol(1e-11, 1e-16));
    let mut r = Ros34pw2::new(3);
    let mut x = [1.0, 0.0, 0.0];
    r.integrate(&mut robertson(), 0.0, t1, &mut x, &tol(1e-5, 1e-11))
        .unwrap();
    for i in 0..3 {
        assert!(
            (x[i] - reference[i]).abs() < 2e-4 * reference[i].abs() + 1e-10,
            "x{i} {}",
            x[i]
        );
    }
    let start: Vec<f64> = (0..20)
        .map(|i| if i < 10 { 0.05 * (i as f64 * 0.7).sin() } else { 0.0 })
        .collect();
    let mut reference = start.clone();
    run(false, &mut stiff_chain(10), 2.0, &mut reference, &tol(1e-12, 1e-14));
    let tl = tol(1e-6, 1e-9);
    let error = |x: &[f64]| x.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    let mut ros23 = Rosenbrock23::new(20);
    let mut x23 = start.clone();
    ros23.integrate(&mut stiff_chain(10), 0.0, 2.0, &mut x23, &tl).unwrap();
    let ros34 = |tl: &Tolerances| {
        let mut r = Ros34pw2::new(20);
        let mut x = start.clone();
        r.integrate(&mut stiff_chain(10), 0.0, 2.0, &mut x, tl).unwrap();
        eprintln!("Ros34pw2 {tl:?}: error {:e}, {:?}", error(&x), r.stats());
        (error(&x), r.stats().clone())
    };
    eprintln!("Rosenbrock23: error {:e}, {:?}", error(&x23), ros23.stats());
    let (same, _) = ros34(&tl);
    assert!(same * 20.0 < error(&x23), "{same:e} vs {:e}", error(&x23));
    let (looser, stats) = ros34(&tol(1e-4, 1e-7));
    assert!(looser < error(&x23), "{looser:e} vs {:e}", error(&x23));
    assert!(
        stats.rhs_evals < ros23.stats().rhs_evals,
        "{stats:?} vs {:?}",
        ros23.stats()
    );
}

#[test]
fn a_call_that_would_never_end_stops_with_an_error_and_leaves_x_unchanged() {
    // An oscillation the step size must follow, asked over 1e9 s in one call.
    let tl = Tolerances {
        h_max: 1e-3,
        ..tol(1e-6, 1e-8)
    };
    for method in 0..METHODS.len() {
        let mut s = sys(2, |_, x, d| {
            d[0] = x[1];
            d[1] = -x[0];
        });
        let mut m = (METHODS[method].1)(2);
        let mut x = [1.0, 0.0];
        let e = m.integrate(&mut s, 0.0, 1e9, &mut x, &tl).unwrap_err();
        assert!(
            e.contains("100000 internal steps from t = 0 s reached only t = 10"),
            "{e}"
        );
        assert_eq!(x, [1.0, 0.0]);
    }
}
