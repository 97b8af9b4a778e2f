//! Hull cross-flow forces, Eqs. (32)-(35): quadratic drag of the local transverse flow
//! v + r x along the hull, with the drag coefficient C(x) of Eq. (35).
//!
//! The integrals are evaluated exactly: the interval is split where v + r x = 0 and
//! each piece, a polynomial of degree <= 12, is integrated by 7-point Gauss-Legendre.

use super::{Force3, HullGeometry, Velocity};
use crate::ship::file::CrossFlowFile;

/// Exponents of the terms of C(x) = a0 + a7 (x/l)^7 + a8 (x/l)^8 + a9 (x/l)^9.
pub const TERM_EXPONENTS: [i32; 4] = [0, 7, 8, 9];

/// 7-point Gauss-Legendre nodes and weights on [-1, 1], exact to degree 13.
const GAUSS_NODES: [f64; 7] = [
    -0.949_107_912_342_758_5,
    -0.741_531_185_599_394_4,
    -0.405_845_151_377_397_2,
    0.0,
    0.405_845_151_377_397_2,
    0.741_531_185_599_394_4,
    0.949_107_912_342_758_5,
];
const GAUSS_WEIGHTS: [f64; 7] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
    0.381_830_050_505_118_9,
    0.279_705_391_489_276_7,
    0.129_484_966_168_869_7,
];

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossFlow {
    /// a0, a7, a8, a9 in the order of [`TERM_EXPONENTS`].
    pub coefficients: [f64; 4],
}

impl From<&CrossFlowFile> for CrossFlow {
    fn from(file: &CrossFlowFile) -> Self {
        Self {
            coefficients: [file.a0, file.a7, file.a8, file.a9],
        }
    }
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
/// (x/l)^k f|f| x, where f = v + r x.
fn basis_integrals(v: f64, r: f64, l: f64) -> [(f64, f64); 4] {
    let mut out = [(0.0, 0.0); 4];
    let mut add_piece = |from: f64, to: f64| {
        let half = 0.5 * (to - from);
        if half <= 0.0 {
            return;
        }
        let mid = 0.5 * (to + from);
        for (node, weight) in GAUSS_NODES.iter().zip(GAUSS_WEIGHTS) {
            let x = mid + half * node;
            let f = v + r * x;
            let base = weight * half * f * f.abs();
            let xi = x / l;
            for (slot, k) in out.iter_mut().zip(TERM_EXPONENTS) {
                let term = base * xi.powi(k);
                slot.0 += term;
                slot.1 += term * x;
            }
        }
    };
    // Split where the local cross flow reverses, so that each piece is a polynomial.
    let zero_at = if r != 0.0 { -v / r } else { f64::INFINITY };
    if zero_at > -l && zero_at < l {
        add_piece(-l, zero_at);
        add_piece(zero_at, l);
    } else {
        add_piece(-l, l);
    }
    out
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
