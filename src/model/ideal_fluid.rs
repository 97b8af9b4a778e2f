//! Ideal-fluid (added mass) forces, Eqs. (18)-(20).

use super::{Acceleration, Force3, Velocity};

/// Dimensional added-mass derivatives (the bis values of Table 3 times m, m L, ...).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealFluid {
    pub x_ud_kg: f64,
    pub x_vr_kg: f64,
    pub x_rr_kg_m: f64,
    pub x_vv_kg_per_m: f64,
    pub y_vd_kg: f64,
    pub y_rd_kg_m: f64,
    pub n_vd_kg_m: f64,
    pub n_rd_kg_m2: f64,
}

impl IdealFluid {
    /// The velocity terms of Eqs. (18)-(20): X_vr v r + X_rr r^2 + X_vv v^2, X_ud u r,
    /// N_vd u r + (Y_vd - X_ud) u v (the last one is the Munk moment).
    pub fn velocity_forces(&self, velocity: Velocity) -> Force3 {
        let Velocity {
            u_m_s: u,
            v_m_s: v,
            r_rad_s: r,
        } = velocity;
        Force3::new(
            self.x_vr_kg * v * r + self.x_rr_kg_m * r * r + self.x_vv_kg_per_m * v * v,
            self.x_ud_kg * u * r,
            self.n_vd_kg_m * u * r + (self.y_vd_kg - self.x_ud_kg) * u * v,
        )
    }

    /// The acceleration terms of Eqs. (18)-(20): X_ud u', Y_vd v' + Y_rd r', N_rd r' + N_vd v'.
    pub fn acceleration_forces(&self, acceleration: Acceleration) -> Force3 {
        let Acceleration {
            u_m_s2: ud,
            v_m_s2: vd,
            r_rad_s2: rd,
        } = acceleration;
        Force3::new(
            self.x_ud_kg * ud,
            self.y_vd_kg * vd + self.y_rd_kg_m * rd,
            self.n_rd_kg_m2 * rd + self.n_vd_kg_m * vd,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tanker's bis values of Table 3 at m = 2 kg and L = 10 m.
    fn tanker_like() -> IdealFluid {
        IdealFluid {
            x_ud_kg: -0.0737 * 2.0,
            x_vr_kg: 0.6482 * 2.0,
            x_rr_kg_m: 0.0423 * 2.0 * 10.0,
            x_vv_kg_per_m: -0.0261 * 2.0 / 10.0,
            y_vd_kg: -0.781 * 2.0,
            y_rd_kg_m: -0.0488 * 2.0 * 10.0,
            n_vd_kg_m: -0.0357 * 2.0 * 10.0,
            n_rd_kg_m2: -0.0394 * 2.0 * 100.0,
        }
    }

    #[test]
    fn velocity_terms_worked_by_hand() {
        let f = tanker_like();
        let force = f.velocity_forces(Velocity {
            u_m_s: 3.0,
            v_m_s: -0.5,
            r_rad_s: 0.01,
        });
        // X = 1.2964*(-0.5)(0.01) + 0.846*(1e-4) + (-0.00522)(0.25)
        let x = 1.2964 * -0.005 + 0.846e-4 + -0.00522 * 0.25;
        assert!((force.x_n - x).abs() < 1e-12);
        assert!((force.y_n - (-0.1474 * 3.0 * 0.01)).abs() < 1e-12);
        // Munk: (Y_vd - X_ud) u v = (-1.562 + 0.1474) * 3 * (-0.5)
        let n = -0.714 * 3.0 * 0.01 + (-1.562 + 0.1474) * 3.0 * -0.5;
        assert!((force.n_n_m - n).abs() < 1e-12);
    }
}
