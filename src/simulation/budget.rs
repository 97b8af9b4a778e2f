//! The work a run may take. A run is for its record, in steps that the ship's own time
//! scales call for. A run whose steps collapse (a wild ship, a flow the integrator
//! cannot follow) or whose record would outgrow [`MAX_HISTORY_ROWS`] is stopped with
//! a [`BudgetCause`], in bounded time and memory, instead of running until memory runs
//! out.
//!
//! The allowance of accepted steps at time t is [`BASE_STEPS`] + t times
//! [`STEPS_PER_S`] (plus 1 / h for a fixed step h): beyond the first transients, an
//! adaptive step may not average below 0.1 s. The standard trials of the bundled ships
//! use under a quarter of it (tests/budget.rs).

use super::MAX_SAMPLE_INTERVAL_S;
use super::history::Sample;

/// The longest run Quadrant records, in seconds (about 28 hours). The history keeps a
/// sample at least every 4 s, and a run of 10^7 s peaked at 1.26 GB, so this bounds a
/// run's sampled history to about 13 MB; a longer `duration_s` is refused instead of
/// growing without bound. A maneuver that ends by itself may run longer (a spiral
/// holds each step up to 200 L/U0); [`MAX_HISTORY_ROWS`] bounds its record.
pub const MAX_RUN_DURATION_S: f64 = 100_000.0;

/// Accepted steps every run may take whatever its length: a crashback's propeller
/// reversal or a zigzag's first swings take a few thousand.
pub const BASE_STEPS: u64 = 20_000;

/// Accepted steps per simulated second beyond [`BASE_STEPS`]: an average step of
/// 0.1 s, a tenth of the tanker's fastest time constant (the shaft, about 1 s).
pub const STEPS_PER_S: f64 = 10.0;

/// The most rows a history may hold: ten rows per [`MAX_SAMPLE_INTERVAL_S`] of the
/// longest run (250 000 rows, about 0.1 GB), the samples of a run ten times longer.
pub const MAX_HISTORY_ROWS: usize = 10 * (MAX_RUN_DURATION_S / MAX_SAMPLE_INTERVAL_S) as usize;

/// Which part of the budget a run used up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BudgetCause {
    /// More accepted steps than the allowance for the simulated time.
    Steps,
    /// The history reached [`MAX_HISTORY_ROWS`].
    Rows,
}

impl BudgetCause {
    /// In a few words, for a study's count of failed runs.
    pub fn name(self) -> &'static str {
        match self {
            BudgetCause::Steps => "the integrator's steps collapsed",
            BudgetCause::Rows => "the history outgrew its bound",
        }
    }
}

/// The accepted steps a run may have taken at `time_s`, with a fixed step of
/// `fixed_step_s` (None for the adaptive integrator).
pub fn step_allowance(time_s: f64, fixed_step_s: Option<f64>) -> u64 {
    BASE_STEPS.saturating_add((steps_per_s(fixed_step_s) * time_s.max(0.0)) as u64)
}

/// The steps allowed per simulated second beyond [`BASE_STEPS`]: [`STEPS_PER_S`],
/// and 1 / h more with a fixed step h.
pub fn steps_per_s(fixed_step_s: Option<f64>) -> f64 {
    STEPS_PER_S + fixed_step_s.map_or(0.0, |h| 1.0 / h)
}

/// The memory of `rows` history rows, in MB.
pub fn rows_mb(rows: usize) -> f64 {
    (rows * size_of::<Sample>()) as f64 / 1e6
}

/// What the run has used up, if anything: `steps` accepted steps and `rows` history
/// rows at `time_s`.
pub fn exceeded(
    time_s: f64,
    steps: u64,
    rows: usize,
    fixed_step_s: Option<f64>,
) -> Option<BudgetCause> {
    if rows >= MAX_HISTORY_ROWS {
        Some(BudgetCause::Rows)
    } else if steps > step_allowance(time_s, fixed_step_s) {
        Some(BudgetCause::Steps)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_allowance_grows_with_simulated_time_and_a_fixed_steps_rate() {
        assert_eq!(step_allowance(0.0, None), 20_000);
        assert_eq!(step_allowance(1000.0, None), 30_000);
        assert_eq!(step_allowance(1000.0, Some(0.05)), 50_000);
        assert_eq!(MAX_HISTORY_ROWS, 250_000);
        assert_eq!(exceeded(10.0, 20_101, 10, None), Some(BudgetCause::Steps));
        assert_eq!(exceeded(10.0, 20_100, 10, None), None);
        assert_eq!(
            exceeded(10.0, 1, MAX_HISTORY_ROWS, None),
            Some(BudgetCause::Rows)
        );
        assert_eq!(exceeded(1e6, 20_000, MAX_HISTORY_ROWS - 1, None), None);
    }
}
