//! Time integration of Eqs. (1)-(7): an adaptive Dormand-Prince 5(4) pair by default,
//! classical fourth-order Runge-Kutta with a fixed step as the reference; steps that end
//! on every control breakpoint, and events located between steps.

pub mod controls;
pub mod dormand_prince;
pub mod history;

use thiserror::Error;

use crate::model::motion::{self, Derivative, STATE_LEN, ShipState};
use crate::roots::find_root;
use crate::ship::{Scale, Ship};
use crate::units::{m_s_to_knots, rad_to_deg, rps_to_rpm};
use controls::{ControlSchedule, EngineSetting, Ramp};
use dormand_prince::{Rate, StepControl, Trial};
use history::{History, Sample};

/// The default step of the fixed-step reference: short against the tanker's fastest
/// time constant (the shaft, about a second) and far below its maneuvering time scales.
pub const DEFAULT_STEP_S: f64 = 0.25;

/// The default tolerance of the adaptive integrator: the local error of a step, relative
/// to the state's scales (see [`Simulator::new`]). It keeps every characteristic of the
/// validation set within 2e-5 of a fine fixed-step run (tests/integrator_accuracy.rs).
/// Much looser tolerances leave the turning circle's steady state undetected: where
/// stability rather than accuracy limits the step, the controller holds the fastest
/// mode at the tolerance's level, and the rates of a steady turn never settle below
/// [`crate::maneuver::turning::is_steady`]'s part in 1e8 per second.
pub const DEFAULT_TOLERANCE: f64 = 1e-8;

/// The longest interval between two recorded samples of an adaptive run. Longer steps
/// are sampled in between on their dense output, so that the history stays smooth for
/// plots and for the characteristics interpolated on it (a 4 s chord of a 600 m turn
/// at 6 m/s strays 0.1 m from the arc).
pub const MAX_SAMPLE_INTERVAL_S: f64 = 4.0;

/// The first trial step of an adaptive run; the controller adjusts it at once.
const INITIAL_STEP_S: f64 = 1.0;
/// An adaptive step shorter than this means that the solution has broken down.
const MIN_STEP_S: f64 = 1e-8;

/// How the equations of motion are integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Classical fourth-order Runge-Kutta with a fixed step: the reference.
    Rk4 { step_s: f64 },
    /// Dormand-Prince 5(4) with error control and dense output.
    DormandPrince { tolerance: f64 },
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::DormandPrince {
            tolerance: DEFAULT_TOLERANCE,
        }
    }
}

impl Integrator {
    /// Why the settings are unusable, if they are.
    pub fn check(&self) -> Result<(), String> {
        match *self {
            Integrator::Rk4 { step_s } if !(step_s > 0.0 && step_s.is_finite()) => Err(format!(
                "the integration step must be a positive number of seconds, not {step_s}"
            )),
            Integrator::DormandPrince { tolerance } if !(tolerance > 0.0 && tolerance < 1.0) => {
                Err(format!(
                    "the integration tolerance must lie between 0 and 1, not {tolerance}"
                ))
            }
            _ => Ok(()),
        }
    }
}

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
    /// The condition of [`Simulator::advance_until`] held after a step.
    Condition,
}

/// Speeds beyond which a state is taken to have blown up (m/s and rad/s): ten times
/// anything a ship can do.
const MAX_SPEED_M_S: f64 = 100.0;
const MAX_YAW_RATE_RAD_S: f64 = 5.0;

/// A function of the state whose sign change is an event.
type EventFn<'e> = dyn FnMut(&ShipState) -> f64 + 'e;

impl Rate<STATE_LEN> for Derivative {
    fn rate(&self) -> &[f64; STATE_LEN] {
        &self.rate
    }
}

/// 3-point Gauss-Legendre nodes and weights on [0, 1], for the distance run over an
/// adaptive step (exact for the dense output's speed to fifth order).
const GAUSS3_NODES: [f64; 3] = [
    0.5 - 0.387_298_334_620_741_7,
    0.5,
    0.5 + 0.387_298_334_620_741_7,
];
const GAUSS3_WEIGHTS: [f64; 3] = [5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0];

pub struct Simulator<'a> {
    ship: &'a Ship,
    scale: Scale,
    time_s: f64,
    state: ShipState,
    derivative: Derivative,
    pub controls: ControlSchedule,
    integrator: Integrator,
    /// The size of each state component (position L, heading 1 rad, speeds U, yaw rate
    /// U/L, shaft rate n): the adaptive integrator's absolute tolerance is the
    /// tolerance times these.
    state_scales: [f64; STATE_LEN],
    /// The adaptive integrator's next trial step and its controller.
    next_step_s: f64,
    step_control: StepControl,
    track_m: f64,
    history: History,
}

impl<'a> Simulator<'a> {
    pub fn new(
        ship: &'a Ship,
        scale: Scale,
        initial: ShipState,
        engine: EngineSetting,
        integrator: Integrator,
    ) -> Self {
        let controls = ControlSchedule::new(ship.steering_gear, 0.0, engine);
        let derivative = motion::derivative(ship, scale, &initial, &controls.at(0.0));
        let length = ship.hull.length_m;
        // A speed scale that stays meaningful when the ship starts at rest: a Froude
        // number of 0.05 at least.
        let speed = initial
            .speed_m_s()
            .max(0.05 * (ship.gravity_m_s2 * length).sqrt());
        let shaft = initial
            .shaft_rate_rps
            .abs()
            .max(ship.turbine.rated_rate_rps.abs())
            .max(1e-3);
        let state_scales = [length, length, 1.0, speed, speed, speed / length, shaft];
        let mut simulator = Self {
            ship,
            scale,
            time_s: 0.0,
            state: initial,
            derivative,
            controls,
            integrator,
            state_scales,
            next_step_s: INITIAL_STEP_S,
            step_control: StepControl::default(),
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
    /// A sample already recorded at this instant is replaced, unless the state or its
    /// derivative jumped (a shaft-rate order): then both stay, so that the history's
    /// interpolant uses each side's own slope.
    fn refresh(&mut self) {
        self.derivative = self.derivative_at(self.time_s, &self.state);
        if let Some(last) = self.history.samples.last()
            && last.time_s == self.time_s
            && last.state == self.state
            && last.rate == self.derivative.rate
        {
            self.history.samples.pop();
        }
        self.record();
    }

    fn derivative_at(&self, time_s: f64, state: &ShipState) -> Derivative {
        motion::derivative(self.ship, self.scale, state, &self.controls.at(time_s))
    }

    fn sample(
        &self,
        time_s: f64,
        state: ShipState,
        derivative: &Derivative,
        track_m: f64,
    ) -> Sample {
        let controls = self.controls.at(time_s);
        Sample {
            time_s,
            state,
            rate: derivative.rate,
            rudder_angle_rad: controls.rudder_angle_rad,
            steam_fraction: match controls.shaft {
                motion::ShaftDrive::Steam { steam_fraction } => Some(steam_fraction),
                motion::ShaftDrive::Rate { .. } => None,
            },
            engine_torque_n_m: derivative.engine_torque_n_m,
            forces: derivative.forces,
            track_m,
        }
    }

    fn record(&mut self) {
        let sample = self.sample(self.time_s, self.state, &self.derivative, self.track_m);
        self.history.samples.push(sample);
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

    /// One Dormand-Prince trial step of length h from the current instant (not
    /// committed). Every stage uses the control law of the step's piece.
    fn dormand_prince(&self, h: f64) -> Trial<STATE_LEN, Derivative> {
        let middle = self.time_s + 0.5 * h;
        dormand_prince::step(
            self.time_s,
            &self.state.to_array(),
            &self.derivative.rate,
            h,
            |time_s, y| {
                let controls = self.controls.at_in_piece(time_s, middle);
                motion::derivative(self.ship, self.scale, &ShipState::from_array(y), &controls)
            },
        )
    }

    /// Commits a fixed step that ends at `end_time_s` in `next`.
    fn commit(&mut self, end_time_s: f64, next: [f64; STATE_LEN]) -> Result<(), SimulationError> {
        let h = end_time_s - self.time_s;
        let previous_speed = self.state.speed_m_s();
        self.time_s = end_time_s;
        self.state = ShipState::from_array(&next);
        self.controls.apply_due(self.time_s);
        self.derivative = self.derivative_at(self.time_s, &self.state);
        // Trapezoidal distance run; at the reference's short steps its error is far
        // below the plotted resolution.
        self.track_m += 0.5 * h * (previous_speed + self.state.speed_m_s());
        self.check_finite()?;
        self.record();
        Ok(())
    }

    /// Commits an adaptive step that ends at `end_time_s`, sampling its dense output so
    /// that no two samples lie more than [`MAX_SAMPLE_INTERVAL_S`] apart. The last
    /// stage's derivative is reused unless a control changes its law at the end.
    /// Where that makes the derivative jump, the end is recorded twice, with the
    /// derivative before and after the jump.
    fn commit_trial(
        &mut self,
        end_time_s: f64,
        trial: &Trial<STATE_LEN, Derivative>,
        law_changes: bool,
    ) -> Result<(), SimulationError> {
        let start_time_s = self.time_s;
        // The distance run over [from, to] (fractions of the step), by Gauss-Legendre
        // on the dense output's speed.
        let distance = |from: f64, to: f64| {
            let span = to - from;
            let sum: f64 = GAUSS3_NODES
                .iter()
                .zip(GAUSS3_WEIGHTS)
                .map(|(node, weight)| {
                    let y = trial.dense(from + node * span);
                    weight * (y[3] * y[3] + y[4] * y[4]).sqrt()
                })
                .sum();
            sum * span * trial.h
        };
        // Samples inside the step, under the controls of its piece.
        let pieces = (trial.h / MAX_SAMPLE_INTERVAL_S).ceil().max(1.0) as usize;
        let mut theta_before = 0.0;
        for i in 1..pieces {
            let theta = i as f64 / pieces as f64;
            let time_s = start_time_s + theta * trial.h;
            let state = ShipState::from_array(&trial.dense(theta));
            let controls = self.controls.at_in_piece(time_s, start_time_s);
            let derivative = motion::derivative(self.ship, self.scale, &state, &controls);
            self.track_m += distance(theta_before, theta);
            theta_before = theta;
            let sample = self.sample(time_s, state, &derivative, self.track_m);
            self.history.samples.push(sample);
        }
        self.track_m += distance(theta_before, 1.0);
        self.time_s = end_time_s;
        self.state = ShipState::from_array(&trial.y);
        self.controls.apply_due(self.time_s);
        self.derivative = trial.end_rate;
        self.check_finite()?;
        if law_changes {
            let after = self.derivative_at(self.time_s, &self.state);
            if after.rate != self.derivative.rate {
                // The derivative jumps here (a shaft-rate ramp starts or ends): record
                // the instant with its derivative from either side, so that the
                // interpolant of neither neighbouring segment sees the other's slope.
                self.record();
            }
            self.derivative = after;
            self.check_finite()?;
        }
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
            Err(self.diverged())
        }
    }

    fn diverged(&self) -> SimulationError {
        let s = &self.state;
        SimulationError::Diverged {
            time_s: self.time_s,
            u: s.u_m_s,
            v: s.v_m_s,
            r_deg_s: rad_to_deg(s.r_rad_s),
            n_rpm: rps_to_rpm(s.shaft_rate_rps),
            speed_kn: m_s_to_knots(s.speed_m_s()),
        }
    }

    /// Integrates to `end_time_s`, or until `event` (a function of the state) changes
    /// sign; the event instant is located on the step's interpolant and then reached by
    /// a partial step, so it is exact to the integrator's accuracy.
    pub fn advance(
        &mut self,
        end_time_s: f64,
        event: Option<&mut EventFn<'_>>,
    ) -> Result<Stop, SimulationError> {
        self.integrate(end_time_s, event, None)
    }

    /// Integrates to `end_time_s`, or until `done` holds for the sample at the end of a
    /// step.
    pub fn advance_until(
        &mut self,
        end_time_s: f64,
        done: &mut dyn FnMut(&Sample) -> bool,
    ) -> Result<Stop, SimulationError> {
        self.integrate(end_time_s, None, Some(done))
    }

    fn integrate(
        &mut self,
        end_time_s: f64,
        mut event: Option<&mut EventFn<'_>>,
        mut done: Option<&mut dyn FnMut(&Sample) -> bool>,
    ) -> Result<Stop, SimulationError> {
        while self.time_s < end_time_s {
            let breakpoint = self.controls.next_breakpoint_after(self.time_s);
            let limit = breakpoint.min(end_time_s);
            let hit_event = match self.integrator {
                Integrator::Rk4 { step_s } => self.rk4_step(step_s, limit, event.as_deref_mut())?,
                Integrator::DormandPrince { tolerance } => {
                    self.dormand_prince_step(tolerance, limit, breakpoint, event.as_deref_mut())?
                }
            };
            if hit_event {
                return Ok(Stop::Event);
            }
            if let Some(done) = done.as_mut()
                && self.history.last().is_some_and(&mut *done)
            {
                return Ok(Stop::Condition);
            }
        }
        Ok(Stop::EndTime)
    }

    /// One fixed RK4 step toward `limit`, stopping at a sign change of `event`;
    /// returns whether it did.
    fn rk4_step(
        &mut self,
        step_s: f64,
        limit: f64,
        event: Option<&mut EventFn<'_>>,
    ) -> Result<bool, SimulationError> {
        let room = limit - self.time_s;
        let (h, end_time_s) = if step_s >= room {
            (room, limit)
        } else {
            (step_s, self.time_s + step_s)
        };
        let next = self.rk4(h);
        let Some(g) = event else {
            self.commit(end_time_s, next)?;
            return Ok(false);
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
            self.commit(self.time_s + h_event, at_event)?;
            return Ok(true);
        }
        self.commit(end_time_s, next)?;
        Ok(false)
    }

    /// The step length at which `event` vanishes within an RK4 step of length h that
    /// ends at `next`, on the step's cubic Hermite interpolant.
    fn locate(&self, h: f64, next: [f64; STATE_LEN], event: &mut EventFn<'_>) -> f64 {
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
        let fraction = find_root(|s| event(&along(s)), 0.0, 1.0, 1e-12).unwrap_or(1.0);
        (fraction * h).max(1e-9 * h)
    }

    /// The accepted Dormand-Prince step toward `limit`: trial steps shrink until the
    /// error estimate meets the tolerance. Returns the step and whether it reaches
    /// `limit`.
    fn accepted_trial(
        &mut self,
        tolerance: f64,
        limit: f64,
    ) -> Result<(Trial<STATE_LEN, Derivative>, bool), SimulationError> {
        let absolute = self.state_scales.map(|scale| tolerance * scale);
        loop {
            let room = limit - self.time_s;
            let reaches_limit = self.next_step_s >= room;
            let h = if reaches_limit {
                room
            } else {
                self.next_step_s
            };
            let trial = self.dormand_prince(h);
            let verdict = self
                .step_control
                .judge(h, trial.error_norm(&absolute, tolerance));
            if verdict.accepted {
                // A step cut short by a breakpoint says little about the step the flow
                // allows: keep the longer one.
                self.next_step_s = if reaches_limit {
                    verdict.next_h.max(self.next_step_s)
                } else {
                    verdict.next_h
                };
                return Ok((trial, reaches_limit));
            }
            self.next_step_s = verdict.next_h;
            if self.next_step_s < MIN_STEP_S {
                return Err(self.diverged());
            }
        }
    }

    /// One adaptive step toward `limit` (`breakpoint` is where the control law next
    /// changes), stopping at a sign change of `event`; returns whether it did.
    fn dormand_prince_step(
        &mut self,
        tolerance: f64,
        limit: f64,
        breakpoint: f64,
        event: Option<&mut EventFn<'_>>,
    ) -> Result<bool, SimulationError> {
        let (trial, reaches_limit) = self.accepted_trial(tolerance, limit)?;
        let end_time_s = if reaches_limit {
            limit
        } else {
            self.time_s + trial.h
        };
        let law_changes = end_time_s >= breakpoint;
        let Some(g) = event else {
            self.commit_trial(end_time_s, &trial, law_changes)?;
            return Ok(false);
        };
        let g_before = g(&self.state);
        let g_after = g(&ShipState::from_array(&trial.y));
        if !(g_before != 0.0 && g_before * g_after <= 0.0) {
            self.commit_trial(end_time_s, &trial, law_changes)?;
            return Ok(false);
        }
        let at_event = self.reach_event(&trial, g_before, g);
        let end_time_s = self.time_s + at_event.h;
        self.commit_trial(end_time_s, &at_event, end_time_s >= breakpoint)?;
        Ok(true)
    }

    /// The partial step that ends on (or a hair past) the root of `event` within the
    /// accepted `trial`: the root is located on the dense output, then the partial
    /// step's length is corrected by Newton iterations with the slope of the event
    /// along the dense output, since the step and its interpolant differ by the local
    /// error.
    fn reach_event(
        &self,
        trial: &Trial<STATE_LEN, Derivative>,
        g_before: f64,
        event: &mut EventFn<'_>,
    ) -> Trial<STATE_LEN, Derivative> {
        let h = trial.h;
        let mut along = |theta: f64| event(&ShipState::from_array(&trial.dense(theta)));
        let theta = find_root(&mut along, 0.0, 1.0, 1e-12).unwrap_or(1.0);
        let delta = 1e-4;
        let slope_per_s = (along((theta + delta).min(1.0)) - along((theta - delta).max(0.0)))
            / (((theta + delta).min(1.0) - (theta - delta).max(0.0)) * h);
        let tiny = 1e-9 * h;
        let mut h_event = (theta * h).max(tiny);
        let mut at_event = self.dormand_prince(h_event);
        for _ in 0..4 {
            let miss = event(&ShipState::from_array(&at_event.y));
            let correction = miss / slope_per_s;
            if !correction.is_finite() || correction.abs() < tiny {
                break;
            }
            h_event = (h_event - correction).clamp(tiny, h);
            at_event = self.dormand_prince(h_event);
        }
        // Land on or just past the root, so that the history shows the crossing.
        let mut nudge = 1e-3 * tiny;
        while g_before * event(&ShipState::from_array(&at_event.y)) > 0.0 && h_event < h {
            h_event = (h_event + nudge).min(h);
            nudge *= 4.0;
            at_event = self.dormand_prince(h_event);
        }
        at_event
    }
}
