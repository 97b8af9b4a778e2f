//! Turning-circle characteristics, Table 5 (defined in docs/model.md).

use std::f64::consts::PI;

use super::{Characteristic, Value};
use crate::maneuver::turning::Turning;
use crate::simulation::history::{Component, History};
use crate::units::{m_s_to_knots, rad_to_deg};

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TurningCharacteristics {
    /// x0 and y0 when |psi| = 90 deg.
    pub advance_m: Option<f64>,
    pub transfer_m: Option<f64>,
    /// Largest x0 before |psi| = 180 deg.
    pub max_advance_m: Option<f64>,
    /// y0 when |psi| = 180 deg.
    pub tactical_diameter_m: Option<f64>,
    pub t90_s: Option<f64>,
    pub t180_s: Option<f64>,
    /// y0 of largest |y0| before |psi| = 360 deg.
    pub max_transfer_m: Option<f64>,
    /// The final steady turn: radius U/|r|, drift angle, yaw rate, speed.
    pub steady_radius_m: Option<f64>,
    pub steady_drift_rad: Option<f64>,
    pub steady_yaw_rate_rad_s: Option<f64>,
    pub steady_speed_m_s: Option<f64>,
    pub approach_speed_m_s: f64,
}

impl TurningCharacteristics {
    pub fn of(history: &History, turning: &Turning, approach_speed_m_s: f64) -> Self {
        let mut out = Self {
            approach_speed_m_s,
            ..Self::default()
        };
        if turning.rudder_angle_rad == 0.0 {
            return out;
        }
        // Rudder to port (delta > 0) turns to port: psi decreases.
        let turn = -turning.rudder_angle_rad.signum();
        let heading_time =
            |deg: f64| history.crossing(Component::Psi, turn * deg.to_radians(), 0.0);
        let at = |component, t: Option<f64>| t.and_then(|t| history.value_at(component, t));
        let t90 = heading_time(90.0);
        let t180 = heading_time(180.0);
        let t360 = heading_time(360.0);
        out.t90_s = t90;
        out.t180_s = t180;
        out.advance_m = at(Component::X0, t90);
        out.transfer_m = at(Component::Y0, t90);
        out.tactical_diameter_m = at(Component::Y0, t180);
        out.max_advance_m = t180.and_then(|t| history.max_value(Component::X0, 0.0, t));
        out.max_transfer_m = t360.and_then(|t| history.extreme_abs(Component::Y0, 0.0, t));
        if let Some(last) = history.last()
            && last.state.psi_rad.abs() >= 2.0 * PI
        {
            let s = &last.state;
            out.steady_speed_m_s = Some(s.speed_m_s());
            out.steady_yaw_rate_rad_s = Some(s.r_rad_s);
            out.steady_drift_rad = Some(s.drift_angle_rad());
            out.steady_radius_m = (s.r_rad_s != 0.0).then(|| s.speed_m_s() / s.r_rad_s.abs());
        }
        out
    }

    /// Table 5's columns, in metres, seconds, degrees, deg/s and knots.
    pub fn values(&self) -> Vec<Value> {
        use Characteristic as C;
        let ratio = self
            .steady_speed_m_s
            .filter(|_| self.approach_speed_m_s > 0.0)
            .map(|u| u / self.approach_speed_m_s);
        vec![
            (C::Advance, self.advance_m),
            (C::Transfer, self.transfer_m),
            (C::MaxAdvance, self.max_advance_m),
            (C::TacticalDiameter, self.tactical_diameter_m),
            (C::TimeTo90, self.t90_s),
            (C::TimeTo180, self.t180_s),
            (C::MaxTransfer, self.max_transfer_m),
            (C::SteadyRadius, self.steady_radius_m),
            (C::SteadyDrift, self.steady_drift_rad.map(rad_to_deg)),
            (C::SteadyYawRate, self.steady_yaw_rate_rad_s.map(rad_to_deg)),
            (C::SteadySpeed, self.steady_speed_m_s.map(m_s_to_knots)),
            (C::SteadySpeedRatio, ratio),
        ]
    }
}
