//! The turning circle (Table 5): helm ordered at t = 0 and held until the turn is steady.

use super::{ManeuverError, Stopped};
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

/// The opening of the turning maneuvers: the helm put over at t = 0 and, for a run of
/// fixed duration, held to its end. Returns whether the run is over.
pub fn put_helm_over(
    simulator: &mut Simulator<'_>,
    rudder_angle_rad: f64,
    duration_s: Option<f64>,
) -> Result<bool, SimulationError> {
    simulator.order_helm(rudder_angle_rad);
    match duration_s {
        Some(duration) => simulator.advance(duration, None).map(|_| true),
        None => Ok(false),
    }
}

/// Helm over and held past a full circle (Table 5's max transfer), then on to the
/// steady turn. A ship that loses its headway on the way ends the run with
/// [`Stopped::NoWay`], at the step where u reaches 0: a turning circle is
/// measured on a ship under way.
pub fn run(
    simulator: &mut Simulator<'_>,
    turning: &Turning,
    duration_s: Option<f64>,
) -> Result<(), ManeuverError> {
    if put_helm_over(simulator, turning.rudder_angle_rad, duration_s)? {
        return Ok(());
    }
    let mut stopped = false;
    let mut done = |sample: &Sample| {
        stopped = sample.state.u_m_s <= 0.0;
        stopped || (sample.state.psi_rad.abs() >= 2.0 * PI && is_steady(sample))
    };
    simulator.advance_until(MAX_DURATION_S, &mut done)?;
    if stopped {
        return Err(Stopped::NoWay {
            time_s: simulator.time_s(),
            maneuver: "turning circle",
            propeller: if simulator.state().shaft_rate_rps >= 0.0 {
                "ahead"
            } else {
                "astern"
            },
        }
        .into());
    }
    Ok(())
}
