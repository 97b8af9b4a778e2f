//! The pull-out: a steady turn with the rudder to starboard, rudder to midships until
//! the yaw rate is steady again, then the same to port. A course-stable ship's yaw rate
//! decays to zero from either side; an unstable one keeps a residual rate, whose two
//! values span the height of the spiral's loop at midships.

use super::steady::{HeldStep, Steadiness};
use crate::simulation::{SimulationError, Simulator};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pullout {
    /// The turn's rudder angle (positive; applied to starboard, then to port).
    pub rudder_angle_rad: f64,
}

impl Pullout {
    /// The four held orders: starboard turn, midships, port turn, midships.
    pub fn orders_rad(&self) -> [f64; 4] {
        let delta = self.rudder_angle_rad.abs();
        [-delta, 0.0, delta, 0.0]
    }
}

pub fn run(
    simulator: &mut Simulator<'_>,
    pullout: &Pullout,
    steadiness: &Steadiness,
) -> Result<Vec<HeldStep>, SimulationError> {
    pullout
        .orders_rad()
        .into_iter()
        .map(|helm| steadiness.hold(simulator, helm))
        .collect()
}
