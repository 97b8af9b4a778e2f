//! Pull-out characteristics: the steady yaw rate of each turn and the residual rate it
//! settles to with the rudder amidships (0 for a course-stable ship).

use super::{Characteristic, Value};
use crate::maneuver::steady::HeldStep;
use crate::simulation::history::{Component, History};
use crate::units::rad_to_deg;

/// One side's turn and what is left of it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PulloutSide {
    pub steady_yaw_rate_rad_s: f64,
    pub residual_yaw_rate_rad_s: f64,
    /// The same in r' = r L / U, U the speed at each instant.
    pub steady_yaw_rate_nondim: f64,
    pub residual_yaw_rate_nondim: f64,
    /// Whether both the turn and the pull-out settled within the cap.
    pub steady: bool,
}

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PulloutResult {
    pub starboard: Option<PulloutSide>,
    pub port: Option<PulloutSide>,
}

impl PulloutResult {
    /// From the four held steps: starboard turn, midships, port turn, midships.
    pub fn of(history: &History, steps: &[HeldStep], length_m: f64) -> Self {
        let side = |turn: Option<&HeldStep>, release: Option<&HeldStep>| {
            let (turn, release) = (turn?, release?);
            let rate = |t: f64| history.value_at(Component::R, t);
            let speed = |t: f64| {
                let u = history.value_at(Component::U, t)?;
                let v = history.value_at(Component::V, t)?;
                Some(u.hypot(v))
            };
            let nondim = |t: f64| Some(rate(t)? * length_m / speed(t)?.max(1e-9));
            Some(PulloutSide {
                steady_yaw_rate_rad_s: rate(turn.end_time_s)?,
                residual_yaw_rate_rad_s: rate(release.end_time_s)?,
                steady_yaw_rate_nondim: nondim(turn.end_time_s)?,
                residual_yaw_rate_nondim: nondim(release.end_time_s)?,
                steady: turn.steady && release.steady,
            })
        };
        Self {
            starboard: side(steps.first(), steps.get(1)),
            port: side(steps.get(2), steps.get(3)),
        }
    }

    pub fn values(&self) -> Vec<Value> {
        use Characteristic as C;
        let steady = |s: Option<PulloutSide>| s.map(|s| rad_to_deg(s.steady_yaw_rate_rad_s));
        let residual = |s: Option<PulloutSide>| s.map(|s| rad_to_deg(s.residual_yaw_rate_rad_s));
        vec![
            (C::PulloutStarboardSteadyYawRate, steady(self.starboard)),
            (C::PulloutStarboardResidualYawRate, residual(self.starboard)),
            (C::PulloutPortSteadyYawRate, steady(self.port)),
            (C::PulloutPortResidualYawRate, residual(self.port)),
        ]
    }
}
