//! Direct-spiral characteristics: the steady yaw rate at each rudder angle on both
//! passes, and from them the hysteresis loop and the neutral rudder angle.
//!
//! - The loop exists where, at the same rudder angle, the two passes settle on yaw rates
//!   of opposite sign, both clear of zero (|r'| > [`LOOP_THRESHOLD`]).
//! - Its width is the distance between the rudder angles where each pass's yaw rate
//!   changes sign (linear between steps, so to the schedule's resolution near zero).
//! - Its height is the largest difference between the passes' yaw rates at one angle.
//! - The neutral rudder angle is the mean of the two passes' sign changes: where the
//!   steady yaw rate is zero, or the loop's middle.
//!
//! Width and height are 0 for a course-stable ship.

use super::{Characteristic, Value};
use crate::maneuver::spiral::Spiral;
use crate::maneuver::steady::HeldStep;
use crate::simulation::history::{Component, History};
use crate::units::rad_to_deg;

/// |r'| below which a steady rate counts as zero in the loop test: a hundred times the
/// steadiness tolerance.
pub const LOOP_THRESHOLD: f64 = 1e-3;

/// One step's steady state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SpiralPoint {
    pub rudder_angle_rad: f64,
    pub yaw_rate_rad_s: f64,
    /// r' = r L / U with U the step's steady speed.
    pub yaw_rate_nondim: f64,
    pub speed_m_s: f64,
    pub steady: bool,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct SpiralResult {
    /// Starboard to port, then port back to starboard (sharing the port end).
    pub first_pass: Vec<SpiralPoint>,
    pub second_pass: Vec<SpiralPoint>,
    pub loop_width_rad: f64,
    pub loop_height_rad_s: f64,
    pub loop_height_nondim: f64,
    pub neutral_rudder_angle_rad: Option<f64>,
}

/// The steady state at the end of each step.
pub fn points(history: &History, steps: &[HeldStep], length_m: f64) -> Vec<SpiralPoint> {
    steps
        .iter()
        .filter_map(|step| {
            let t = step.end_time_s;
            let r = history.value_at(Component::R, t)?;
            let speed = history
                .value_at(Component::U, t)?
                .hypot(history.value_at(Component::V, t)?);
            Some(SpiralPoint {
                rudder_angle_rad: step.order,
                yaw_rate_rad_s: r,
                yaw_rate_nondim: r * length_m / speed.max(1e-9),
                speed_m_s: speed,
                steady: step.steady,
            })
        })
        .collect()
}

/// Where the yaw rate first changes sign along a pass, linear between its steps.
pub fn sign_change_rad(pass: &[SpiralPoint]) -> Option<f64> {
    pass.windows(2).find_map(|w| {
        let (a, b) = (w[0], w[1]);
        let (ra, rb) = (a.yaw_rate_rad_s, b.yaw_rate_rad_s);
        (ra * rb <= 0.0 && ra != rb).then(|| {
            a.rudder_angle_rad + (b.rudder_angle_rad - a.rudder_angle_rad) * ra / (ra - rb)
        })
    })
}

impl SpiralResult {
    pub fn of(history: &History, steps: &[HeldStep], spiral: &Spiral, length_m: f64) -> Self {
        let all = points(history, steps, length_m);
        let first_len = spiral.first_pass_deg().len().min(all.len());
        let first_pass = all[..first_len].to_vec();
        let second_pass = all[first_len.saturating_sub(1)..].to_vec();
        Self::from_passes(first_pass, second_pass)
    }

    pub fn from_passes(first_pass: Vec<SpiralPoint>, second_pass: Vec<SpiralPoint>) -> Self {
        let mut height_rad_s: f64 = 0.0;
        let mut height_nondim: f64 = 0.0;
        for a in &first_pass {
            let Some(b) = second_pass
                .iter()
                .find(|b| (b.rudder_angle_rad - a.rudder_angle_rad).abs() < 1e-9)
            else {
                continue;
            };
            let opposite = a.yaw_rate_nondim * b.yaw_rate_nondim < 0.0
                && a.yaw_rate_nondim.abs() > LOOP_THRESHOLD
                && b.yaw_rate_nondim.abs() > LOOP_THRESHOLD;
            if opposite {
                height_rad_s = height_rad_s.max((a.yaw_rate_rad_s - b.yaw_rate_rad_s).abs());
                height_nondim = height_nondim.max((a.yaw_rate_nondim - b.yaw_rate_nondim).abs());
            }
        }
        let changes = [sign_change_rad(&first_pass), sign_change_rad(&second_pass)];
        let width = match changes {
            [Some(a), Some(b)] if height_rad_s > 0.0 => (a - b).abs(),
            _ => 0.0,
        };
        let neutral = match changes {
            [Some(a), Some(b)] => Some(0.5 * (a + b)),
            [a, b] => a.or(b),
        };
        Self {
            first_pass,
            second_pass,
            loop_width_rad: width,
            loop_height_rad_s: height_rad_s,
            loop_height_nondim: height_nondim,
            neutral_rudder_angle_rad: neutral,
        }
    }

    /// How many steps ended at the cap rather than steady.
    pub fn unsteady_steps(&self) -> usize {
        self.first_pass
            .iter()
            .chain(self.second_pass.iter().skip(1))
            .filter(|p| !p.steady)
            .count()
    }

    pub fn values(&self) -> Vec<Value> {
        use Characteristic as C;
        let ran = !self.first_pass.is_empty();
        vec![
            (
                C::SpiralLoopWidth,
                ran.then(|| rad_to_deg(self.loop_width_rad)),
            ),
            (
                C::SpiralLoopHeight,
                ran.then(|| rad_to_deg(self.loop_height_rad_s)),
            ),
            (
                C::SpiralLoopHeightNondimensional,
                ran.then_some(self.loop_height_nondim),
            ),
            (
                C::SpiralNeutralRudderAngle,
                self.neutral_rudder_angle_rad.map(rad_to_deg),
            ),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pass(points: &[(f64, f64)]) -> Vec<SpiralPoint> {
        points
            .iter()
            .map(|&(delta_deg, r_nondim)| SpiralPoint {
                rudder_angle_rad: delta_deg.to_radians(),
                yaw_rate_rad_s: r_nondim * 0.01,
                yaw_rate_nondim: r_nondim,
                speed_m_s: 1.0,
                steady: true,
            })
            .collect()
    }

    #[test]
    fn a_loop_is_measured_between_the_passes_sign_changes() {
        // Starboard to port: r' stays positive until the jump between 1 and 2 deg.
        let first = pass(&[
            (-2.0, 0.4),
            (-1.0, 0.3),
            (0.0, 0.2),
            (1.0, 0.1),
            (2.0, -0.3),
        ]);
        // Port back to starboard: negative until the jump between -1 and -2 deg.
        let second = pass(&[
            (2.0, -0.3),
            (1.0, -0.2),
            (0.0, -0.2),
            (-1.0, -0.1),
            (-2.0, 0.4),
        ]);
        let result = SpiralResult::from_passes(first, second);
        // Sign changes at 1.25 deg and -1.2 deg.
        assert!((result.loop_width_rad.to_degrees() - 2.45).abs() < 1e-9);
        assert!((result.loop_height_nondim - 0.4).abs() < 1e-12);
        assert!((result.loop_height_rad_s - 0.004).abs() < 1e-12);
        let neutral = result.neutral_rudder_angle_rad.map(f64::to_degrees);
        assert!(
            neutral.is_some_and(|n| (n - 0.025).abs() < 1e-9),
            "{neutral:?}"
        );
    }

    #[test]
    fn a_single_valued_curve_has_no_loop() {
        let first = pass(&[(-1.0, 0.2), (0.0, 0.05), (1.0, -0.15)]);
        let second = pass(&[(1.0, -0.15), (0.0, 0.05), (-1.0, 0.2)]);
        let result = SpiralResult::from_passes(first, second);
        assert_eq!(result.loop_width_rad, 0.0);
        assert_eq!(result.loop_height_rad_s, 0.0);
        let neutral = result.neutral_rudder_angle_rad.map(f64::to_degrees);
        assert!(
            neutral.is_some_and(|n| (n - 0.25).abs() < 1e-9),
            "{neutral:?}"
        );
    }
}
