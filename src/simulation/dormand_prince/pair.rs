//! The embedded Runge-Kutta pair of Dormand and Prince, 5(4): seven stages, the last
//! one at the new point (first same as last), a fourth-order error estimate, and a
//! fourth-order continuous extension for output between the step's ends
//! (Hairer, Norsett and Wanner, Solving Ordinary Differential Equations I, Sect. II.5-6).
//! Everything lives in fixed-size arrays: a step allocates nothing.

/// The nodes c_2..c_6 (c_7 = 1).
const C: [f64; 5] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0];

const A21: f64 = 1.0 / 5.0;
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
/// The fifth-order weights b_1..b_6 (b_2 = 0, b_7 = 0), which are also the seventh
/// stage's row.
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
/// b - b* for stages 1..7: the difference of the fifth- and fourth-order solutions.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// The dense-output weights d_1..d_7 (d_2 = 0) of the continuous extension.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// A right-hand side's value: the derivative, and whatever was computed with it.
pub trait Rate<const N: usize> {
    fn rate(&self) -> &[f64; N];
}

impl<const N: usize> Rate<N> for [f64; N] {
    fn rate(&self) -> &[f64; N] {
        self
    }
}

/// One trial step from (t, y) of length h.
#[derive(Debug, Clone, Copy)]
pub struct Trial<const N: usize, R> {
    pub h: f64,
    /// The fifth-order solution at t + h.
    pub y: [f64; N],
    /// The fifth-order minus the fourth-order solution: the local error estimate.
    pub error: [f64; N],
    /// The right-hand side at (t + h, y), the next step's first stage.
    pub end_rate: R,
    /// The coefficients of the continuous extension, see [`Trial::dense`].
    dense: [[f64; N]; 5],
}

/// One Dormand-Prince step of length `h` from (t, y), where `k1` = f(t, y).
/// `f` returns the derivative and anything that comes with it (the forces behind it);
/// the last evaluation, at the new point, is kept whole in [`Trial::end_rate`].
pub fn step<const N: usize, R: Rate<N>>(
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
    mut f: impl FnMut(f64, &[f64; N]) -> R,
) -> Trial<N, R> {
    let combine = |weights: &[f64], stages: &[&[f64; N]]| {
        let mut out = *y;
        for (i, o) in out.iter_mut().enumerate() {
            let sum: f64 = weights.iter().zip(stages).map(|(w, k)| w * k[i]).sum();
            *o += h * sum;
        }
        out
    };
    let k2 = *f(t + C[0] * h, &combine(&[A21], &[k1])).rate();
    let k3 = *f(t + C[1] * h, &combine(&A3, &[k1, &k2])).rate();
    let k4 = *f(t + C[2] * h, &combine(&A4, &[k1, &k2, &k3])).rate();
    let k5 = *f(t + C[3] * h, &combine(&A5, &[k1, &k2, &k3, &k4])).rate();
    let k6 = *f(t + C[4] * h, &combine(&A6, &[k1, &k2, &k3, &k4, &k5])).rate();
    let y_new = combine(&B, &[k1, &k2, &k3, &k4, &k5, &k6]);
    let end_rate = f(t + h, &y_new);
    let k7 = *end_rate.rate();
    let stages = [k1, &k2, &k3, &k4, &k5, &k6, &k7];
    let weighted = |weights: &[f64; 7], i: usize| -> f64 {
        h * weights
            .iter()
            .zip(&stages)
            .map(|(w, k)| w * k[i])
            .sum::<f64>()
    };
    let mut error = [0.0; N];
    let mut dense = [[0.0; N]; 5];
    for i in 0..N {
        error[i] = weighted(&E, i);
        let rise = y_new[i] - y[i];
        let start_excess = h * k1[i] - rise;
        dense[0][i] = y[i];
        dense[1][i] = rise;
        dense[2][i] = start_excess;
        dense[3][i] = rise - h * k7[i] - start_excess;
        dense[4][i] = weighted(&D, i);
    }
    Trial {
        h,
        y: y_new,
        error,
        end_rate,
        dense,
    }
}

impl<const N: usize, R> Trial<N, R> {
    /// The continuous extension at t + theta h, 0 <= theta <= 1: fourth order, equal to
    /// the step's ends at theta = 0 and 1 with their derivatives.
    pub fn dense(&self, theta: f64) -> [f64; N] {
        let [y0, rise, start_excess, end_excess, correction] = &self.dense;
        let rest = 1.0 - theta;
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = y0[i]
                + theta
                    * (rise[i]
                        + rest
                            * (start_excess[i] + theta * (end_excess[i] + rest * correction[i])));
        }
        out
    }

    /// The root-mean-square of the error estimate, each component divided by its
    /// tolerance `absolute[i] + relative * max(|y0_i|, |y1_i|)`: a step is acceptable
    /// when this is at most 1.
    pub fn error_norm(&self, absolute: &[f64; N], relative: f64) -> f64 {
        let y0 = &self.dense[0];
        let sum: f64 = (0..N)
            .map(|i| {
                let scale = absolute[i] + relative * y0[i].abs().max(self.y[i].abs());
                (self.error[i] / scale).powi(2)
            })
            .sum();
        (sum / N as f64).sqrt()
    }
}

/// Step-size control with a proportional-integral (PI) controller: the new step
/// follows the current error and, weakly, the previous accepted one, which keeps the
/// step steady where stability rather than accuracy limits it (Hairer and Wanner,
/// Solving Ordinary Differential Equations II, Sect. IV.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepControl {
    /// The error norm of the last accepted step.
    previous_error: f64,
    /// Whether the last trial was rejected, so that the retry does not grow.
    rejected: bool,
}

/// Exponents of the PI controller for a method of order 5 (error estimate of order 4).
const PI_BETA: f64 = 0.04;
const PI_ALPHA: f64 = 0.2 - 0.75 * PI_BETA;
/// A safety factor below 1 and the bounds of the step's change in one go.
const SAFETY: f64 = 0.9;
const MAX_SHRINK: f64 = 0.2;
const MAX_GROWTH: f64 = 10.0;
/// The smallest error norm the controller looks at, so that a zero error does not
/// ask for an infinite step.
const MIN_ERROR: f64 = 1e-4;

impl Default for StepControl {
    fn default() -> Self {
        Self {
            previous_error: MIN_ERROR,
            rejected: false,
        }
    }
}

/// What the controller decided about a trial step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    pub accepted: bool,
    /// The length of the next trial step (a retry when rejected).
    pub next_h: f64,
}

impl StepControl {
    /// Judges a trial step of length h with error norm `error` (NaN counts as too large).
    pub fn judge(&mut self, h: f64, error: f64) -> Verdict {
        if error.is_nan() || error > 1.0 {
            let error = if error.is_nan() { f64::INFINITY } else { error };
            let factor = (SAFETY * error.powf(-0.2)).max(MAX_SHRINK);
            self.rejected = true;
            return Verdict {
                accepted: false,
                next_h: h * factor,
            };
        }
        let error = error.max(MIN_ERROR);
        let factor = SAFETY * error.powf(-PI_ALPHA) * self.previous_error.powf(PI_BETA);
        let mut factor = factor.clamp(MAX_SHRINK, MAX_GROWTH);
        if self.rejected {
            factor = factor.min(1.0);
        }
        self.previous_error = error;
        self.rejected = false;
        Verdict {
            accepted: true,
            next_h: h * factor,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The harmonic oscillator y'' = -y as a system, with y(0) = 0, y'(0) = 1: the
    /// solution is (sin t, cos t).
    fn oscillator(_t: f64, y: &[f64; 2]) -> [f64; 2] {
        [y[1], -y[0]]
    }

    /// Fixed steps of length h from 0 to `end`; the error at the end.
    fn global_error(h: f64, end: f64) -> f64 {
        let mut y = [0.0, 1.0];
        let steps = (end / h).round() as usize;
        for i in 0..steps {
            let t = i as f64 * h;
            y = step(t, &y, &oscillator(t, &y), h, oscillator).y;
        }
        (y[0] - end.sin()).hypot(y[1] - end.cos())
    }

    #[test]
    fn the_solution_is_fifth_order() {
        // Halving the step divides the global error by 2^5 = 32.
        let coarse = global_error(0.2, 4.0);
        let fine = global_error(0.1, 4.0);
        let order = (coarse / fine).log2();
        assert!((order - 5.0).abs() < 0.15, "observed order {order}");
        assert!(fine < 2e-7, "{fine}");
    }

    #[test]
    fn the_error_estimate_is_of_fifth_order_in_h_and_close_to_the_true_error() {
        // The estimate is y5 - y4, dominated by the fourth-order solution's local
        // error, O(h^5).
        let estimate = |h: f64| {
            let y = [0.3f64.sin(), 0.3f64.cos()];
            let trial = step(0.3, &y, &oscillator(0.3, &y), h, oscillator);
            let exact = [(0.3 + h).sin(), (0.3 + h).cos()];
            let true_error_y4 = (trial.y[0] - trial.error[0] - exact[0])
                .hypot(trial.y[1] - trial.error[1] - exact[1]);
            (trial.error[0].hypot(trial.error[1]), true_error_y4)
        };
        let (coarse, coarse_true) = estimate(0.4);
        let (fine, _) = estimate(0.2);
        let order = (coarse / fine).log2();
        assert!((order - 5.0).abs() < 0.2, "observed order {order}");
        assert!(
            (coarse - coarse_true).abs() < 0.1 * coarse_true,
            "{coarse} vs {coarse_true}"
        );
    }

    #[test]
    fn dense_output_is_fourth_order_and_meets_the_ends() {
        let y = [0.0, 1.0];
        let interpolation_error = |h: f64| {
            let trial = step(0.0, &y, &oscillator(0.0, &y), h, oscillator);
            assert_eq!(trial.dense(0.0), y);
            let end = trial.dense(1.0);
            assert!((end[0] - trial.y[0]).abs() < 1e-15 && (end[1] - trial.y[1]).abs() < 1e-15);
            (1..10)
                .map(|i| {
                    let theta = i as f64 / 10.0;
                    let at = trial.dense(theta);
                    let t = theta * h;
                    (at[0] - t.sin()).hypot(at[1] - t.cos())
                })
                .fold(0.0, f64::max)
        };
        // A local error of O(h^5) for a fourth-order continuous extension.
        let order = (interpolation_error(0.4) / interpolation_error(0.2)).log2();
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
        let fine = interpolation_error(0.2);
        assert!(fine < 2e-7, "{fine}");
    }

    #[test]
    fn the_controller_grows_shrinks_and_rejects() {
        let mut control = StepControl::default();
        // A zero error counts as 1e-4: 0.9 (1e-4)^-0.17 (1e-4)^0.04, about 3x.
        let v = control.judge(1.0, 0.0);
        let expected = 0.9 * 1e-4f64.powf(-0.13);
        assert!(
            v.accepted && (v.next_h - expected).abs() < 1e-12,
            "{}",
            v.next_h
        );
        // An error of 1 is just acceptable and shrinks the step: 0.9 (1e-4)^0.04.
        let v = control.judge(1.0, 1.0);
        let expected = 0.9 * 1e-4f64.powf(0.04);
        assert!(
            v.accepted && (v.next_h - expected).abs() < 1e-12,
            "{}",
            v.next_h
        );
        // Too large an error rejects; the retry after a rejection does not grow.
        let v = control.judge(1.0, 32.0);
        assert!(
            !v.accepted && (v.next_h - 0.45).abs() < 1e-12,
            "{}",
            v.next_h
        );
        let v = control.judge(0.45, 1e-3);
        assert!(v.accepted && v.next_h <= 0.45);
        // NaN is rejected with the largest shrink.
        let v = control.judge(1.0, f64::NAN);
        assert!(!v.accepted && (v.next_h - MAX_SHRINK).abs() < 1e-12);
    }

    #[test]
    fn adaptive_steps_keep_the_global_error_near_the_tolerance() {
        // y' = -y from y = 1 over 0..10: the end value is e^-10.
        let decay = |_t: f64, y: &[f64; 1]| [-y[0]];
        for tolerance in [1e-6, 1e-9] {
            let (mut t, mut y, mut h) = (0.0, [1.0], 0.1f64);
            let mut control = StepControl::default();
            let mut steps = 0;
            while t < 10.0 {
                let h_try = h.min(10.0 - t);
                let trial = step(t, &y, &decay(t, &y), h_try, decay);
                let verdict = control.judge(h_try, trial.error_norm(&[tolerance], tolerance));
                if verdict.accepted {
                    t += h_try;
                    y = trial.y;
                    steps += 1;
                }
                h = verdict.next_h;
            }
            let error = (y[0] - (-10f64).exp()).abs();
            assert!(
                error < 10.0 * tolerance,
                "tolerance {tolerance}: error {error}"
            );
            assert!(steps < 200, "{steps} steps");
        }
    }
}
