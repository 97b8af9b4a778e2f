//! Hull lifting forces, Eqs. (29)-(31): the hull as a low-aspect-ratio wing whose
//! effective angle of attack combines drift and yaw (Eq. (28)).

use super::{Force3, HullGeometry, Velocity};
use crate::units::sign_or_plus;

/// The parameters of Eqs. (29)-(31), all dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullLifting {
    pub c: f64,
    pub c_prime: f64,
    pub d: f64,
    pub d_prime: f64,
    pub e: f64,
    pub e_prime: f64,
    pub k: f64,
}

impl HullLifting {
    /// X_HL, Y_HL, N_HL of Eqs. (29)-(31); all vanish when u^2 + w^2 = 0.
    pub fn forces(&self, velocity: Velocity, hull: HullGeometry) -> Force3 {
        let Velocity {
            u_m_s: u,
            v_m_s: v,
            r_rad_s: r,
        } = velocity;
        let s = sign_or_plus(u);
        let yaw_term = self.k * r * hull.half_length_m() * s;
        let w = yaw_term - v;
        let q = u * u + w * w;
        if q <= 0.0 {
            return Force3::ZERO;
        }
        let root_q = q.sqrt();
        let lift = (self.c_prime * yaw_term - self.c * v) / root_q;
        let drag_factor = self.d_prime * yaw_term - self.d * v;
        let moment_lift = (self.e_prime * yaw_term - self.e * v) / root_q;
        let brace = 1.0 + drag_factor * w / q;
        let factor = hull.dynamic_area_factor();
        Force3::new(
            factor * u * lift * (w - u * u * drag_factor / q),
            factor * u * u * lift * brace,
            -factor * hull.length_m * u * u.abs() * moment_lift * brace,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TANKER: HullLifting = HullLifting {
        c: 0.24,
        c_prime: 0.5,
        d: 1.0,
        d_prime: 1.0,
        e: 0.064,
        e_prime: 0.1,
        k: 0.4,
    };
    const HULL: HullGeometry = HullGeometry {
        length_m: 2.0,
        draft_m: 1.0,
        water_density_kg_m3: 2.0,
    };

    #[test]
    fn pure_drift_worked_by_hand() {
        // beta = 30 deg at U = 1: u = cos, v = -sin, so w = sin, q = 1.
        let (sin_b, cos_b) = 30f64.to_radians().sin_cos();
        let f = TANKER.forces(
            Velocity {
                u_m_s: cos_b,
                v_m_s: -sin_b,
                r_rad_s: 0.0,
            },
            HULL,
        );
        // (rho/2) L T = 2; A = c sin b; D = d sin b.
        let a = 0.24 * sin_b;
        let dd = sin_b;
        let y = 2.0 * cos_b * cos_b * a * (1.0 + dd * sin_b);
        let x = 2.0 * cos_b * a * (sin_b - cos_b * cos_b * dd);
        let n = -2.0 * 2.0 * cos_b * cos_b * (0.064 * sin_b) * (1.0 + dd * sin_b);
        assert!((f.y_n - y).abs() < 1e-12, "{} {}", f.y_n, y);
        assert!((f.x_n - x).abs() < 1e-12);
        assert!((f.n_n_m - n).abs() < 1e-12);
    }

    #[test]
    fn vanishes_at_rest_and_without_forward_speed() {
        let zero = TANKER.forces(Velocity::default(), HULL);
        assert_eq!(zero, Force3::ZERO);
        let sway_only = TANKER.forces(
            Velocity {
                u_m_s: 0.0,
                v_m_s: 1.0,
                r_rad_s: 0.1,
            },
            HULL,
        );
        assert_eq!(sway_only.y_n, 0.0);
        assert_eq!(sway_only.n_n_m, 0.0);
    }
}
