//! Steam turbine torque characteristic, Eqs. (58)-(59), and the shaft of Eq. (7).

use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turbine {
    pub rated_power_w: f64,
    pub rated_rate_rps: f64,
    /// I_EP of Eq. (7): engine, shaft and propeller.
    pub shaft_inertia_kg_m2: f64,
    pub a: f64,
    pub b: f64,
    pub a_f: f64,
    pub b_f: f64,
    pub a_b: f64,
    pub b_b: f64,
}

impl Turbine {
    /// Q_rated = P_rated / (2 pi n_rated).
    pub fn rated_torque_n_m(&self) -> f64 {
        self.rated_power_w / (2.0 * PI * self.rated_rate_rps)
    }

    /// Q* as a linear function alpha q* + beta of the steam fraction, on the ahead
    /// branch (58) or the astern branch (59), at relative rate n*.
    fn branch(&self, ahead: bool, rate_fraction: f64) -> (f64, f64) {
        let n = rate_fraction;
        let (a, b) = (self.a, self.b);
        if ahead {
            let first = self.a_f * (1.0 - n) / (1.0 - a);
            let second = self.b_f * n / (1.0 - b);
            (first + second, -first * a - second * b)
        } else {
            let first = self.a_b * (1.0 + n) / (1.0 - a);
            let second = -self.b_b * n / (1.0 - b);
            (first + second, first * a + second * b)
        }
    }

    /// Relative engine torque Q* at steam fraction q* = q_s/q_rated, Eqs. (58)-(59).
    pub fn torque_fraction(&self, steam_fraction: f64, shaft_rate_rps: f64) -> f64 {
        let (slope, offset) =
            self.branch(steam_fraction >= 0.0, shaft_rate_rps / self.rated_rate_rps);
        slope * steam_fraction + offset
    }

    /// Engine torque Q_E in N m.
    pub fn torque_n_m(&self, steam_fraction: f64, shaft_rate_rps: f64) -> f64 {
        self.torque_fraction(steam_fraction, shaft_rate_rps) * self.rated_torque_n_m()
    }

    /// The steam fraction that gives engine torque `torque_n_m` at `shaft_rate_rps`:
    /// Eq. (58) or (59) solved for q*. None if neither branch reaches it.
    pub fn steam_fraction_for(&self, torque_n_m: f64, shaft_rate_rps: f64) -> Option<f64> {
        let target = torque_n_m / self.rated_torque_n_m();
        let n = shaft_rate_rps / self.rated_rate_rps;
        [true, false].into_iter().find_map(|ahead| {
            let (slope, offset) = self.branch(ahead, n);
            let q = (target - offset) / slope;
            (q.is_finite() && (q >= 0.0) == ahead).then_some(q)
        })
    }

    /// Shaft acceleration n' of Eq. (7): 2 pi I_EP n' = Q_E - Q.
    pub fn shaft_acceleration_rps2(
        &self,
        engine_torque_n_m: f64,
        propeller_torque_n_m: f64,
    ) -> f64 {
        (engine_torque_n_m - propeller_torque_n_m) / (2.0 * PI * self.shaft_inertia_kg_m2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TANKER: Turbine = Turbine {
        rated_power_w: 20_608e3,
        rated_rate_rps: 95.0 / 60.0,
        shaft_inertia_kg_m2: 766.2e3,
        a: 0.075,
        b: 0.25,
        a_f: 2.5,
        b_f: 1.0,
        a_b: 1.0,
        b_b: 0.6,
    };

    #[test]
    fn ahead_and_astern_torque_worked_by_hand() {
        let n = 85.8 / 60.0;
        let ns = 85.8 / 95.0;
        let q_ahead = 2.5 * (0.79 - 0.075) / 0.925 * (1.0 - ns) + (0.79 - 0.25) / 0.75 * ns;
        assert!((TANKER.torque_fraction(0.79, n) - q_ahead).abs() < 1e-12);
        let q_astern = 1.0 * (-1.0 + 0.075) / 0.925 * (1.0 + ns) - 0.6 * (-1.0 + 0.25) / 0.75 * ns;
        assert!((TANKER.torque_fraction(-1.0, n) - q_astern).abs() < 1e-12);
        // Rated steam at rated rate gives rated torque.
        assert!((TANKER.torque_fraction(1.0, 95.0 / 60.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn steam_for_torque_inverts_both_branches() {
        for &(q, n) in &[(0.79, 1.43), (0.2, 0.5), (-0.6, 1.0), (-1.0, -0.4)] {
            let torque = TANKER.torque_n_m(q, n);
            let back = TANKER.steam_fraction_for(torque, n).unwrap_or(f64::NAN);
            assert!((back - q).abs() < 1e-9, "{q} {n} -> {back}");
        }
    }
}
