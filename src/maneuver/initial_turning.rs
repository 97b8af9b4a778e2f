//! Initial turning (MSC.137 5.3.1.2): the rudder put over at t = 0 and held until the
//! heading has changed by the given angle (the standard's 10 deg with 10 deg rudder).

use crate::model::motion::ShipState;
use crate::simulation::{SimulationError, Simulator};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialTurning {
    /// Positive to port, as the paper's rudder angle.
    pub rudder_angle_rad: f64,
    /// The heading change that ends the maneuver (positive).
    pub heading_change_rad: f64,
}

/// Caps a ship that never turns far enough.
pub const MAX_DURATION_S: f64 = 3000.0;

impl InitialTurning {
    /// The heading at the end: rudder to port turns to port, psi decreasing.
    pub fn final_heading_rad(&self) -> f64 {
        -self.rudder_angle_rad.signum() * self.heading_change_rad
    }
}

pub fn run(
    simulator: &mut Simulator<'_>,
    turning: &InitialTurning,
    duration_s: Option<f64>,
) -> Result<(), SimulationError> {
    if super::turning::put_helm_over(simulator, turning.rudder_angle_rad, duration_s)? {
        return Ok(());
    }
    let target = turning.final_heading_rad();
    let mut reached = |s: &ShipState| s.psi_rad - target;
    simulator.advance(MAX_DURATION_S, Some(&mut reached))?;
    Ok(())
}
