//! Propeller thrust, torque and side force in four quadrants, Eqs. (40)-(46).

use std::f64::consts::PI;

use super::Force3;

/// The composite approximation of Eqs. (43)-(44): a first-quadrant fit for small
/// advance angles and a two-parameter four-quadrant form elsewhere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropellerCurve {
    pub low_eps_limit_rad: f64,
    pub constant: f64,
    pub cos_eps: f64,
    pub sin_eps: f64,
    pub cos_abs_cos: f64,
    pub sin_abs_sin: f64,
    /// cos of the limit, so that the branch is chosen from cos eps without an angle.
    cos_low_eps_limit: f64,
}

impl PropellerCurve {
    /// The curve of Eqs. (43)-(44): the first-quadrant fit `constant + cos_eps cos eps +
    /// sin_eps sin eps` for 0 <= eps < `low_eps_limit_rad`, and `cos_abs_cos cos eps |cos
    /// eps| + sin_abs_sin sin eps |sin eps|` elsewhere.
    pub fn new(
        low_eps_limit_rad: f64,
        [constant, cos_eps, sin_eps]: [f64; 3],
        [cos_abs_cos, sin_abs_sin]: [f64; 2],
    ) -> Self {
        Self {
            low_eps_limit_rad,
            constant,
            cos_eps,
            sin_eps,
            cos_abs_cos,
            sin_abs_sin,
            cos_low_eps_limit: low_eps_limit_rad.cos(),
        }
    }

    /// The coefficient at advance angle eps in (-pi, pi].
    pub fn value(&self, eps_rad: f64) -> f64 {
        let (sin, cos) = eps_rad.sin_cos();
        self.form((0.0..self.low_eps_limit_rad).contains(&eps_rad), sin, cos)
    }

    /// The coefficient times u_p^2 + c_p^2, from the sides of the velocity triangle of
    /// Eq. (40) (inflow u_p, blade speed c_p) and its hypotenuse, without the angle or a
    /// division: sin eps = u_p / V and cos eps = c_p / V, so the four-quadrant form is
    /// a polynomial in u_p and c_p. 0 <= eps < limit (the first-quadrant fit) is
    /// u_p >= 0 and c_p > V cos limit, since cos decreases on [0, pi]. It agrees with
    /// [`PropellerCurve::value`] times V^2 except within rounding of the limit.
    pub fn times_speed_squared(&self, inflow: f64, blade_speed: f64, speed: f64) -> f64 {
        if inflow >= 0.0 && blade_speed > speed * self.cos_low_eps_limit {
            (self.constant * speed + self.cos_eps * blade_speed + self.sin_eps * inflow) * speed
        } else {
            self.cos_abs_cos * blade_speed * blade_speed.abs()
                + self.sin_abs_sin * inflow * inflow.abs()
        }
    }

    fn form(&self, first_quadrant_fit: bool, sin: f64, cos: f64) -> f64 {
        if first_quadrant_fit {
            self.constant + self.cos_eps * cos + self.sin_eps * sin
        } else {
            self.cos_abs_cos * cos * cos.abs() + self.sin_abs_sin * sin * sin.abs()
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propeller {
    /// Number of identical propellers, each on its own shaft. They share one inflow
    /// u_p = (1 - w) u, so one shaft rate and one thrust describe them all.
    pub count: u32,
    /// A symmetric pair (turning outward or inward): the side forces of Eq. (46)
    /// cancel, Y_P = N_P = 0 (Sect. 2.2.6).
    pub symmetric_pair: bool,
    pub diameter_m: f64,
    /// C_T*(eps), Eq. (41).
    pub thrust_coefficient: PropellerCurve,
    /// C_Q*(eps), Eq. (42).
    pub torque_coefficient: PropellerCurve,
    /// Y_PT and N_PT'' of Eq. (46) for T >= 0 and for T < 0.
    pub side_force_per_thrust_ahead: f64,
    pub yaw_moment_per_thrust_ahead_bis: f64,
    pub side_force_per_thrust_astern: f64,
    pub yaw_moment_per_thrust_astern_bis: f64,
}

/// What the propeller does at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PropellerState {
    /// u_p = (1 - w) u, Eq. (45).
    pub inflow_m_s: f64,
    /// c_p = 0.7 pi n D of Eq. (40), the blade speed at 0.7 R.
    pub blade_speed_m_s: f64,
    /// Thrust T of one propeller, Eq. (41).
    pub thrust_n: f64,
    /// Torque Q of one propeller, the load on its shaft in Eq. (7).
    pub torque_n_m: f64,
    /// X_P, Y_P, N_P of Eqs. (45)-(46), summed over the propellers.
    pub force: Force3,
}

impl PropellerState {
    /// eps of Eq. (40), in (-pi, pi].
    pub fn advance_angle_rad(&self) -> f64 {
        self.inflow_m_s.atan2(self.blade_speed_m_s)
    }
}

impl Propeller {
    /// Disk area A0 = pi D^2 / 4.
    pub fn disk_area_m2(&self) -> f64 {
        0.25 * PI * self.diameter_m * self.diameter_m
    }

    /// Thrust, torque and forces at surge speed u and shaft rate n, Eqs. (40)-(46).
    #[inline]
    pub fn evaluate(
        &self,
        u_m_s: f64,
        shaft_rate_rps: f64,
        wake_fraction: f64,
        thrust_deduction: f64,
        length_m: f64,
        water_density_kg_m3: f64,
    ) -> PropellerState {
        let inflow = (1.0 - wake_fraction) * u_m_s;
        let blade_speed = 0.7 * PI * shaft_rate_rps * self.diameter_m;
        let speed = (inflow * inflow + blade_speed * blade_speed).sqrt();
        let pressure_area = 0.5 * water_density_kg_m3 * self.disk_area_m2();
        let thrust = self
            .thrust_coefficient
            .times_speed_squared(inflow, blade_speed, speed)
            * pressure_area;
        let torque = self
            .torque_coefficient
            .times_speed_squared(inflow, blade_speed, speed)
            * pressure_area
            * self.diameter_m;
        let total_thrust = f64::from(self.count) * thrust;
        let (y_per_t, n_per_t_bis) = if self.symmetric_pair {
            (0.0, 0.0)
        } else if thrust >= 0.0 {
            (
                self.side_force_per_thrust_ahead,
                self.yaw_moment_per_thrust_ahead_bis,
            )
        } else {
            (
                self.side_force_per_thrust_astern,
                self.yaw_moment_per_thrust_astern_bis,
            )
        };
        PropellerState {
            inflow_m_s: inflow,
            blade_speed_m_s: blade_speed,
            thrust_n: thrust,
            torque_n_m: torque,
            force: Force3::new(
                (1.0 - thrust_deduction) * total_thrust,
                y_per_t * total_thrust,
                n_per_t_bis * length_m * total_thrust,
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tanker() -> Propeller {
        let limit = 21f64.to_radians();
        let ct = PropellerCurve::new(limit, [-0.833, 1.02, -0.332], [0.099, -0.671]);
        // The table prints 10 C_Q*.
        let cq = PropellerCurve::new(limit, [-0.1171, 0.1378, -0.0235], [0.0158, -0.0824]);
        Propeller {
            count: 1,
            symmetric_pair: false,
            diameter_m: 7.91,
            thrust_coefficient: ct,
            torque_coefficient: cq,
            side_force_per_thrust_ahead: -0.03,
            yaw_moment_per_thrust_ahead_bis: 0.015,
            side_force_per_thrust_astern: 0.41,
            yaw_moment_per_thrust_astern_bis: -0.105,
        }
    }

    #[test]
    fn curves_in_each_quadrant() {
        let p = tanker();
        let ct = |deg: f64| p.thrust_coefficient.value(deg.to_radians());
        // Bollard pull ahead, first-quadrant fit.
        assert!((ct(0.0) - 0.187).abs() < 1e-12);
        // The two forms meet near 21 deg.
        assert!((ct(20.999) - ct(21.0)).abs() < 1e-3);
        // Ship ahead, propeller astern (second quadrant): strongly negative.
        let e = 135f64.to_radians();
        let expected = 0.099 * e.cos() * e.cos().abs() - 0.671 * e.sin() * e.sin().abs();
        assert!((ct(135.0) - expected).abs() < 1e-12);
        // Bollard pull astern (eps = 180 deg) and ship astern, propeller ahead.
        assert!((ct(180.0) + 0.099).abs() < 1e-12);
        assert!((ct(-90.0) - 0.671).abs() < 1e-12);
        let cq = p.torque_coefficient.value(0.0);
        assert!((cq - (1.378 - 1.171) / 10.0).abs() < 1e-12);
    }

    #[test]
    fn the_form_from_the_velocity_triangle_matches_the_angle() {
        let p = tanker();
        for curve in [p.thrust_coefficient, p.torque_coefficient] {
            let limit = curve.low_eps_limit_rad;
            let angles = (-3600..=3600)
                .map(|i| (i as f64 * 0.05).to_radians())
                .filter(|eps| (eps - limit).abs() > 1e-12)
                .chain([1e-9, -1e-9, limit - 1e-9, limit + 1e-9]);
            for eps in angles {
                // A triangle of hypotenuse 7 m/s at angle eps.
                let speed = 7.0;
                let (inflow, blade) = (speed * eps.sin(), speed * eps.cos());
                let ours = curve.times_speed_squared(inflow, blade, inflow.hypot(blade));
                let expected = curve.value(eps) * speed * speed;
                assert!(
                    (ours - expected).abs() < 1e-13 * speed * speed,
                    "eps {eps}: {ours} vs {expected}"
                );
            }
        }
        // At rest every form gives 0.
        assert_eq!(p.thrust_coefficient.times_speed_squared(0.0, 0.0, 0.0), 0.0);
    }

    #[test]
    fn thrust_torque_and_side_force_worked_by_hand() {
        let p = tanker();
        let state = p.evaluate(5.0, 1.5, 0.37, 0.191, 290.0, 1025.0);
        let up: f64 = 0.63 * 5.0;
        let cp = 0.7 * PI * 1.5 * 7.91;
        let eps = up.atan2(cp);
        let q = 0.5 * 1025.0 * p.disk_area_m2() * (up * up + cp * cp);
        let ct = -0.833 + 1.02 * eps.cos() - 0.332 * eps.sin();
        assert!((state.thrust_n - ct * q).abs() < 1e-6);
        assert!((state.force.x_n - 0.809 * ct * q).abs() < 1e-6);
        assert!((state.force.y_n + 0.03 * ct * q).abs() < 1e-6);
        assert!((state.force.n_n_m - 0.015 * 290.0 * ct * q).abs() < 1e-4);
    }

    #[test]
    fn astern_thrust_uses_the_minus_side_force() {
        let p = tanker();
        let state = p.evaluate(5.0, -1.0, 0.37, 0.191, 290.0, 1025.0);
        assert!(state.thrust_n < 0.0);
        assert!((state.force.y_n - 0.41 * state.thrust_n).abs() < 1e-6);
        let rest = p.evaluate(0.0, 0.0, 0.37, 0.191, 290.0, 1025.0);
        assert_eq!(rest.thrust_n, 0.0);
        assert_eq!(rest.torque_n_m, 0.0);
    }

    #[test]
    fn a_symmetric_pair_doubles_the_surge_force_and_cancels_the_side_force() {
        let single = tanker();
        let pair = Propeller {
            count: 2,
            symmetric_pair: true,
            ..single
        };
        for n in [1.5, -1.0] {
            let one = single.evaluate(5.0, n, 0.37, 0.191, 290.0, 1025.0);
            let two = pair.evaluate(5.0, n, 0.37, 0.191, 290.0, 1025.0);
            // Each propeller of the pair works as the single one does.
            assert_eq!(two.thrust_n, one.thrust_n);
            assert_eq!(two.torque_n_m, one.torque_n_m);
            assert!((two.force.x_n - 2.0 * one.force.x_n).abs() < 1e-6);
            assert!(one.force.y_n.abs() > 1e3);
            assert_eq!((two.force.y_n, two.force.n_n_m), (0.0, 0.0));
        }
    }
}
