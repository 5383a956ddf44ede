use super::w_matrix::{JacobianPolicy, WMatrix};
use super::{all_finite, eval, step_method_fields, OdeSystem, Stats, StepMethod, Tolerances, Trial};

/// Rang & Angermann (2005), "New Rosenbrock W-methods of order 3 for partial differential
/// algebraic equations of index 1", BIT 45, 761-787: ROS34PW2, in the form
/// `k_i = h f(x + sum_j alpha_ij k_j) + h J sum_j gamma_ij k_j`, `x_new = x + sum b_i k_i`,
/// the embedded solution with `b_hat`.
const GAMMA: f64 = 0.435_866_521_508_459;
const ALPHA: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.871_733_043_016_918_01, 0.0, 0.0, 0.0],
    [0.844_570_600_153_694_23, -0.112_990_642_364_841_85, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];
const GAMMAS: [[f64; 4]; 4] = [
    [GAMMA, 0.0, 0.0, 0.0],
    [-0.871_733_043_016_918_01, GAMMA, 0.0, 0.0],
    [-0.903_380_570_130_440_82, 0.054_180_672_388_095_326, GAMMA, 0.0],
    [
        0.242_123_807_060_953_46,
        -1.223_250_583_904_514_7,
        0.545_260_255_335_102_14,
        GAMMA,
    ],
];
const B: [f64; 4] = [
    0.242_123_807_060_953_46,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102_14,
    GAMMA,
];
const B_HAT: [f64; 4] = [
    0.378_109_031_458_193_69,
    -0.096_042_292_212_423_178,
    0.5,
    0.217_933_260_754_229_50,
];

/// The coefficients in the form that needs no product with J (Hairer & Wanner, Solving ODEs II,
/// sec. IV.7, eq. 7.25), with `u_i = sum_j gamma_ij k_j`:
/// `(I - h gamma J) u_i = h gamma f(x + sum_j a_ij u_j) + gamma sum_j c_ij u_j + gamma g_i h^2 T`,
/// `x_new = x + sum m_i u_i`, error `sum e_i u_i`; `a = alpha G^-1`, `c = diag(1/gamma) - G^-1`,
/// `m = b G^-1`, `e = (b - b_hat) G^-1`, `g_i = sum_j gamma_ij`, `t_i = sum_j alpha_ij`.
#[derive(Clone, Copy, Debug)]
struct Tableau {
    a: [[f64; 4]; 4],
    c: [[f64; 4]; 4],
    m: [f64; 4],
    e: [f64; 4],
    g: [f64; 4],
    t: [f64; 4],
}

impl Tableau {
    fn new() -> Tableau {
        // G^-1 of the lower-triangular G by forward substitution, column by column.
        let mut inv = [[0.0; 4]; 4];
        for col in 0..4 {
            for i in col..4 {
                let rhs = if i == col { 1.0 } else { 0.0 };
                let sum: f64 = (col..i).map(|j| GAMMAS[i][j] * inv[j][col]).sum();
                inv[i][col] = (rhs - sum) / GAMMAS[i][i];
            }
        }
        let times = |row: &[f64; 4]| -> [f64; 4] { std::array::from_fn(|j| (0..4).map(|l| row[l] * inv[l][j]).sum()) };
        let a = std::array::from_fn(|i| times(&ALPHA[i]));
        let c = std::array::from_fn(|i| std::array::from_fn(|j| if j < i { -inv[i][j] } else { 0.0 }));
        let diff: [f64; 4] = std::array::from_fn(|i| B[i] - B_HAT[i]);
        Tableau {
            a,
            c,
            m: times(&B),
            e: times(&diff),
            g: std::array::from_fn(|i| GAMMAS[i].iter().sum()),
            t: std::array::from_fn(|i| ALPHA[i].iter().sum()),
        }
    }
}

/// Stiff integrator: the Rosenbrock W-method ROS34PW2 of Rang & Angermann (2005), 4 stages,
/// order 3 with an embedded order-2 solution, both orders holding for any approximation of J (a
/// W-method), stiffly accurate and L-stable. Per step one factorisation of `W = I - h gamma J`, four
/// solves and four right-hand sides (at three stages and at the new state, which is the next
/// step's first). The solution
/// advances with the order-3 result; the controller uses the order-2 estimate (exponent 1/3,
/// safety 0.9).
///
/// Because its order does not rest on an exact J, an old J costs it less than it costs the
/// Rosenbrock (2,3) pair, whose order-3 error estimate needs the exact J: with
/// [`JacobianPolicy::Reuse`] (the default, at most 20 steps) J is kept while steps succeed, as
/// for [`super::Rosenbrock23`], through the same [`WMatrix`].
#[derive(Clone, Debug)]
pub struct Ros34pw2 {
    n: usize,
    h: f64,
    stats: Stats,
    tableau: Tableau,
    x: Vec<f64>,
    x_new: Vec<f64>,
    x_stage: Vec<f64>,
    /// f at x, and at the trial x_new (the next step's f0).
    f0: Vec<f64>,
    f_new: Vec<f64>,
    f_stage: Vec<f64>,
    u: [Vec<f64>; 4],
    err: Vec<f64>,
    w: WMatrix,
}

impl Ros34pw2 {
    /// An integrator for systems with `dim` states that keeps its Jacobian while steps succeed
    /// (for 20 steps at most); no step size set.
    pub fn new(dim: usize) -> Self {
        Self::with_policy(dim, JacobianPolicy::Reuse { max_age: 20 })
    }

    /// An integrator for systems with `dim` states with the given Jacobian policy.
    pub fn with_policy(dim: usize, policy: JacobianPolicy) -> Self {
        let v = || vec![0.0; dim];
        Ros34pw2 {
            n: dim,
            h: 0.0,
            stats: Stats::default(),
            tableau: Tableau::new(),
            x: v(),
            x_new: v(),
            x_stage: v(),
            f0: v(),
            f_new: v(),
            f_stage: v(),
            u: [v(), v(), v(), v()],
            err: v(),
            w: WMatrix::new(dim, policy),
        }
    }
}

impl StepMethod for Ros34pw2 {
    const NAME: &'static str = "Ros34pw2";
    const EXPONENT: f64 = 1.0 / 3.0;
    const SAFETY: f64 = 0.9;
    const PI: Option<(f64, f64)> = Some((0.7 / 3.0, 0.4 / 3.0));

    step_method_fields!();

    fn set_scales(&mut self, typical: &[f64]) -> Result<(), String> {
        self.w.set_scales(Self::NAME, typical)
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
        let tb = self.tableau;
        let hg = h * GAMMA;
        let singular = || Trial::Failed("W = I - h gamma J is singular or not finite".into());
        if !self.w.factorize(&mut self.stats, hg) {
            return singular();
        }
        for s in 0..4 {
            // The stage's derivative: f at x for the first, at x + sum a_sj u_j after it.
            let f: &[f64] = if s == 0 {
                &self.f0
            } else {
                for i in 0..n {
                    self.x_stage[i] = self.x[i] + (0..s).map(|j| tb.a[s][j] * self.u[j][i]).sum::<f64>();
                }
                if let Err(e) = eval(sys, &mut self.stats, t + tb.t[s] * h, &self.x_stage, &mut self.f_stage) {
                    return Trial::Failed(e);
                }
                &self.f_stage
            };
            let mut u = std::mem::take(&mut self.u[s]);
            for i in 0..n {
                let coupling: f64 = (0..s).map(|j| tb.c[s][j] * self.u[j][i]).sum();
                u[i] = hg * f[i] + GAMMA * (coupling + tb.g[s] * h * h * self.w.dfdt[i]);
            }
            let ok = self.w.solve(&mut u);
            self.u[s] = u;
            if !ok {
                return singular();
            }
        }
        for i in 0..n {
            self.x_new[i] = self.x[i] + (0..4).map(|j| tb.m[j] * self.u[j][i]).sum::<f64>();
            self.err[i] = (0..4).map(|j| tb.e[j] * self.u[j][i]).sum();
        }
        if !all_finite(&self.x_new) {
            return Trial::Failed("new state is not finite".into());
        }
        // f at the new state, the next step's first stage: a state where it is not finite is
        // rejected like any other failure.
        if let Err(e) = eval(sys, &mut self.stats, t + h, &self.x_new, &mut self.f_new) {
            return Trial::Failed(e);
        }
        Trial::Done(tol.error_norm(&self.err, &self.x, &self.x_new))
    }

    fn accept(&mut self) {
        std::mem::swap(&mut self.x, &mut self.x_new);
        std::mem::swap(&mut self.f0, &mut self.f_new);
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
