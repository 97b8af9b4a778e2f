//! The zigzag delta_m/psi_s (Table 4): helm to starboard at t = 0, reversed each time
//! the heading reaches +-psi_s. Reversals are events located between steps.

use crate::simulation::{SimulationError, Simulator, Stop};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zigzag {
    pub rudder_angle_rad: f64,
    pub heading_switch_rad: f64,
}

/// Without a fixed duration the run ends at the fourth execute, after the third check
/// that Table 4's period T needs; this caps a ship that never reaches psi_s.
pub const MAX_DURATION_S: f64 = 5000.0;
const EXECUTES_FOR_TABLE_4: usize = 4;

pub fn run(
    simulator: &mut Simulator<'_>,
    zigzag: &Zigzag,
    duration_s: Option<f64>,
) -> Result<(), SimulationError> {
    let end = duration_s.unwrap_or(MAX_DURATION_S);
    // Starboard helm first: delta = -delta_m, so psi grows toward +psi_s.
    simulator.order_helm(-zigzag.rudder_angle_rad);
    let mut direction = 1.0;
    let mut executes = 0;
    loop {
        let target = direction * zigzag.heading_switch_rad;
        let mut event = |s: &crate::model::motion::ShipState| s.psi_rad - target;
        match simulator.advance(end, Some(&mut event))? {
            Stop::EndTime | Stop::Condition => return Ok(()),
            Stop::Event => {
                simulator.order_helm(direction * zigzag.rudder_angle_rad);
                direction = -direction;
                executes += 1;
                if duration_s.is_none() && executes >= EXECUTES_FOR_TABLE_4 {
                    return Ok(());
                }
            }
        }
    }
}
