//! The controls as functions of time between breakpoints: the rudder sweeping toward
//! the last helm order, and the engine setting ramping toward its last order.

use crate::machinery::steering_gear::{RudderSweep, SteeringGear};
use crate::model::motion::{Controls, ShaftDrive};

/// A linear change from one value to another over [start, end], constant afterwards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramp {
    pub start_time_s: f64,
    pub start_value: f64,
    pub end_time_s: f64,
    pub end_value: f64,
}

impl Ramp {
    pub fn constant(value: f64) -> Self {
        Self {
            start_time_s: 0.0,
            start_value: value,
            end_time_s: 0.0,
            end_value: value,
        }
    }

    pub fn new(start_time_s: f64, start_value: f64, duration_s: f64, end_value: f64) -> Self {
        Self {
            start_time_s,
            start_value,
            end_time_s: start_time_s + duration_s.max(0.0),
            end_value,
        }
    }

    pub fn value_at(&self, time_s: f64) -> f64 {
        if time_s >= self.end_time_s {
            self.end_value
        } else if time_s <= self.start_time_s {
            self.start_value
        } else {
            self.start_value + self.slope_at(time_s) * (time_s - self.start_time_s)
        }
    }

    pub fn slope_at(&self, time_s: f64) -> f64 {
        if time_s < self.start_time_s || time_s >= self.end_time_s {
            0.0
        } else {
            (self.end_value - self.start_value) / (self.end_time_s - self.start_time_s)
        }
    }
}

/// What drives the shaft: a prescribed rate (the ramp of n) or the turbine's steam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EngineSetting {
    /// Shaft rate in rev/s, ramping under the RPM controller.
    Rate(Ramp),
    /// Steam fraction q*, ramping as the valves move.
    Steam(Ramp),
}

impl EngineSetting {
    fn ramp(&self) -> &Ramp {
        match self {
            EngineSetting::Rate(ramp) | EngineSetting::Steam(ramp) => ramp,
        }
    }
}

/// A helm order waiting for the gear's time lag to pass.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PendingHelm {
    effective_time_s: f64,
    helm_rad: f64,
}

/// All controls of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlSchedule {
    gear: SteeringGear,
    sweep: RudderSweep,
    pending_helm: Vec<PendingHelm>,
    pub engine: EngineSetting,
}

impl ControlSchedule {
    pub fn new(gear: SteeringGear, rudder_angle_rad: f64, engine: EngineSetting) -> Self {
        Self {
            gear,
            sweep: RudderSweep::at_rest(rudder_angle_rad),
            pending_helm: Vec::new(),
            engine,
        }
    }

    /// Orders the helm at `time_s`; the gear starts after its time lag.
    pub fn order_helm(&mut self, time_s: f64, helm_rad: f64) {
        self.pending_helm.push(PendingHelm {
            effective_time_s: time_s + self.gear.time_lag_s,
            helm_rad,
        });
        self.apply_due(time_s);
    }

    /// Starts every helm order whose time lag has passed by `time_s`.
    pub fn apply_due(&mut self, time_s: f64) {
        while let Some(index) = self
            .pending_helm
            .iter()
            .position(|p| p.effective_time_s <= time_s)
        {
            let order = self.pending_helm.remove(index);
            let t = order.effective_time_s;
            self.sweep = RudderSweep::toward(&self.gear, t, self.sweep.angle_at(t), order.helm_rad);
        }
    }

    pub fn rudder_angle_at(&self, time_s: f64) -> f64 {
        self.sweep.angle_at(time_s)
    }

    /// The ordered helm the rudder is moving to.
    pub fn rudder_target_rad(&self) -> f64 {
        self.sweep.target_angle_rad
    }

    /// The earliest time after `time_s` at which a control changes its law.
    pub fn next_breakpoint_after(&self, time_s: f64) -> f64 {
        let ramp = self.engine.ramp();
        let candidates = [
            self.sweep.arrival_time_s(),
            ramp.start_time_s,
            ramp.end_time_s,
        ];
        candidates
            .into_iter()
            .chain(self.pending_helm.iter().map(|p| p.effective_time_s))
            .filter(|&t| t > time_s)
            .fold(f64::INFINITY, f64::min)
    }

    /// The controls at `time_s`, right-continuous at breakpoints.
    pub fn at(&self, time_s: f64) -> Controls {
        self.at_in_piece(time_s, time_s)
    }

    /// The controls at `time_s` under the law in force at `piece_time_s`: a step's last
    /// Runge-Kutta stage, at the breakpoint that ends it, still needs the step's rate of
    /// shaft change, not the next one's.
    pub fn at_in_piece(&self, time_s: f64, piece_time_s: f64) -> Controls {
        let shaft = match &self.engine {
            EngineSetting::Rate(ramp) => ShaftDrive::Rate {
                shaft_acceleration_rps2: ramp.slope_at(piece_time_s),
            },
            EngineSetting::Steam(ramp) => ShaftDrive::Steam {
                steam_fraction: ramp.value_at(time_s),
            },
        };
        Controls {
            rudder_angle_rad: self.rudder_angle_at(time_s),
            shaft,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_values_and_breakpoints() {
        let ramp = Ramp::new(10.0, 0.8, 27.0, -1.0);
        assert_eq!(ramp.value_at(0.0), 0.8);
        assert!((ramp.value_at(23.5) - (0.8 - 0.9)).abs() < 1e-12);
        assert_eq!(ramp.value_at(100.0), -1.0);
        let gear = SteeringGear {
            max_angle_rad: 0.7,
            max_rate_rad_s: 0.1,
            time_lag_s: 2.0,
        };
        let mut schedule = ControlSchedule::new(gear, 0.0, EngineSetting::Steam(ramp));
        schedule.order_helm(1.0, -0.5);
        assert_eq!(schedule.rudder_angle_at(2.5), 0.0);
        assert_eq!(schedule.next_breakpoint_after(1.0), 3.0);
        schedule.apply_due(3.0);
        assert!((schedule.rudder_angle_at(4.0) + 0.1).abs() < 1e-12);
        assert!((schedule.next_breakpoint_after(3.0) - 8.0).abs() < 1e-12);
        assert_eq!(schedule.next_breakpoint_after(8.0), 10.0);
        assert!((schedule.next_breakpoint_after(10.0) - 37.0).abs() < 1e-12);
    }
}
