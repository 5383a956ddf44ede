use super::{all_finite, eval, step_method_fields, OdeSystem, Stats, StepMethod, Tolerances, Trial};

/// Dormand & Prince (1980) RK5(4)7M nodes c_i.
pub(super) const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
/// Dormand & Prince (1980) RK5(4)7M coupling coefficients a_ij (row i, j < i).
pub(super) const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Dormand & Prince (1980): 5th-order weights b_i minus 4th-order weights b*_i.
pub(super) const DP_E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];

/// Non-stiff integrator: the explicit Runge-Kutta 5(4) pair of Dormand &
/// Prince (1980), local extrapolation (5th-order solution), FSAL, controller
/// exponent 1/5 with safety 0.9. No allocation in the step loop.
#[derive(Clone, Debug)]
pub struct DormandPrince45 {
    n: usize,
    h: f64,
    stats: Stats,
    x: Vec<f64>,
    x_new: Vec<f64>,
    x_tmp: Vec<f64>,
    err: Vec<f64>,
    /// Stage derivatives k_1..k_7; k[0] is f(t, x), k[6] is f(t + h, x_new).
    k: [Vec<f64>; 7],
}

impl DormandPrince45 {
    /// An integrator for systems with `dim` states; no step size set.
    pub fn new(dim: usize) -> Self {
        DormandPrince45 {
            n: dim,
            h: 0.0,
            stats: Stats::default(),
            x: vec![0.0; dim],
            x_new: vec![0.0; dim],
            x_tmp: vec![0.0; dim],
            err: vec![0.0; dim],
            k: std::array::from_fn(|_| vec![0.0; dim]),
        }
    }
}

impl StepMethod for DormandPrince45 {
    const NAME: &'static str = "DormandPrince45";
    const EXPONENT: f64 = 1.0 / 5.0;
    const SAFETY: f64 = 0.9;

    step_method_fields!();

    fn begin(&mut self, sys: &mut dyn OdeSystem, t: f64, x: &[f64]) -> Result<(), String> {
        self.x.copy_from_slice(x);
        eval(sys, &mut self.stats, t, &self.x, &mut self.k[0]).map_err(|e| format!("cannot start: {e}"))
    }

    fn prepare(&mut self, _sys: &mut dyn OdeSystem, _t: f64, _h: f64) -> Result<(), String> {
        Ok(())
    }

    fn attempt(&mut self, sys: &mut dyn OdeSystem, t: f64, h: f64, tol: &Tolerances) -> Trial {
        for s in 1..7 {
            for i in 0..self.n {
                let incr: f64 = (0..s).map(|j| DP_A[s][j] * self.k[j][i]).sum();
                self.x_tmp[i] = self.x[i] + h * incr;
            }
            if s == 6 {
                // Row 7 of A is the 5th-order solution.
                self.x_new.copy_from_slice(&self.x_tmp);
                if !all_finite(&self.x_new) {
                    return Trial::Failed("new state is not finite".into());
                }
            }
            let (_, rest) = self.k.split_at_mut(s);
            if let Err(e) = eval(sys, &mut self.stats, t + DP_C[s] * h, &self.x_tmp, &mut rest[0]) {
                return Trial::Failed(e);
            }
        }
        for i in 0..self.n {
            self.err[i] = h * (0..7).map(|j| DP_E[j] * self.k[j][i]).sum::<f64>();
        }
        Trial::Done(tol.error_norm(&self.err, &self.x, &self.x_new))
    }

    fn accept(&mut self) {
        std::mem::swap(&mut self.x, &mut self.x_new);
        self.k.swap(0, 6);
    }

    fn state(&self) -> &[f64] {
        &self.x
    }
}
