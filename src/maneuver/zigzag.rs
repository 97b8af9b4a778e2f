//! The zigzag delta_m/psi_s (Table 4): helm to starboard at t = 0 (or to port, for the
//! port-first zigzag of the standard trials), reversed each time the heading reaches
//! +-psi_s. Reversals are events located between steps.

use crate::simulation::{SimulationError, Simulator, Stop};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zigzag {
    pub rudder_angle_rad: f64,
    pub heading_switch_rad: f64,
    /// The first rudder to port; the paper's zigzags go to starboard first.
    pub port_first: bool,
}

impl Zigzag {
    /// The sign of the first heading change: +1 to starboard, -1 to port.
    pub fn first_side(&self) -> f64 {
        if self.port_first { -1.0 } else { 1.0 }
    }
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
    // Starboard helm (delta = -delta_m) makes psi grow toward +psi_s; port, the reverse.
    let mut direction = zigzag.first_side();
    simulator.order_helm(-direction * zigzag.rudder_angle_rad);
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
