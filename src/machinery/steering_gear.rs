//! Steering gear (Sect. 2.3): the rudder follows the helm at the gear's maximum rate,
//! never past the maximum angle, starting a time lag T_L after the order.

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringGear {
    pub max_angle_rad: f64,
    pub max_rate_rad_s: f64,
    pub time_lag_s: f64,
}

/// One sweep of the rudder from where it was toward the ordered angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RudderSweep {
    pub start_time_s: f64,
    pub start_angle_rad: f64,
    pub target_angle_rad: f64,
    pub rate_rad_s: f64,
}

impl RudderSweep {
    /// The rudder at rest at `angle_rad`.
    pub fn at_rest(angle_rad: f64) -> Self {
        Self {
            start_time_s: 0.0,
            start_angle_rad: angle_rad,
            target_angle_rad: angle_rad,
            rate_rad_s: 0.0,
        }
    }

    /// A sweep that starts at `time_s` from `from_angle_rad` toward the ordered helm,
    /// limited to the gear's maximum angle.
    pub fn toward(gear: &SteeringGear, time_s: f64, from_angle_rad: f64, helm_rad: f64) -> Self {
        Self {
            start_time_s: time_s,
            start_angle_rad: from_angle_rad,
            target_angle_rad: helm_rad.clamp(-gear.max_angle_rad, gear.max_angle_rad),
            rate_rad_s: gear.max_rate_rad_s,
        }
    }

    /// When the rudder reaches the target (a breakpoint of its motion).
    pub fn arrival_time_s(&self) -> f64 {
        let travel = (self.target_angle_rad - self.start_angle_rad).abs();
        if travel == 0.0 {
            self.start_time_s
        } else {
            self.start_time_s + travel / self.rate_rad_s
        }
    }

    pub fn angle_at(&self, time_s: f64) -> f64 {
        let travel = self.target_angle_rad - self.start_angle_rad;
        let moved = (self.rate_rad_s * (time_s - self.start_time_s).max(0.0)).min(travel.abs());
        self.start_angle_rad + moved.copysign(travel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweeps_at_rate_and_stops_at_the_limit() {
        let gear = SteeringGear {
            max_angle_rad: 40f64.to_radians(),
            max_rate_rad_s: 2.32f64.to_radians(),
            time_lag_s: 0.0,
        };
        let sweep = RudderSweep::toward(&gear, 10.0, 0.0, -50f64.to_radians());
        assert!((sweep.target_angle_rad + 40f64.to_radians()).abs() < 1e-12);
        assert!((sweep.angle_at(15.0) + 5.0 * 2.32f64.to_radians()).abs() < 1e-12);
        assert!((sweep.arrival_time_s() - (10.0 + 40.0 / 2.32)).abs() < 1e-9);
        assert!((sweep.angle_at(1000.0) + 40f64.to_radians()).abs() < 1e-12);
        assert_eq!(sweep.angle_at(5.0), 0.0);
    }
}
