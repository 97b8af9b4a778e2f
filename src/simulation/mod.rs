//! Time integration of Eqs. (1)-(7): classical fourth-order Runge-Kutta, steps that end
//! on every control breakpoint, and events located between steps.

pub mod controls;
pub mod history;

use thiserror::Error;

use crate::model::motion::{self, Derivative, STATE_LEN, ShipState};
use crate::ship::{Scale, Ship};
use crate::units::{m_s_to_knots, rad_to_deg, rps_to_rpm};
use controls::{ControlSchedule, EngineSetting, Ramp};
use history::{History, Sample};

/// The default integration step: short against the tanker's fastest time constant
/// (the shaft, a few seconds) and far below its maneuvering time scales.
pub const DEFAULT_STEP_S: f64 = 0.25;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimulationError {
    #[error(
        "the simulation diverged at t = {time_s:.2} s (u = {u:.4} m/s, v = {v:.4} m/s, r = {r_deg_s:.4} deg/s, n = {n_rpm:.2} RPM, U = {speed_kn:.3} kn): check the coefficients"
    )]
    Diverged {
        time_s: f64,
        u: f64,
        v: f64,
        r_deg_s: f64,
        n_rpm: f64,
        speed_kn: f64,
    },
}

/// Why [`Simulator::advance`] returned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop {
    /// The requested end time was reached.
    EndTime,
    /// The event function changed sign; the run stands exactly at the event.
    Event,
}

/// Speeds beyond which a state is taken to have blown up (m/s and rad/s): ten times
/// anything a ship can do.
const MAX_SPEED_M_S: f64 = 100.0;
const MAX_YAW_RATE_RAD_S: f64 = 5.0;

pub struct Simulator<'a> {
    ship: &'a Ship,
    scale: Scale,
    time_s: f64,
    state: ShipState,
    derivative: Derivative,
    pub controls: ControlSchedule,
    step_s: f64,
    track_m: f64,
    history: History,
}

impl<'a> Simulator<'a> {
    pub fn new(
        ship: &'a Ship,
        scale: Scale,
        initial: ShipState,
        engine: EngineSetting,
        step_s: f64,
    ) -> Self {
        let controls = ControlSchedule::new(ship.steering_gear, 0.0, engine);
        let derivative = motion::derivative(ship, scale, &initial, &controls.at(0.0));
        let mut simulator = Self {
            ship,
            scale,
            time_s: 0.0,
            state: initial,
            derivative,
            controls,
            step_s,
            track_m: 0.0,
            history: History::default(),
        };
        simulator.record();
        simulator
    }

    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    pub fn state(&self) -> &ShipState {
        &self.state
    }

    pub fn history(&self) -> &History {
        &self.history
    }

    pub fn into_history(self) -> History {
        self.history
    }

    /// Orders the helm now (positive to port).
    pub fn order_helm(&mut self, helm_rad: f64) {
        self.controls.order_helm(self.time_s, helm_rad);
        self.refresh();
    }

    /// Orders a new steam fraction, reached linearly in `ramp_s`.
    pub fn order_steam(&mut self, steam_fraction: f64, ramp_s: f64) {
        let now = self.controls.at(self.time_s);
        let current = match now.shaft {
            motion::ShaftDrive::Steam { steam_fraction } => steam_fraction,
            motion::ShaftDrive::Rate { .. } => steam_fraction,
        };
        self.controls.engine =
            EngineSetting::Steam(Ramp::new(self.time_s, current, ramp_s, steam_fraction));
        self.refresh();
    }

    /// Orders a new shaft rate, reached linearly in `ramp_s` (at once if 0).
    pub fn order_shaft_rate(&mut self, shaft_rate_rps: f64, ramp_s: f64) {
        let current = self.state.shaft_rate_rps;
        if ramp_s <= 0.0 {
            self.state.shaft_rate_rps = shaft_rate_rps;
        }
        self.controls.engine =
            EngineSetting::Rate(Ramp::new(self.time_s, current, ramp_s, shaft_rate_rps));
        self.refresh();
    }

    /// Re-evaluates the derivative after a control change and records the new instant.
    fn refresh(&mut self) {
        self.derivative = self.derivative_at(self.time_s, &self.state);
        if let Some(last) = self.history.samples.last_mut()
            && last.time_s == self.time_s
        {
            self.history.samples.pop();
        }
        self.record();
    }

    fn derivative_at(&self, time_s: f64, state: &ShipState) -> Derivative {
        motion::derivative(self.ship, self.scale, state, &self.controls.at(time_s))
    }

    fn record(&mut self) {
        let controls = self.controls.at(self.time_s);
        self.history.samples.push(Sample {
            time_s: self.time_s,
            state: self.state,
            rate: self.derivative.rate,
            rudder_angle_rad: controls.rudder_angle_rad,
            steam_fraction: match controls.shaft {
                motion::ShaftDrive::Steam { steam_fraction } => Some(steam_fraction),
                motion::ShaftDrive::Rate { .. } => None,
            },
            engine_torque_n_m: self.derivative.engine_torque_n_m,
            forces: self.derivative.forces,
            track_m: self.track_m,
        });
    }

    /// One classical RK4 step of length h from the current instant (not committed).
    fn rk4(&self, h: f64) -> [f64; STATE_LEN] {
        let t = self.time_s;
        let y = self.state.to_array();
        let k1 = self.derivative.rate;
        let shifted = |k: &[f64; STATE_LEN], factor: f64| {
            let mut out = y;
            for (o, ki) in out.iter_mut().zip(k) {
                *o += factor * ki;
            }
            ShipState::from_array(&out)
        };
        let middle = t + 0.5 * h;
        let stage = |time_s: f64, state: &ShipState| {
            let controls = self.controls.at_in_piece(time_s, middle);
            motion::derivative(self.ship, self.scale, state, &controls).rate
        };
        let k2 = stage(middle, &shifted(&k1, 0.5 * h));
        let k3 = stage(middle, &shifted(&k2, 0.5 * h));
        let k4 = stage(t + h, &shifted(&k3, h));
        let mut out = y;
        for i in 0..STATE_LEN {
            out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    }

    /// Commits a step of length h to `next`.
    fn commit(&mut self, h: f64, next: [f64; STATE_LEN]) -> Result<(), SimulationError> {
        let previous_speed = self.state.speed_m_s();
        self.time_s += h;
        self.state = ShipState::from_array(&next);
        self.controls.apply_due(self.time_s);
        self.derivative = self.derivative_at(self.time_s, &self.state);
        // Trapezoidal distance run; the error is far below the plotted resolution.
        self.track_m += 0.5 * h * (previous_speed + self.state.speed_m_s());
        self.check_finite()?;
        self.record();
        Ok(())
    }

    fn check_finite(&self) -> Result<(), SimulationError> {
        let s = &self.state;
        let finite = s.to_array().iter().all(|x| x.is_finite())
            && self.derivative.rate.iter().all(|x| x.is_finite())
            && self.derivative.forces.is_finite();
        let bounded = s.speed_m_s() < MAX_SPEED_M_S && s.r_rad_s.abs() < MAX_YAW_RATE_RAD_S;
        if finite && bounded {
            Ok(())
        } else {
            Err(SimulationError::Diverged {
                time_s: self.time_s,
                u: s.u_m_s,
                v: s.v_m_s,
                r_deg_s: rad_to_deg(s.r_rad_s),
                n_rpm: rps_to_rpm(s.shaft_rate_rps),
                speed_kn: m_s_to_knots(s.speed_m_s()),
            })
        }
    }

    /// Integrates to `end_time_s`, or until `event` (a function of the state) changes
    /// sign; the event instant is located on the step's Hermite interpolant and then
    /// reached by a partial RK4 step, so it is exact to the integrator's accuracy.
    pub fn advance(
        &mut self,
        end_time_s: f64,
        mut event: Option<&mut dyn FnMut(&ShipState) -> f64>,
    ) -> Result<Stop, SimulationError> {
        while self.time_s < end_time_s {
            let limit = self
                .controls
                .next_breakpoint_after(self.time_s)
                .min(end_time_s);
            let h = self.step_s.min(limit - self.time_s);
            let next = self.rk4(h);
            let Some(g) = event.as_mut() else {
                self.commit(h, next)?;
                continue;
            };
            let g_before = g(&self.state);
            let g_after = g(&ShipState::from_array(&next));
            if g_before != 0.0 && g_before * g_after <= 0.0 {
                // Land on or just past the root, so that the history shows the crossing.
                let mut h_event = self.locate(h, next, g);
                let mut at_event = self.rk4(h_event);
                let mut nudge = 1e-9 * h;
                while g_before * g(&ShipState::from_array(&at_event)) > 0.0 && h_event < h {
                    h_event = (h_event + nudge).min(h);
                    nudge *= 4.0;
                    at_event = self.rk4(h_event);
                }
                self.commit(h_event, at_event)?;
                return Ok(Stop::Event);
            }
            self.commit(h, next)?;
        }
        Ok(Stop::EndTime)
    }

    /// The step length at which `event` vanishes within a step of length h that
    /// ends at `next`.
    fn locate(
        &self,
        h: f64,
        next: [f64; STATE_LEN],
        event: &mut dyn FnMut(&ShipState) -> f64,
    ) -> f64 {
        let y0 = self.state.to_array();
        let f0 = self.derivative.rate;
        let f1 = self
            .derivative_at(self.time_s + h, &ShipState::from_array(&next))
            .rate;
        let along = |fraction: f64| {
            let (s, s2, s3) = (
                fraction,
                fraction * fraction,
                fraction * fraction * fraction,
            );
            let mut out = [0.0; STATE_LEN];
            for i in 0..STATE_LEN {
                out[i] = (2.0 * s3 - 3.0 * s2 + 1.0) * y0[i]
                    + (s3 - 2.0 * s2 + s) * h * f0[i]
                    + (-2.0 * s3 + 3.0 * s2) * next[i]
                    + (s3 - s2) * h * f1[i];
            }
            ShipState::from_array(&out)
        };
        let fraction =
            crate::roots::find_root(|s| event(&along(s)), 0.0, 1.0, 1e-12).unwrap_or(1.0);
        (fraction * h).max(1e-9 * h)
    }
}
