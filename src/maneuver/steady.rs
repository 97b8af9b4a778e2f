//! When a held rudder has brought the ship to a steady state, for the spiral's steps and
//! the pull-out's phases. Rates are measured in the ship's own time unit T = L / U0 (U0
//! the approach speed): a step is steady when, after at least [`MIN_HOLD_SHIP_TIMES`] T
//! with the order standing, the yaw rate changes by less than [`STEADY_TOLERANCE`] of
//! U0 / L per T (|dr/dt| T^2 <= 1e-5) and u and v by less than 1e-5 U0 per T. A step
//! that has not settled after [`CAP_SHIP_TIMES`] T ends there and is marked unsteady.

use crate::simulation::history::{Component, Sample};
use crate::simulation::{SimulationError, Simulator};

/// The nondimensional rate below which a step counts as steady.
pub const STEADY_TOLERANCE: f64 = 1e-5;
/// The shortest hold, in T = L / U0: the gear's sweep and the first transient.
pub const MIN_HOLD_SHIP_TIMES: f64 = 5.0;
/// The longest hold, in T = L / U0 (about 2 h for the tanker at 15 kn).
pub const CAP_SHIP_TIMES: f64 = 200.0;

/// One held order of a spiral, pull-out or reverse spiral: what was ordered (a rudder
/// angle in rad, or for the reverse spiral the commanded r'), when, and whether the
/// state had settled when it ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldStep {
    pub order: f64,
    pub start_time_s: f64,
    pub end_time_s: f64,
    pub steady: bool,
}

/// The ship's time unit and the steadiness test on one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steadiness {
    pub ship_time_s: f64,
    pub speed_m_s: f64,
}

impl Steadiness {
    pub fn new(length_m: f64, approach_speed_m_s: f64) -> Self {
        let speed_m_s = approach_speed_m_s.abs().max(1e-3);
        Self {
            ship_time_s: length_m / speed_m_s,
            speed_m_s,
        }
    }

    pub fn is_steady(&self, sample: &Sample) -> bool {
        let t = self.ship_time_s;
        let yaw = sample.value_rate(Component::R).abs() * t * t;
        let surge = sample.value_rate(Component::U).abs() * t / self.speed_m_s;
        let sway = sample.value_rate(Component::V).abs() * t / self.speed_m_s;
        yaw <= STEADY_TOLERANCE && surge <= STEADY_TOLERANCE && sway <= STEADY_TOLERANCE
    }

    /// Orders `helm_rad` and holds it until steady or capped.
    pub fn hold(
        &self,
        simulator: &mut Simulator<'_>,
        helm_rad: f64,
    ) -> Result<HeldStep, SimulationError> {
        let start = simulator.time_s();
        simulator.order_helm(helm_rad);
        let earliest = start + MIN_HOLD_SHIP_TIMES * self.ship_time_s;
        let cap = start + CAP_SHIP_TIMES * self.ship_time_s;
        let mut done = |s: &Sample| s.time_s >= earliest && self.is_steady(s);
        let stop = simulator.advance_until(cap, &mut done)?;
        Ok(HeldStep {
            order: helm_rad,
            start_time_s: start,
            end_time_s: simulator.time_s(),
            steady: stop == crate::simulation::Stop::Condition,
        })
    }
}
