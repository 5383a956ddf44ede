//! A damped, safeguarded Newton method for small nonlinear systems `F(x) = 0` (a few unknowns):
//! finite-difference Jacobian, LU solve with a steepest-descent fallback when it is singular,
//! backtracking on the merit `|F|^2 / 2` (Armijo condition, Dennis & Schnabel 1996, algorithm
//! A6.3.1), and box bounds that clip every trial point. It never reports success unless the
//! scaled residual is below the tolerance.

use nalgebra::{DMatrix, DVector};

/// Settings of [`solve`].
#[derive(Clone, Debug)]
pub struct NewtonOptions {
    /// Converged when every `|F_i| / f_scale_i` is below this.
    pub tol: f64,
    pub max_iterations: usize,
    /// Smallest step fraction tried by the backtracking before giving up.
    pub min_damping: f64,
    /// Finite-difference step of unknown `i` is `fd_step * max(|x_i|, x_scale_i)`.
    pub fd_step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tol: 1e-10,
            max_iterations: 50,
            min_damping: 1e-4,
            fd_step: 1e-7,
        }
    }
}

/// The problem: unknown and residual scales (typical magnitudes) and bounds on the unknowns.
#[derive(Clone, Debug)]
pub struct NewtonProblem {
    pub x_scale: Vec<f64>,
    pub f_scale: Vec<f64>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
}

/// What [`solve`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct NewtonResult {
    pub x: Vec<f64>,
    /// Largest scaled residual at `x`.
    pub residual: f64,
    pub iterations: usize,
    pub evaluations: usize,
    pub converged: bool,
    /// Why it stopped when it did not converge.
    pub reason: String,
}

fn scaled_norm(f: &[f64], scale: &[f64]) -> (f64, f64) {
    let mut max = 0.0f64;
    let mut sq = 0.0;
    for (v, s) in f.iter().zip(scale) {
        let r = v / s;
        max = max.max(r.abs());
        sq += r * r;
    }
    if !sq.is_finite() {
        return (f64::INFINITY, f64::INFINITY);
    }
    (max, 0.5 * sq)
}

/// Solves `f(x) = 0` from `x0` (clipped into the bounds). `f` writes the residual and may fail
/// (an `Err` or a non-finite value is treated as an infinitely bad point: the step is shortened).
pub fn solve(
    f: &mut dyn FnMut(&[f64], &mut [f64]) -> Result<(), String>,
    x0: &[f64],
    p: &NewtonProblem,
    o: &NewtonOptions,
) -> NewtonResult {
    let n = x0.len();
    let clip = |x: &mut [f64]| {
        for i in 0..n {
            x[i] = x[i].clamp(p.lower[i], p.upper[i]);
        }
    };
    let mut evaluations = 0;
    let mut eval = |x: &[f64], out: &mut [f64], evaluations: &mut usize| -> (f64, f64) {
        *evaluations += 1;
        match f(x, out) {
            Ok(()) if out.iter().all(|v| v.is_finite()) => scaled_norm(out, &p.f_scale),
            _ => (f64::INFINITY, f64::INFINITY),
        }
    };
    let mut x = x0.to_vec();
    clip(&mut x);
    let mut fx = vec![0.0; n];
    let (mut max, mut merit) = eval(&x, &mut fx, &mut evaluations);
    let result = |x: Vec<f64>, residual: f64, iterations, evaluations, converged, reason: String| NewtonResult {
        x,
        residual,
        iterations,
        evaluations,
        converged,
        reason,
    };
    if !max.is_finite() {
        return result(
            x,
            max,
            0,
            evaluations,
            false,
            "the residual cannot be evaluated at the start".into(),
        );
    }
    let mut trial = vec![0.0; n];
    let mut ftrial = vec![0.0; n];
    for it in 0..o.max_iterations {
        if max < o.tol {
            return result(x, max, it, evaluations, true, String::new());
        }
        // Jacobian of the scaled residual by forward differences.
        let mut jac = DMatrix::<f64>::zeros(n, n);
        for j in 0..n {
            let mut h = o.fd_step * x[j].abs().max(p.x_scale[j]);
            if x[j] + h > p.upper[j] {
                h = -h;
            }
            trial.copy_from_slice(&x);
            trial[j] += h;
            let (m, _) = eval(&trial, &mut ftrial, &mut evaluations);
            if !m.is_finite() {
                return result(
                    x,
                    max,
                    it,
                    evaluations,
                    false,
                    format!("the residual fails next to the iterate (unknown {j})"),
                );
            }
            for i in 0..n {
                jac[(i, j)] = (ftrial[i] - fx[i]) / (h * p.f_scale[i]);
            }
        }
        let r = DVector::from_iterator(n, (0..n).map(|i| fx[i] / p.f_scale[i]));
        let grad = jac.transpose() * &r;
        let dx = match jac.clone().lu().solve(&(-&r)) {
            Some(d) if d.iter().all(|v| v.is_finite()) => d,
            _ => -&grad * (merit / grad.norm_squared().max(1e-300)),
        };
        // Backtracking on the merit with the Armijo condition (slope of the clipped direction).
        let mut lambda = 1.0;
        let accepted = loop {
            for i in 0..n {
                trial[i] = x[i] + lambda * dx[i];
            }
            clip(&mut trial);
            let (m, mer) = eval(&trial, &mut ftrial, &mut evaluations);
            let step: Vec<f64> = (0..n).map(|i| trial[i] - x[i]).collect();
            let slope: f64 = (0..n).map(|i| grad[i] * step[i]).sum();
            if mer.is_finite() && mer <= merit + 1e-4 * slope.min(0.0) && (mer < merit || m < o.tol) {
                break Some((m, mer));
            }
            lambda *= 0.5;
            if lambda < o.min_damping {
                break None;
            }
        };
        match accepted {
            Some((m, mer)) => {
                x.copy_from_slice(&trial);
                fx.copy_from_slice(&ftrial);
                max = m;
                merit = mer;
            }
            None => {
                return result(
                    x,
                    max,
                    it,
                    evaluations,
                    false,
                    format!("no descent along the Newton direction (largest scaled residual {max:.3e})"),
                )
            }
        }
    }
    let converged = max < o.tol;
    let reason = if converged {
        String::new()
    } else {
        format!(
            "{} iterations without convergence (largest scaled residual {max:.3e})",
            o.max_iterations
        )
    };
    result(x, max, o.max_iterations, evaluations, converged, reason)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(n: usize, lo: f64, hi: f64) -> NewtonProblem {
        NewtonProblem {
            x_scale: vec![1.0; n],
            f_scale: vec![1.0; n],
            lower: vec![lo; n],
            upper: vec![hi; n],
        }
    }

    #[test]
    fn solves_a_nonlinear_pair_quadratically() {
        // x^2 + y^2 = 4, x y = 1: root near (1.932, 0.5176).
        let mut f = |x: &[f64], r: &mut [f64]| {
            r[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
            r[1] = x[0] * x[1] - 1.0;
            Ok(())
        };
        let res = solve(&mut f, &[2.0, 0.3], &problem(2, -10.0, 10.0), &NewtonOptions::default());
        assert!(res.converged, "{res:?}");
        let (x, y) = (res.x[0], res.x[1]);
        assert!((x * x + y * y - 4.0).abs() < 1e-10 && (x * y - 1.0).abs() < 1e-10);
        assert!(res.iterations <= 6, "{}", res.iterations);
    }

    #[test]
    fn damping_rescues_a_start_where_the_full_step_overshoots() {
        // arctan(x) = 0 from x0 = 3: the undamped Newton iteration diverges for |x0| > 1.39.
        let mut f = |x: &[f64], r: &mut [f64]| {
            r[0] = x[0].atan();
            Ok(())
        };
        let res = solve(&mut f, &[3.0], &problem(1, -100.0, 100.0), &NewtonOptions::default());
        assert!(res.converged && res.x[0].abs() < 1e-9, "{res:?}");
    }

    #[test]
    fn failing_points_shorten_the_step() {
        // Residual undefined for x < 0.5 (e.g. a regime the model cannot evaluate).
        let mut f = |x: &[f64], r: &mut [f64]| {
            if x[0] < 0.5 {
                return Err("undefined".into());
            }
            r[0] = x[0] - 1.0 + 0.5 * (x[0] - 1.0).powi(3);
            Ok(())
        };
        let res = solve(&mut f, &[4.0], &problem(1, -100.0, 100.0), &NewtonOptions::default());
        assert!(res.converged && (res.x[0] - 1.0).abs() < 1e-9, "{res:?}");
    }

    #[test]
    fn no_root_is_reported_not_hidden() {
        // x^2 + 1 = 0 has no real root: never converged, with a reason.
        let mut f = |x: &[f64], r: &mut [f64]| {
            r[0] = x[0] * x[0] + 1.0;
            Ok(())
        };
        let res = solve(&mut f, &[0.7], &problem(1, -10.0, 10.0), &NewtonOptions::default());
        assert!(!res.converged);
        assert!(!res.reason.is_empty());
        assert!(res.residual >= 1.0 - 1e-12);
    }

    #[test]
    fn bounds_hold_every_iterate() {
        // Root at x = 2 inside [0, 5]; started at the bound, the clipped steps stay inside.
        let mut seen_outside = false;
        let mut f = |x: &[f64], r: &mut [f64]| {
            seen_outside |= x[0] < 0.0 || x[0] > 5.0;
            r[0] = (x[0] - 2.0).exp() - 1.0;
            Ok(())
        };
        let res = solve(&mut f, &[5.0], &problem(1, 0.0, 5.0), &NewtonOptions::default());
        assert!(res.converged && (res.x[0] - 2.0).abs() < 1e-9, "{res:?}");
        assert!(!seen_outside);
    }
}
