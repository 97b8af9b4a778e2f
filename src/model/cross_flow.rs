//! Hull cross-flow forces, Eqs. (32)-(35): quadratic drag of the local transverse flow
//! v + r x along the hull, with the drag coefficient C(x) of Eq. (35).
//!
//! The integrals are evaluated in closed form (the paper's Addendum): with xi = x/l and
//! w = r l, the local flow v + w xi changes sign at most once, at xi0 = -v/w, and each
//! side of that point is a polynomial integrated exactly.

use super::{Force3, HullGeometry, Velocity};
use crate::units::sign_or_plus;

/// Exponents of the terms of C(x) = a0 + a7 (x/l)^7 + a8 (x/l)^8 + a9 (x/l)^9.
pub const TERM_EXPONENTS: [i32; 4] = [0, 7, 8, 9];

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossFlow {
    /// a0, a7, a8, a9 in the order of [`TERM_EXPONENTS`].
    pub coefficients: [f64; 4],
}

impl CrossFlow {
    /// The local drag coefficient C(x/l) of Eq. (35).
    pub fn local_drag_coefficient(&self, x_over_l: f64) -> f64 {
        self.coefficients
            .iter()
            .zip(TERM_EXPONENTS)
            .map(|(a, k)| a * x_over_l.powi(k))
            .sum()
    }

    /// The mean of C over the length: a0 + a8/9 (the odd terms average out).
    pub fn mean_drag_coefficient(&self) -> f64 {
        self.coefficients[0] + self.coefficients[2] / 9.0
    }

    /// Y_HC, N_HC of Eqs. (32)-(33) (no surge component).
    pub fn forces(&self, velocity: Velocity, hull: HullGeometry) -> Force3 {
        self.term_forces(velocity, hull)
            .into_iter()
            .fold(Force3::ZERO, |sum, f| sum + f)
    }

    /// The contribution of each polynomial term a_k (x/l)^k, as plotted in Fig. 7.
    pub fn term_forces(&self, velocity: Velocity, hull: HullGeometry) -> [Force3; 4] {
        let l = hull.half_length_m();
        let integrals = basis_integrals(velocity.v_m_s, velocity.r_rad_s, l);
        let factor = -0.5 * hull.water_density_kg_m3 * hull.draft_m;
        let mut out = [Force3::ZERO; 4];
        for (i, (side, moment)) in integrals.into_iter().enumerate() {
            let a = self.coefficients[i];
            out[i] = Force3::new(0.0, factor * a * side, factor * a * moment);
        }
        out
    }
}

/// For each term exponent k: the integrals over -l..l of (x/l)^k f|f| and of
/// (x/l)^k f|f| x, where f = v + r x. With xi = x/l these are l I_k and l^2 I_(k+1),
/// where I_j is the integral over -1..1 of xi^j f|f| dxi ([`unit_integral`]).
fn basis_integrals(v: f64, r: f64, l: f64) -> [(f64, f64); 4] {
    let w = r * l;
    let flow = FlowSplit::new(v, w);
    let mut out = [(0.0, 0.0); 4];
    for (slot, k) in out.iter_mut().zip(TERM_EXPONENTS) {
        let k = k as usize;
        *slot = (
            l * flow.unit_integral(k, v, w),
            l * l * flow.unit_integral(k + 1, v, w),
        );
    }
    out
}

/// Where the flow v + w xi reverses on -1 < xi < 1, and the powers of that point the
/// closed forms need.
struct FlowSplit {
    /// Whether the flow reverses inside the length.
    reverses: bool,
    /// sgn v without a reversal, sgn w with one (the sign on the side xi > xi0).
    sign: f64,
    /// xi0^m for m = 1..=11 where the flow reverses inside, else zeros.
    zero_powers: [f64; 12],
}

impl FlowSplit {
    fn new(v: f64, w: f64) -> Self {
        let mut zero_powers = [0.0; 12];
        let zero_at = -v / w;
        // w = 0 (with or without v) gives an infinite or NaN zero: no reversal inside.
        let reverses = zero_at > -1.0 && zero_at < 1.0;
        if reverses {
            let mut power = 1.0;
            for slot in zero_powers.iter_mut().skip(1) {
                power *= zero_at;
                *slot = power;
            }
        }
        let sign = if reverses {
            w.signum()
        } else {
            sign_or_plus(v)
        };
        Self {
            reverses,
            sign,
            zero_powers,
        }
    }

    /// I_j = integral over -1..1 of xi^j (v + w xi)|v + w xi| dxi, for j <= 10.
    ///
    /// With P(xi) = v^2 xi^(j+1)/(j+1) + 2 v w xi^(j+2)/(j+2) + w^2 xi^(j+3)/(j+3), an
    /// antiderivative of xi^j (v + w xi)^2, the integral is sign (P(1) - P(-1)) without
    /// a reversal and sign (P(1) + P(-1) - 2 P(xi0)) with one. P(1) - P(-1) keeps the
    /// terms of even power of xi in the integrand, P(1) + P(-1) those of odd power, and
    /// since w xi0 = -v, P(xi0) = 2 v^2 xi0^(j+1) / ((j+1)(j+2)(j+3)).
    fn unit_integral(&self, j: usize, v: f64, w: f64) -> f64 {
        // The integral over -1..1 of xi^m where that has the parity kept, else 0.
        let kept = usize::from(self.reverses);
        let moment = |m: usize| {
            if m % 2 == kept {
                2.0 / (m + 1) as f64
            } else {
                0.0
            }
        };
        let ends = v * v * moment(j) + 2.0 * v * w * moment(j + 1) + w * w * moment(j + 2);
        let n = j as f64;
        let at_zero = 2.0 * v * v * self.zero_powers[j + 1] / ((n + 1.0) * (n + 2.0) * (n + 3.0));
        self.sign * (ends - 2.0 * at_zero)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TANKER: CrossFlow = CrossFlow {
        coefficients: [0.207, 5.31, 3.218, -6.732],
    };
    const HULL: HullGeometry = HullGeometry {
        length_m: 2.0,
        draft_m: 1.0,
        water_density_kg_m3: 2.0,
    };

    #[test]
    fn mean_coefficient_is_0_565() {
        assert!((TANKER.mean_drag_coefficient() - 0.5646).abs() < 1e-4);
        // Midpoint rule over the length agrees with the closed form.
        let n = 20_000;
        let mean: f64 = (0..n)
            .map(|i| TANKER.local_drag_coefficient(-1.0 + (i as f64 + 0.5) * 2.0 / n as f64))
            .sum::<f64>()
            / n as f64;
        assert!((mean - TANKER.mean_drag_coefficient()).abs() < 1e-6);
    }

    #[test]
    fn pure_sway_is_mean_coefficient_times_length() {
        // v = 1, r = 0: Y = -(rho/2) T v|v| * integral C dx = -(1)(1)(2 * 0.5646).
        let f = TANKER.forces(
            Velocity {
                u_m_s: 0.0,
                v_m_s: 1.0,
                r_rad_s: 0.0,
            },
            HULL,
        );
        assert!((f.y_n + 2.0 * TANKER.mean_drag_coefficient()).abs() < 1e-12);
        // The moment comes from the odd terms: integral over -1..1 of (a7 x^8 + a9 x^10) dx.
        let n = -(2.0 * 5.31 / 9.0 + 2.0 * -6.732 / 11.0);
        assert!((f.n_n_m - n).abs() < 1e-12, "{} {}", f.n_n_m, n);
    }

    /// 7-point Gauss-Legendre on each side of the reversal, exact to degree 13: the
    /// integrals as they were computed before the closed form.
    fn gauss_basis_integrals(v: f64, r: f64, l: f64) -> [(f64, f64); 4] {
        const NODES: [f64; 7] = [
            -0.949_107_912_342_758_5,
            -0.741_531_185_599_394_4,
            -0.405_845_151_377_397_2,
            0.0,
            0.405_845_151_377_397_2,
            0.741_531_185_599_394_4,
            0.949_107_912_342_758_5,
        ];
        const WEIGHTS: [f64; 7] = [
            0.129_484_966_168_869_7,
            0.279_705_391_489_276_7,
            0.381_830_050_505_118_9,
            0.417_959_183_673_469_4,
            0.381_830_050_505_118_9,
            0.279_705_391_489_276_7,
            0.129_484_966_168_869_7,
        ];
        let mut out = [(0.0, 0.0); 4];
        let mut add_piece = |from: f64, to: f64| {
            let (half, mid) = (0.5 * (to - from), 0.5 * (to + from));
            for (node, weight) in NODES.iter().zip(WEIGHTS) {
                let x = mid + half * node;
                let f = v + r * x;
                for (slot, k) in out.iter_mut().zip(TERM_EXPONENTS) {
                    let term = weight * half * f * f.abs() * (x / l).powi(k);
                    slot.0 += term;
                    slot.1 += term * x;
                }
            }
        };
        let zero_at = -v / r;
        if zero_at > -l && zero_at < l {
            add_piece(-l, zero_at);
            add_piece(zero_at, l);
        } else {
            add_piece(-l, l);
        }
        out
    }

    #[test]
    fn closed_form_matches_split_gauss_quadrature() {
        let l = 145.0;
        // Drift, yaw, both, reversal near either end, at the middle, and none at all.
        let cases = [
            (1.0, 0.0),
            (0.0, 0.01),
            (-0.0, -0.02),
            (0.8, 0.004),
            (-0.6, 0.004),
            (0.5, -0.02),
            (0.579, 0.004),
            (-0.581, 0.004),
            (3.0, 1e-9),
            (0.0, 0.0),
            (-2.0, -0.03),
        ];
        for (v, r) in cases {
            let closed = basis_integrals(v, r, l);
            let gauss = gauss_basis_integrals(v, r, l);
            let scale = (v * v + (r * l).powi(2)) * l;
            for ((a, m), (ga, gm)) in closed.iter().zip(gauss) {
                assert!((a - ga).abs() <= 1e-13 * scale, "v {v} r {r}: {a} vs {ga}");
                assert!(
                    (m - gm).abs() <= 1e-13 * scale * l,
                    "v {v} r {r}: {m} vs {gm}"
                );
            }
        }
    }

    #[test]
    fn split_integral_matches_fine_midpoint_rule() {
        let velocity = Velocity {
            u_m_s: 0.0,
            v_m_s: 0.3,
            r_rad_s: 0.7,
        };
        let f = TANKER.forces(velocity, HULL);
        let n = 200_000;
        let (mut y, mut m) = (0.0, 0.0);
        for i in 0..n {
            let x = -1.0 + (i as f64 + 0.5) * 2.0 / n as f64;
            let flow = 0.3 + 0.7 * x;
            let dy = -TANKER.local_drag_coefficient(x) * flow * flow.abs() * 2.0 / n as f64;
            y += dy;
            m += dy * x;
        }
        assert!((f.y_n - y).abs() < 1e-8, "{} {}", f.y_n, y);
        assert!((f.n_n_m - m).abs() < 1e-8, "{} {}", f.n_n_m, m);
    }
}
