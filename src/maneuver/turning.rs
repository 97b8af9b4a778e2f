//! The turning circle (Table 5): helm ordered at t = 0 and held until the turn is steady.

use crate::simulation::history::{Component, Sample};
use crate::simulation::{SimulationError, Simulator};
use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turning {
    pub rudder_angle_rad: f64,
}

/// Upper bound of a run without a fixed duration.
pub const MAX_DURATION_S: f64 = 20_000.0;
/// Relative change per [`STEADY_HORIZON_S`] below which speed and yaw rate count as steady.
const STEADY_TOLERANCE: f64 = 1e-6;
const STEADY_HORIZON_S: f64 = 100.0;

/// Steady: u and r change by less than a part in a million per 100 s.
pub fn is_steady(sample: &Sample) -> bool {
    let s = &sample.state;
    let relative =
        |rate: f64, value: f64| rate.abs() * STEADY_HORIZON_S <= STEADY_TOLERANCE * value.abs();
    let speed = s.speed_m_s();
    relative(sample.value_rate(Component::U), speed)
        && relative(sample.value_rate(Component::V), speed)
        && relative(sample.value_rate(Component::R), s.r_rad_s)
}

pub fn run(
    simulator: &mut Simulator<'_>,
    turning: &Turning,
    duration_s: Option<f64>,
) -> Result<(), SimulationError> {
    simulator.order_helm(turning.rudder_angle_rad);
    if let Some(duration) = duration_s {
        simulator.advance(duration, None)?;
        return Ok(());
    }
    // Past a full circle (Table 5's max transfer), then on to the steady turn.
    let mut steady = |sample: &Sample| sample.state.psi_rad.abs() >= 2.0 * PI && is_steady(sample);
    simulator.advance_until(MAX_DURATION_S, &mut steady)?;
    Ok(())
}
