use super::w_matrix::{JacobianPolicy, WMatrix};
use super::{all_finite, eval, step_method_fields, OdeSystem, Stats, StepMethod, Tolerances, Trial};

/// Shampine & Reichelt (1997) modified Rosenbrock formula: `d = 1/(2+sqrt 2)`.
const ROS_D: f64 = 0.292_893_218_813_452_5;
/// Shampine & Reichelt (1997): `e32 = 6 + sqrt 2`.
const ROS_E32: f64 = 7.414_213_562_373_095;

/// Stiff integrator: the modified Rosenbrock (2,3) pair of Shampine &
/// Reichelt (1997, "The MATLAB ODE suite", sec. 3), as in MATLAB's `ode23s`.
///
/// Per step, with `W = I - h d J`, `T = df/dt`, `F0 = f(t, x)`:
/// `k1 = W^-1 (F0 + h d T)`, `F1 = f(t + h/2, x + h k1/2)`,
/// `k2 = W^-1 (F1 - k1) + k1`, `x_new = x + h k2` (order 2),
/// `F2 = f(t + h, x_new)` (reused as the next F0: FSAL),
/// `k3 = W^-1 (F2 - e32 (k2 - F1) - 2 (k1 - F0) + h d T)`,
/// error estimate `h/6 (k1 - 2 k2 + k3)` (order 3), controller exponent 1/3,
/// safety 0.8.
///
/// Jacobian policy ([`JacobianPolicy`], held by the [`WMatrix`] it shares with
/// [`super::Ros34pw2`]): `J = df/dx` and `T = df/dt` are evaluated at a step's start, J from the
/// system's analytic Jacobian when it has one ([`OdeSystem::jacobian`]), else by forward
/// differences (n extra rhs calls), T by one forward difference (T = 0 without a call for an
/// autonomous system, [`OdeSystem::autonomous`]); then either every step, or kept while steps
/// succeed (T then still every step). W = I - h d J is factorised in place (no allocation), and
/// the factors reused while h and J stay the same (a retry after a rejection needs new ones;
/// holding h for the sake of the factors was tried on the C-Plane and saved nothing).
///
/// Work arrays are preallocated; the step loop allocates nothing.
#[derive(Clone, Debug)]
pub struct Rosenbrock23 {
    n: usize,
    h: f64,
    stats: Stats,
    x: Vec<f64>,
    x_new: Vec<f64>,
    x_tmp: Vec<f64>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    f2: Vec<f64>,
    err: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    w: WMatrix,
}

impl Rosenbrock23 {
    /// An integrator for systems with `dim` states that keeps its Jacobian while steps succeed
    /// (for 20 steps at most); no step size set.
    pub fn new(dim: usize) -> Self {
        Self::with_policy(dim, JacobianPolicy::Reuse { max_age: 20 })
    }

    /// An integrator for systems with `dim` states with the given Jacobian policy.
    pub fn with_policy(dim: usize, policy: JacobianPolicy) -> Self {
        let v = || vec![0.0; dim];
        Rosenbrock23 {
            n: dim,
            h: 0.0,
            stats: Stats::default(),
            x: v(),
            x_new: v(),
            x_tmp: v(),
            f0: v(),
            f1: v(),
            f2: v(),
            err: v(),
            k1: v(),
            k2: v(),
            k3: v(),
            w: WMatrix::new(dim, policy),
        }
    }

    /// Sets the typical magnitude `s_j` of each state (its units), the floor
    /// of the Jacobian perturbation `sqrt(eps) * max(|x_j|, s_j)`.
    pub fn set_jacobian_scale(&mut self, typical: &[f64]) -> Result<(), String> {
        self.w.set_scales(Self::NAME, typical)
    }
}

impl StepMethod for Rosenbrock23 {
    const NAME: &'static str = "Rosenbrock23";
    const EXPONENT: f64 = 1.0 / 3.0;
    const SAFETY: f64 = 0.8;

    step_method_fields!();

    fn set_scales(&mut self, typical: &[f64]) -> Result<(), String> {
        self.set_jacobian_scale(typical)
    }

    fn begin(&mut self, sys: &mut dyn OdeSystem, t: f64, x: &[f64]) -> Result<(), String> {
        self.x.copy_from_slice(x);
        eval(sys, &mut self.stats, t, &self.x, &mut self.f0).map_err(|e| format!("cannot start: {e}"))
    }

    fn prepare(&mut self, sys: &mut dyn OdeSystem, t: f64, h: f64) -> Result<(), String> {
        self.w.prepare(sys, &mut self.stats, t, &self.x, &self.f0, h)
    }

    fn rejected(&mut self, sys: &mut dyn OdeSystem, t: f64, h: f64) -> Result<(), String> {
        self.w.rejected(sys, &mut self.stats, t, &self.x, &self.f0, h)
    }

    fn attempt(&mut self, sys: &mut dyn OdeSystem, t: f64, h: f64, tol: &Tolerances) -> Trial {
        let n = self.n;
        let hd = h * ROS_D;
        let singular = || Trial::Failed("W = I - h d J is singular or not finite".into());
        if !self.w.factorize(&mut self.stats, hd) {
            return singular();
        }
        // Stage 1.
        for i in 0..n {
            self.k1[i] = self.f0[i] + hd * self.w.dfdt[i];
        }
        let mut k = std::mem::take(&mut self.k1);
        let ok = self.w.solve(&mut k);
        self.k1 = k;
        if !ok {
            return singular();
        }
        // Stage 2 at the midpoint.
        for i in 0..n {
            self.x_tmp[i] = self.x[i] + 0.5 * h * self.k1[i];
        }
        if let Err(e) = eval(sys, &mut self.stats, t + 0.5 * h, &self.x_tmp, &mut self.f1) {
            return Trial::Failed(e);
        }
        for i in 0..n {
            self.k2[i] = self.f1[i] - self.k1[i];
        }
        let mut k = std::mem::take(&mut self.k2);
        let ok = self.w.solve(&mut k);
        self.k2 = k;
        if !ok {
            return singular();
        }
        for i in 0..n {
            self.k2[i] += self.k1[i];
            self.x_new[i] = self.x[i] + h * self.k2[i];
        }
        if !all_finite(&self.x_new) {
            return Trial::Failed("new state is not finite".into());
        }
        // Error-estimate stage at t + h (FSAL).
        if let Err(e) = eval(sys, &mut self.stats, t + h, &self.x_new, &mut self.f2) {
            return Trial::Failed(e);
        }
        for i in 0..n {
            self.k3[i] = self.f2[i] - ROS_E32 * (self.k2[i] - self.f1[i]) - 2.0 * (self.k1[i] - self.f0[i])
                + hd * self.w.dfdt[i];
        }
        let mut k = std::mem::take(&mut self.k3);
        let ok = self.w.solve(&mut k);
        self.k3 = k;
        if !ok {
            return singular();
        }
        for i in 0..n {
            self.err[i] = h / 6.0 * (self.k1[i] - 2.0 * self.k2[i] + self.k3[i]);
        }
        Trial::Done(tol.error_norm(&self.err, &self.x, &self.x_new))
    }

    fn accept(&mut self) {
        std::mem::swap(&mut self.x, &mut self.x_new);
        std::mem::swap(&mut self.f0, &mut self.f2);
        self.w.accepted();
    }

    /// With a kept J: the age limit, then J's age, J and T (2 + n^2 + n numbers), or the limit
    /// and -1 when there is no J; nothing when J is evaluated every step.
    fn save_extra(&self) -> Vec<f64> {
        self.w.save()
    }

    fn restore_extra(&mut self, saved: &[f64]) -> Result<(), String> {
        self.w.restore(Self::NAME, saved)
    }

    fn state(&self) -> &[f64] {
        &self.x
    }
}
