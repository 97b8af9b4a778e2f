//! The adaptive integrator: Dormand and Prince's 5(4) pair ([`pair`]) with a PI step
//! controller, steps clipped to the control breakpoints, samples taken on the dense
//! output, and events located on it.

pub mod pair;

use super::events::{self, EventFn};
use super::{MAX_SAMPLE_INTERVAL_S, SimulationError, Simulator};
use crate::model::motion::{self, Derivative, STATE_LEN, ShipState};
use pair::{Rate, Trial};

/// An adaptive step shorter than this means that the solution has broken down.
const MIN_STEP_S: f64 = 1e-8;

/// 3-point Gauss-Legendre nodes and weights on [0, 1], for the distance run over an
/// adaptive step (exact for the dense output's speed to fifth order).
const GAUSS3_NODES: [f64; 3] = [
    0.5 - 0.387_298_334_620_741_7,
    0.5,
    0.5 + 0.387_298_334_620_741_7,
];
const GAUSS3_WEIGHTS: [f64; 3] = [5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0];

impl Rate<STATE_LEN> for Derivative {
    fn rate(&self) -> &[f64; STATE_LEN] {
        &self.rate
    }
}

impl Simulator<'_> {
    /// One Dormand-Prince trial step of length h from the current instant (not
    /// committed). Every stage uses the control law of the step's piece.
    fn dormand_prince(&self, h: f64) -> Trial<STATE_LEN, Derivative> {
        let middle = self.time_s + 0.5 * h;
        pair::step(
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
                    let state = ShipState::from_array(&trial.dense(from + node * span));
                    weight * state.speed_m_s()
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
    pub(super) fn dormand_prince_step(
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
        let before = g(&self.state);
        if !events::crosses(before, g(&ShipState::from_array(&trial.y))) {
            self.commit_trial(end_time_s, &trial, law_changes)?;
            return Ok(false);
        }
        let at_event = self.reach_event(&trial, before, g);
        let end_time_s = self.time_s + at_event.h;
        self.commit_trial(end_time_s, &at_event, end_time_s >= breakpoint)?;
        Ok(true)
    }

    /// The partial step that ends on (or a hair past) the root of `event` within the
    /// accepted `trial`: the root is located on the dense output, and the partial
    /// step's length corrected with the event's slope along it.
    fn reach_event(
        &self,
        trial: &Trial<STATE_LEN, Derivative>,
        before: f64,
        event: &mut EventFn<'_>,
    ) -> Trial<STATE_LEN, Derivative> {
        let h = trial.h;
        let mut along = |theta: f64| event(&ShipState::from_array(&trial.dense(theta)));
        let theta = events::root_fraction(&mut along);
        let delta = 1e-4;
        let (low, high) = ((theta - delta).max(0.0), (theta + delta).min(1.0));
        let slope_per_s = (along(high) - along(low)) / ((high - low) * h);
        let (_, at_event) = events::land_on_event(
            |h| self.dormand_prince(h),
            |step| ShipState::from_array(&step.y),
            [h, theta, before],
            Some(slope_per_s),
            event,
        );
        at_event
    }
}
