//! Time integration of Eqs. (1)-(7): an adaptive Dormand-Prince 5(4) pair by default,
//! classical fourth-order Runge-Kutta with a fixed step as the reference; steps that end
//! on every control breakpoint, and events located between steps.

pub mod budget;
pub mod checkpoint;
pub mod controls;
pub mod dormand_prince;
pub mod events;
pub mod history;
pub mod resample;
mod rk4;

use thiserror::Error;

use crate::model::motion::{self, Derivative, STATE_LEN, ShipState};
use crate::model::ship::{Scale, Ship};
use crate::units::{m_s_to_knots, rad_to_deg, rps_to_rpm};
use budget::BudgetCause;
use controls::{ControlSchedule, EngineSetting, Ramp};
use dormand_prince::pair::StepControl;
use events::EventFn;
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
    /// The run used up its budget of work ([`budget`]): stopped in bounded time and
    /// memory instead of running until memory runs out.
    #[error(
        "the run was stopped at t = {time_s:.2} s: {}; u = {u:.4} m/s, r = {r_deg_s:.4} deg/s, n = {n_rpm:.2} RPM",
        budget_reason(*cause, *time_s, *steps, *rows, *fixed_step_s)
    )]
    Budget {
        cause: BudgetCause,
        time_s: f64,
        /// Accepted steps and history rows when it stopped.
        steps: u64,
        rows: usize,
        u: f64,
        r_deg_s: f64,
        n_rpm: f64,
        /// The fixed step, for the allowance; None for the adaptive integrator.
        fixed_step_s: Option<f64>,
    },
}

/// Why a run's budget ran out, in words with its limit.
fn budget_reason(
    cause: BudgetCause,
    time_s: f64,
    steps: u64,
    rows: usize,
    fixed_step_s: Option<f64>,
) -> String {
    match cause {
        BudgetCause::Steps => format!(
            "its steps collapsed, {steps} steps where a run of {time_s:.0} s may take {} ({} plus {} per simulated second)",
            budget::step_allowance(time_s, fixed_step_s),
            budget::BASE_STEPS,
            budget::steps_per_s(fixed_step_s)
        ),
        BudgetCause::Rows => format!(
            "its history reached {rows} rows ({:.0} MB), the most a run may record",
            budget::rows_mb(rows)
        ),
    }
}

impl SimulationError {
    /// The part of the budget a stopped run used up; None for a diverged run.
    pub fn budget_cause(&self) -> Option<BudgetCause> {
        match self {
            SimulationError::Budget { cause, .. } => Some(*cause),
            SimulationError::Diverged { .. } => None,
        }
    }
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
    /// Accepted steps since t = 0 (carried over by a checkpoint), for the budget.
    steps: u64,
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
            steps: 0,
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

    /// Accepted integration steps since t = 0.
    pub fn steps(&self) -> u64 {
        self.steps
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

    /// Stops the run if it has used up its budget of work ([`budget::exceeded`]).
    fn check_budget(&self) -> Result<(), SimulationError> {
        let fixed_step_s = match self.integrator {
            Integrator::Rk4 { step_s } => Some(step_s),
            Integrator::DormandPrince { .. } => None,
        };
        let rows = self.history.samples.len();
        let Some(cause) = budget::exceeded(self.time_s, self.steps, rows, fixed_step_s) else {
            return Ok(());
        };
        let s = &self.state;
        Err(SimulationError::Budget {
            cause,
            time_s: self.time_s,
            steps: self.steps,
            rows,
            u: s.u_m_s,
            r_deg_s: rad_to_deg(s.r_rad_s),
            n_rpm: rps_to_rpm(s.shaft_rate_rps),
            fixed_step_s,
        })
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
            self.check_budget()?;
            let breakpoint = self.controls.next_breakpoint_after(self.time_s);
            let limit = breakpoint.min(end_time_s);
            let hit_event = match self.integrator {
                Integrator::Rk4 { step_s } => self.rk4_step(step_s, limit, event.as_deref_mut())?,
                Integrator::DormandPrince { tolerance } => {
                    self.dormand_prince_step(tolerance, limit, breakpoint, event.as_deref_mut())?
                }
            };
            self.steps += 1;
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
}
