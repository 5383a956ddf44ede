//! What the linearly implicit (Rosenbrock and W-) methods share: the Jacobian `J = df/dx` and
//! `T = df/dt`, when they are evaluated (a [`JacobianPolicy`]), and the LU factors of
//! `W = I - h gamma J` with the solves through them. One object, used by [`super::Rosenbrock23`]
//! and [`super::Ros34pw2`].

use super::{all_finite, eval, OdeSystem, Stats, SQRT_EPS};
use crate::numerics::linalg::{lu_in_place, lu_solve_in_place};
use nalgebra::DMatrix;

/// When the Jacobian is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JacobianPolicy {
    /// A fresh J at the start of every step (a Rosenbrock method proper).
    EveryStep,
    /// J kept across steps and calls, refreshed after a step rejected with an old J and after an
    /// age limit: the limit halves after such a rejection and doubles (up to `max_age` accepted
    /// steps) when a J served its whole life, so it settles at how long J stays good. Sound for a
    /// W-method, whose order holds for any approximation of J (Steihaug & Wolfbrandt 1979); an old
    /// J costs accuracy only through the error estimate, which the refresh on rejection guards.
    Reuse { max_age: u32 },
}

/// J, T, their age, and the factors of W.
///
/// Perturbation of `x_j` in a finite-difference column: `sqrt(eps) * max(|x_j|, s_j)` with
/// typical scale `s_j` (default 1e-3, see [`WMatrix::set_scales`]); of t:
/// `min(h, sqrt(eps) * max(|t|, |t + h|))` (as in `ode23s`). A column whose forward perturbation
/// gives non-finite derivatives is taken backward; if both fail the call errs (no step size can
/// fix a Jacobian at a given point). Work arrays are preallocated: nothing here allocates.
#[derive(Clone, Debug)]
pub(crate) struct WMatrix {
    n: usize,
    pub(crate) policy: JacobianPolicy,
    typical: Vec<f64>,
    x_tmp: Vec<f64>,
    f_tmp: Vec<f64>,
    jac: DMatrix<f64>,
    /// df/dt (0 for an autonomous system).
    pub(crate) dfdt: Vec<f64>,
    /// Accepted steps since J was evaluated; None when there is no J.
    age: Option<u32>,
    /// Steps a J may serve now (with `JacobianPolicy::Reuse`).
    age_limit: u32,
    /// The LU factors of W and the h gamma they were made for (NaN: none).
    lu: DMatrix<f64>,
    pivots: Vec<usize>,
    h_gamma: f64,
}

impl WMatrix {
    pub(crate) fn new(n: usize, policy: JacobianPolicy) -> Self {
        WMatrix {
            n,
            policy,
            typical: vec![1e-3; n],
            x_tmp: vec![0.0; n],
            f_tmp: vec![0.0; n],
            jac: DMatrix::zeros(n, n),
            dfdt: vec![0.0; n],
            age: None,
            age_limit: match policy {
                JacobianPolicy::EveryStep => 1,
                JacobianPolicy::Reuse { max_age } => max_age.max(1),
            },
            lu: DMatrix::zeros(n, n),
            pivots: vec![0; n],
            h_gamma: f64::NAN,
        }
    }

    /// Sets the typical magnitude `s_j` of each state (its units), the floor of the Jacobian
    /// perturbation `sqrt(eps) * max(|x_j|, s_j)`.
    pub(crate) fn set_scales(&mut self, name: &str, typical: &[f64]) -> Result<(), String> {
        if typical.len() != self.n {
            return Err(format!(
                "{name}: {} Jacobian scales for {} states",
                typical.len(),
                self.n
            ));
        }
        if let Some(j) = typical.iter().position(|s| !(s.is_finite() && *s > 0.0)) {
            return Err(format!(
                "{name}: Jacobian scale {j} must be finite and > 0, got {}",
                typical[j]
            ));
        }
        self.typical.copy_from_slice(typical);
        Ok(())
    }

    /// J and T at (t, x), where f(t, x) = f0: analytic or by differences.
    fn evaluate(
        &mut self,
        sys: &mut dyn OdeSystem,
        stats: &mut Stats,
        t: f64,
        x: &[f64],
        f0: &[f64],
        h: f64,
    ) -> Result<(), String> {
        stats.jacobians += 1;
        self.age = None;
        self.h_gamma = f64::NAN;
        match sys.jacobian(t, x, &mut self.jac) {
            Some(analytic) => analytic.map_err(|e| format!("analytic Jacobian: {e}"))?,
            None => {
                self.x_tmp.copy_from_slice(x);
                for j in 0..self.n {
                    self.jacobian_column(sys, stats, t, f0, j)?;
                }
            }
        }
        if sys.autonomous() {
            self.dfdt.fill(0.0);
        } else {
            self.time_derivative(sys, stats, t, x, f0, h)?;
        }
        self.age = Some(0);
        Ok(())
    }

    /// Column j of J by a forward difference, falling back to a backward one (`x_tmp` holds x).
    fn jacobian_column(
        &mut self,
        sys: &mut dyn OdeSystem,
        stats: &mut Stats,
        t: f64,
        f0: &[f64],
        j: usize,
    ) -> Result<(), String> {
        let xj = self.x_tmp[j];
        let mut last = String::new();
        for sign in [1.0, -1.0] {
            let delta = (xj + sign * SQRT_EPS * xj.abs().max(self.typical[j])) - xj;
            self.x_tmp[j] = xj + delta;
            let res = eval(sys, stats, t, &self.x_tmp, &mut self.f_tmp);
            self.x_tmp[j] = xj;
            match res {
                Ok(()) => {
                    for i in 0..self.n {
                        self.jac[(i, j)] = (self.f_tmp[i] - f0[i]) / delta;
                    }
                    return Ok(());
                }
                Err(e) => last = e,
            }
        }
        Err(format!(
            "Jacobian column {j} (x[{j}] = {xj}) is not finite on either side: {last}"
        ))
    }

    /// T = df/dt by a forward difference (backward if that is not finite).
    fn time_derivative(
        &mut self,
        sys: &mut dyn OdeSystem,
        stats: &mut Stats,
        t: f64,
        x: &[f64],
        f0: &[f64],
        h: f64,
    ) -> Result<(), String> {
        let dt = (SQRT_EPS * t.abs().max((t + h).abs())).min(h);
        let mut last = String::new();
        for sign in [1.0, -1.0] {
            let delta = (t + sign * dt) - t;
            match eval(sys, stats, t + delta, x, &mut self.f_tmp) {
                Ok(()) => {
                    for i in 0..self.n {
                        self.dfdt[i] = (self.f_tmp[i] - f0[i]) / delta;
                    }
                    return Ok(());
                }
                Err(e) => last = e,
            }
        }
        Err(format!("df/dt is not finite on either side of t: {last}"))
    }

    /// At the start of a step from (t, x) with f(t, x) = f0: a fresh J when the policy asks for
    /// one, else T alone for a system that depends on t.
    pub(crate) fn prepare(
        &mut self,
        sys: &mut dyn OdeSystem,
        stats: &mut Stats,
        t: f64,
        x: &[f64],
        f0: &[f64],
        h: f64,
    ) -> Result<(), String> {
        let fresh = match (self.policy, self.age) {
            (_, None) | (JacobianPolicy::EveryStep, _) => true,
            (JacobianPolicy::Reuse { max_age }, Some(age)) => {
                let expired = age >= self.age_limit;
                if expired {
                    // This J served its whole life: trust the next one longer.
                    self.age_limit = self.age_limit.saturating_mul(2).min(max_age.max(1));
                }
                expired
            }
        };
        if fresh {
            self.evaluate(sys, stats, t, x, f0, h)?;
        } else if !sys.autonomous() {
            // df/dt changes along the solution however slowly J does: one call keeps it current.
            self.time_derivative(sys, stats, t, x, f0, h)?;
        }
        Ok(())
    }

    /// After a rejected step: one that failed with an old J is retried with a fresh one, which
    /// serves half as long.
    pub(crate) fn rejected(
        &mut self,
        sys: &mut dyn OdeSystem,
        stats: &mut Stats,
        t: f64,
        x: &[f64],
        f0: &[f64],
        h: f64,
    ) -> Result<(), String> {
        if self.age.is_some_and(|age| age > 0) {
            self.age_limit = (self.age_limit / 2).max(1);
            self.evaluate(sys, stats, t, x, f0, h)?;
        }
        Ok(())
    }

    /// One more accepted step for J.
    pub(crate) fn accepted(&mut self) {
        self.age = self.age.map(|age| age.saturating_add(1));
    }

    /// Factorises W = I - h_gamma J unless the factors hold it already; false when singular.
    pub(crate) fn factorize(&mut self, stats: &mut Stats, h_gamma: f64) -> bool {
        if self.h_gamma == h_gamma {
            return true;
        }
        for j in 0..self.n {
            for i in 0..self.n {
                let identity = if i == j { 1.0 } else { 0.0 };
                self.lu[(i, j)] = identity - h_gamma * self.jac[(i, j)];
            }
        }
        stats.factorizations += 1;
        let ok = lu_in_place(&mut self.lu, &mut self.pivots);
        self.h_gamma = if ok { h_gamma } else { f64::NAN };
        ok
    }

    /// Solves W k = k in place with the current factors; false when the result is not finite.
    pub(crate) fn solve(&self, k: &mut [f64]) -> bool {
        lu_solve_in_place(&self.lu, &self.pivots, k);
        all_finite(k)
    }

    /// With a kept J: the age limit, then J's age, J and T (2 + n^2 + n numbers), or the limit
    /// and -1 when there is no J; nothing when J is evaluated every step.
    pub(crate) fn save(&self) -> Vec<f64> {
        if self.policy == JacobianPolicy::EveryStep {
            return Vec::new();
        }
        match self.age {
            None => vec![self.age_limit as f64, -1.0],
            Some(age) => {
                let mut s = Vec::with_capacity(2 + self.n * (self.n + 1));
                s.push(self.age_limit as f64);
                s.push(age as f64);
                s.extend(self.jac.iter());
                s.extend(&self.dfdt);
                s
            }
        }
    }

    pub(crate) fn restore(&mut self, name: &str, saved: &[f64]) -> Result<(), String> {
        let n = self.n;
        let count = |v: f64| (v >= 0.0 && v.fract() == 0.0 && v <= u32::MAX as f64).then_some(v as u32);
        let misfit = || {
            format!(
                "{name} ({:?}): {} saved numbers do not fit {n} states",
                self.policy,
                saved.len()
            )
        };
        match (self.policy, saved) {
            (JacobianPolicy::EveryStep, []) => {}
            (JacobianPolicy::Reuse { max_age }, [limit, rest @ ..]) => {
                let limit = count(*limit)
                    .filter(|l| (1..=max_age.max(1)).contains(l))
                    .ok_or_else(misfit)?;
                match rest {
                    [flag] if *flag == -1.0 => self.age = None,
                    [age, jt @ ..] if jt.len() == n * (n + 1) => {
                        let age = count(*age).ok_or_else(misfit)?;
                        self.jac.copy_from_slice(&jt[..n * n]);
                        self.dfdt.copy_from_slice(&jt[n * n..]);
                        self.age = Some(age);
                    }
                    _ => return Err(misfit()),
                }
                self.age_limit = limit;
            }
            _ => return Err(misfit()),
        }
        self.h_gamma = f64::NAN;
        Ok(())
    }
}
