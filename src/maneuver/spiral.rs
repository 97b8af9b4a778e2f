//! The direct (Dieudonné) spiral: the rudder to starboard at the largest angle, then in
//! steps through midships to the same angle to port (the first pass) and back again
//! (the second pass). Each step is held until steady ([`super::steady`]) and starts
//! from the state the last one left, which is what shows a hysteresis loop.
//!
//! The schedule: 5 deg steps from the largest angle down to 5 deg, then 1 deg steps
//! through zero, e.g. for 25 deg: -25, -20, -15, -10, -5, -4, ..., 4, 5, 10, ..., 25.

use super::steady::{HeldStep, Steadiness};
use crate::simulation::{SimulationError, Simulator};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spiral {
    /// The largest rudder angle, reached on both sides (positive).
    pub max_rudder_angle_rad: f64,
}

/// Steps of this size (deg) within [`FINE_RANGE_DEG`] of midships.
pub const FINE_STEP_DEG: f64 = 1.0;
pub const FINE_RANGE_DEG: f64 = 5.0;
/// Steps of this size (deg) beyond it.
pub const COARSE_STEP_DEG: f64 = 5.0;

impl Spiral {
    /// The rudder angles of the first pass in degrees, starboard (negative) to port.
    pub fn first_pass_deg(&self) -> Vec<f64> {
        // Rounded so that 12 deg through radians stays 12 deg.
        let max = (self.max_rudder_angle_rad.abs().to_degrees() * 1e9).round() / 1e9;
        let mut magnitudes = vec![max];
        let mut coarse = (max / COARSE_STEP_DEG).ceil() * COARSE_STEP_DEG - COARSE_STEP_DEG;
        while coarse > FINE_RANGE_DEG + 1e-9 {
            magnitudes.push(coarse);
            coarse -= COARSE_STEP_DEG;
        }
        let mut fine = FINE_RANGE_DEG.min(max);
        if fine < max - 1e-9 {
            magnitudes.push(fine);
        }
        fine = (fine / FINE_STEP_DEG).ceil() * FINE_STEP_DEG - FINE_STEP_DEG;
        while fine > 1e-9 {
            magnitudes.push(fine);
            fine -= FINE_STEP_DEG;
        }
        let mut angles: Vec<f64> = magnitudes.iter().map(|m| -m).collect();
        angles.push(0.0);
        angles.extend(magnitudes.iter().rev());
        angles
    }

    /// The second pass, port back to starboard; it starts where the first ended.
    pub fn second_pass_deg(&self) -> Vec<f64> {
        let mut angles = self.first_pass_deg();
        angles.reverse();
        angles
    }
}

/// Runs both passes; the steps in order, the first pass's last step shared as the
/// second pass's first.
pub fn run(
    simulator: &mut Simulator<'_>,
    spiral: &Spiral,
    steadiness: &Steadiness,
) -> Result<Vec<HeldStep>, SimulationError> {
    let angles = spiral
        .first_pass_deg()
        .into_iter()
        .chain(spiral.second_pass_deg().into_iter().skip(1));
    angles
        .map(|deg| steadiness.hold(simulator, deg.to_radians()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_schedule_is_coarse_outside_and_fine_near_zero() {
        let spiral = Spiral {
            max_rudder_angle_rad: 25f64.to_radians(),
        };
        let first = spiral.first_pass_deg();
        assert_eq!(
            first,
            [
                -25.0, -20.0, -15.0, -10.0, -5.0, -4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0,
                5.0, 10.0, 15.0, 20.0, 25.0
            ]
        );
        let odd = Spiral {
            max_rudder_angle_rad: 12f64.to_radians(),
        };
        assert_eq!(odd.first_pass_deg()[..4], [-12.0, -10.0, -5.0, -4.0]);
        let small = Spiral {
            max_rudder_angle_rad: 2.5f64.to_radians(),
        };
        assert_eq!(
            small.first_pass_deg(),
            [-2.5, -2.0, -1.0, 0.0, 1.0, 2.0, 2.5]
        );
    }
}
