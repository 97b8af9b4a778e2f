//! Hull resistance to pure surge, Eq. (38), as a cubic in the bis speed u'' = u/sqrt(gL).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resistance {
    pub r_tu_bis: f64,
    pub r_tuabsu_bis: f64,
    pub r_tuuu_bis: f64,
}

impl Resistance {
    /// R_T of Eq. (38) in newtons; it enters X with a minus sign (Eq. (12)).
    /// Odd in u, so it also opposes motion astern.
    pub fn resistance_n(&self, u_m_s: f64, mass_kg: f64, length_m: f64, gravity_m_s2: f64) -> f64 {
        let u_bis = u_m_s / (gravity_m_s2 * length_m).sqrt();
        let r_bis = self.r_tu_bis * u_bis
            + self.r_tuabsu_bis * u_bis * u_bis.abs()
            + self.r_tuuu_bis * u_bis * u_bis * u_bis;
        mass_kg * gravity_m_s2 * r_bis
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tanker_ship_resistance_at_15_knots() {
        let ship = Resistance {
            r_tu_bis: 0.00109,
            r_tuabsu_bis: 0.02364,
            r_tuuu_bis: 0.03594,
        };
        let u_bis: f64 = 0.3;
        let expected = 10.0 * 9.81 * (0.00109 * 0.3 + 0.02364 * 0.09 + 0.03594 * 0.027);
        let u = u_bis * (9.81f64 * 4.0).sqrt();
        assert!((ship.resistance_n(u, 10.0, 4.0, 9.81) - expected).abs() < 1e-12);
        assert!((ship.resistance_n(-u, 10.0, 4.0, 9.81) + expected).abs() < 1e-12);
    }
}
