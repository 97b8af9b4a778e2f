//! Reverse-spiral characteristics: for each commanded r' = r L / U, the mean rudder
//! angle and the mean r' over the point's averaging window (its last
//! [`crate::maneuver::reverse_spiral::AVERAGE_SHIP_TIMES`] T), and the neutral angle
//! where the mean r' passes zero.

use super::{Characteristic, Value};
use crate::maneuver::reverse_spiral::AVERAGE_SHIP_TIMES;
use crate::maneuver::steady::HeldStep;
use crate::simulation::history::History;
use crate::units::rad_to_deg;

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ReverseSpiralPoint {
    pub commanded_nondim: f64,
    pub yaw_rate_nondim: f64,
    pub mean_rudder_angle_rad: f64,
    /// The controller ended within the tolerance of the command.
    pub held: bool,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReverseSpiralResult {
    pub points: Vec<ReverseSpiralPoint>,
    pub neutral_rudder_angle_rad: Option<f64>,
}

impl ReverseSpiralResult {
    /// `ship_time_s` is T = L / U0, the controller's time unit.
    pub fn of(history: &History, steps: &[HeldStep], length_m: f64, ship_time_s: f64) -> Self {
        let points: Vec<_> = steps
            .iter()
            .filter_map(|step| {
                let from = step.end_time_s - AVERAGE_SHIP_TIMES * ship_time_s;
                let (rudder, r) = window_means(history, from, step.end_time_s, length_m)?;
                Some(ReverseSpiralPoint {
                    commanded_nondim: step.order,
                    yaw_rate_nondim: r,
                    mean_rudder_angle_rad: rudder,
                    held: step.steady,
                })
            })
            .collect();
        let neutral = points.windows(2).find_map(|w| {
            let (a, b) = (w[0], w[1]);
            let (ra, rb) = (a.yaw_rate_nondim, b.yaw_rate_nondim);
            (ra * rb <= 0.0 && ra != rb).then(|| {
                a.mean_rudder_angle_rad
                    + (b.mean_rudder_angle_rad - a.mean_rudder_angle_rad) * ra / (ra - rb)
            })
        });
        Self {
            points,
            neutral_rudder_angle_rad: neutral,
        }
    }

    pub fn values(&self) -> Vec<Value> {
        vec![(
            Characteristic::ReverseSpiralNeutralRudderAngle,
            self.neutral_rudder_angle_rad.map(rad_to_deg),
        )]
    }
}

/// Time-weighted means of the rudder angle and of r' = r L / U over [from, to], by the
/// trapezoidal rule on the recorded samples.
fn window_means(history: &History, from_s: f64, to_s: f64, length_m: f64) -> Option<(f64, f64)> {
    let r_nondim = |s: &crate::simulation::history::Sample| {
        crate::maneuver::reverse_spiral::nondimensional_yaw_rate(&s.state, length_m)
    };
    let samples: Vec<_> = history
        .samples
        .iter()
        .filter(|s| s.time_s >= from_s && s.time_s <= to_s)
        .collect();
    let (mut rudder, mut rate, mut span) = (0.0, 0.0, 0.0);
    for w in samples.windows(2) {
        let dt = w[1].time_s - w[0].time_s;
        rudder += 0.5 * dt * (w[0].rudder_angle_rad + w[1].rudder_angle_rad);
        rate += 0.5 * dt * (r_nondim(w[0]) + r_nondim(w[1]));
        span += dt;
    }
    (span > 0.0).then(|| (rudder / span, rate / span))
}
