//! Zigzag characteristics, Table 4 (defined in docs/model.md).

use super::{Characteristic, PAST_ROOT_S, Value};
use crate::maneuver::zigzag::Zigzag;
use crate::simulation::history::{Component, History};
use crate::units::rad_to_deg;

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ZigzagCharacteristics {
    /// t = 0 to the first execute (psi = +psi_s).
    pub t_a_s: Option<f64>,
    /// First execute to first check (r = 0).
    pub t_b1_s: Option<f64>,
    /// First check to the next zero crossing of psi.
    pub t_c_s: Option<f64>,
    /// T_a + T_b1 + T_c.
    pub t_r_s: Option<f64>,
    /// Second execute to second check.
    pub t_b2_s: Option<f64>,
    /// First check to third check.
    pub period_s: Option<f64>,
    pub overshoot1_rad: Option<f64>,
    pub overshoot2_rad: Option<f64>,
    /// Largest |y0| up to the second check.
    pub y0_max_m: Option<f64>,
    /// Largest |r| up to the first check, and from the first to the second check.
    pub r_max1_rad_s: Option<f64>,
    pub r_max2_rad_s: Option<f64>,
}

impl ZigzagCharacteristics {
    pub fn of(history: &History, zigzag: &Zigzag) -> Self {
        let psi_s = zigzag.heading_switch_rad;
        // The first execute's heading: +psi_s starboard first, -psi_s port first.
        let first = zigzag.first_side() * psi_s;
        let check_after = |execute: f64| history.crossing(Component::R, 0.0, execute + PAST_ROOT_S);
        let overshoot = |check: f64| {
            history
                .value_at(Component::Psi, check)
                .map(|psi| psi.abs() - psi_s)
        };
        let execute1 = history.crossing(Component::Psi, first, 0.0);
        let check1 = execute1.and_then(check_after);
        let zero = check1.and_then(|c| history.crossing(Component::Psi, 0.0, c + PAST_ROOT_S));
        let execute2 = check1.and_then(|c| history.crossing(Component::Psi, -first, c));
        let check2 = execute2.and_then(check_after);
        let execute3 = check2.and_then(|c| history.crossing(Component::Psi, first, c));
        let check3 = execute3.and_then(check_after);
        let difference = |a: Option<f64>, b: Option<f64>| Some(b? - a?);
        Self {
            t_a_s: execute1,
            t_b1_s: difference(execute1, check1),
            t_c_s: difference(check1, zero),
            t_r_s: zero,
            t_b2_s: difference(execute2, check2),
            period_s: difference(check1, check3),
            overshoot1_rad: check1.and_then(overshoot),
            overshoot2_rad: check2.and_then(overshoot),
            y0_max_m: check2.and_then(|c| history.max_abs(Component::Y0, 0.0, c)),
            r_max1_rad_s: check1.and_then(|c| history.max_abs(Component::R, 0.0, c)),
            r_max2_rad_s: check1
                .zip(check2)
                .and_then(|(a, b)| history.max_abs(Component::R, a, b)),
        }
    }

    /// Table 4's columns, in seconds, degrees, metres and deg/s.
    pub fn values(&self) -> Vec<Value> {
        use Characteristic as C;
        vec![
            (C::TimeToFirstExecute, self.t_a_s),
            (C::FirstExecuteToCheck, self.t_b1_s),
            (C::CheckToZeroHeading, self.t_c_s),
            (C::ReachTime, self.t_r_s),
            (C::SecondExecuteToCheck, self.t_b2_s),
            (C::ZigzagPeriod, self.period_s),
            (C::FirstOvershoot, self.overshoot1_rad.map(rad_to_deg)),
            (C::SecondOvershoot, self.overshoot2_rad.map(rad_to_deg)),
            (C::LargestLateralDeviation, self.y0_max_m),
            (
                C::LargestYawRateToFirstCheck,
                self.r_max1_rad_s.map(rad_to_deg),
            ),
            (
                C::LargestYawRateToSecondCheck,
                self.r_max2_rad_s.map(rad_to_deg),
            ),
        ]
    }
}
