//! The crashback (Sect. 3.2): steam ramped from the approach value to full astern in
//! 27 s, the rudder amidships or put over at t = 0, until the ship stops (u = 0).

use super::ManeuverError;
use crate::condition::{Condition, EngineControl};
use crate::simulation::{Simulator, Stop};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crashback {
    pub rudder_angle_rad: f64,
}

/// Full astern steam, q* = -1.
pub const ASTERN_STEAM_FRACTION: f64 = -1.0;
/// The paper's shortest admissible time to divert the steam to the astern turbine.
pub const STEAM_RAMP_S: f64 = 27.0;
pub const MAX_DURATION_S: f64 = 5000.0;

pub fn run(
    simulator: &mut Simulator<'_>,
    condition: Condition,
    crashback: &Crashback,
    duration_s: Option<f64>,
) -> Result<(), ManeuverError> {
    if condition.engine_control() != EngineControl::ConstantSteam {
        return Err(ManeuverError::Invalid(format!(
            "a crashback reverses the turbine's steam, so it needs a steam-controlled condition: use csrs, not {}",
            condition.name().to_lowercase()
        )));
    }
    simulator.order_steam(ASTERN_STEAM_FRACTION, STEAM_RAMP_S);
    if crashback.rudder_angle_rad != 0.0 {
        simulator.order_helm(crashback.rudder_angle_rad);
    }
    match duration_s {
        Some(duration) => {
            simulator.advance(duration, None)?;
        }
        None => {
            let mut stopped = |s: &crate::model::motion::ShipState| s.u_m_s;
            if simulator.advance(MAX_DURATION_S, Some(&mut stopped))? == Stop::EndTime {
                return Err(ManeuverError::Invalid(format!(
                    "the ship did not stop within {MAX_DURATION_S} s of the crashback"
                )));
            }
        }
    }
    Ok(())
}
