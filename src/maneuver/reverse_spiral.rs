//! The reverse (Bech) spiral: a yaw-rate controller steers the rudder to hold each
//! commanded nondimensional yaw rate r' = r L / U (U the present speed, as in the
//! direct spiral), and the mean rudder angle it needs
//! is recorded. Because the controller holds the rate, the points inside an unstable
//! ship's loop (the branch a direct spiral jumps over) are traced too.
//!
//! The controller is proportional-integral on the error e = r' - r'_c, updated every
//! [`CONTROL_INTERVAL_SHIP_TIMES`] T (T = L / U0): delta = K_p e + K_i int e dt / T,
//! positive e (too much starboard yaw) giving port rudder. Each point is held
//! [`SETTLE_SHIP_TIMES`] T to settle, then [`AVERAGE_SHIP_TIMES`] T over which the
//! rudder angle is averaged. The commanded rates run from -r'_max to +r'_max in
//! [`POINTS`] equal steps, each starting from the state the last one left.

use super::steady::{HeldStep, Steadiness};
use crate::model::motion::ShipState;
use crate::simulation::{SimulationError, Simulator};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReverseSpiral {
    /// The largest commanded |r'|.
    pub max_yaw_rate_nondim: f64,
}

pub const POINTS: usize = 13;
/// The controller's gains: rad of rudder per unit r' error, and per unit r' error
/// integrated over one T.
pub const PROPORTIONAL_GAIN: f64 = 3.0;
pub const INTEGRAL_GAIN: f64 = 0.5;
pub const CONTROL_INTERVAL_SHIP_TIMES: f64 = 0.05;
pub const SETTLE_SHIP_TIMES: f64 = 30.0;
pub const AVERAGE_SHIP_TIMES: f64 = 10.0;
/// A point counts as held when r' ends within this of the command.
pub const HELD_WITHIN: f64 = 5e-3;

impl ReverseSpiral {
    /// The commanded r', from -max (port turn) to +max (starboard turn).
    pub fn commanded(&self) -> Vec<f64> {
        let max = self.max_yaw_rate_nondim.abs();
        (0..POINTS)
            .map(|i| -max + 2.0 * max * i as f64 / (POINTS - 1) as f64)
            .collect()
    }
}

/// r' = r L / U at this state.
pub fn nondimensional_yaw_rate(state: &ShipState, length_m: f64) -> f64 {
    state.r_rad_s * length_m / state.speed_m_s().max(1e-9)
}

/// Runs every point; each step's `order` is its commanded r', and its last
/// [`AVERAGE_SHIP_TIMES`] T are the averaging window.
pub fn run(
    simulator: &mut Simulator<'_>,
    spiral: &ReverseSpiral,
    steadiness: &Steadiness,
    max_rudder_angle_rad: f64,
) -> Result<Vec<HeldStep>, SimulationError> {
    let t = steadiness.ship_time_s;
    let length_m = t * steadiness.speed_m_s;
    let dt = CONTROL_INTERVAL_SHIP_TIMES * t;
    let mut integral = 0.0;
    let mut steps = Vec::with_capacity(POINTS);
    for target in spiral.commanded() {
        let start = simulator.time_s();
        let end = start + (SETTLE_SHIP_TIMES + AVERAGE_SHIP_TIMES) * t;
        while simulator.time_s() < end - 1e-9 {
            let error = nondimensional_yaw_rate(simulator.state(), length_m) - target;
            integral += error * dt / t;
            // Anti-windup: the integral alone never asks for more than the gear gives.
            integral = integral.clamp(
                -max_rudder_angle_rad / INTEGRAL_GAIN,
                max_rudder_angle_rad / INTEGRAL_GAIN,
            );
            let helm = (PROPORTIONAL_GAIN * error + INTEGRAL_GAIN * integral)
                .clamp(-max_rudder_angle_rad, max_rudder_angle_rad);
            simulator.order_helm(helm);
            simulator.advance((simulator.time_s() + dt).min(end), None)?;
        }
        steps.push(HeldStep {
            order: target,
            start_time_s: start,
            end_time_s: simulator.time_s(),
            steady: (nondimensional_yaw_rate(simulator.state(), length_m) - target).abs()
                <= HELD_WITHIN,
        });
    }
    Ok(steps)
}
