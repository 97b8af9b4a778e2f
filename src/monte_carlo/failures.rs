//! Samples that are no values: a draw the ship file's validation kept rejecting, a run
//! that failed, or one whose maneuver did not complete its definition
//! ([`crate::characteristics::completion`]): counted by cause, never in the
//! percentiles.

use thiserror::Error;

use super::{MAX_REDRAWS, MonteCarlo};

/// Why one sample has no values.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SampleFailure {
    #[error("no valid draw in {MAX_REDRAWS} tries: {0}")]
    NoValidDraw(String),
    /// The run failed or fell short of its maneuver; `cause` in a few words (the same
    /// for every sample that failed the same way), `message` the whole of it.
    #[error("{message}")]
    Run { cause: String, message: String },
}

impl SampleFailure {
    /// The cause in a few words, for counting samples by it.
    pub fn cause(&self) -> &str {
        match self {
            SampleFailure::NoValidDraw(_) => "no draw passed the ship file's validation",
            SampleFailure::Run { cause, .. } => cause,
        }
    }
}

/// The samples that failed one way.
#[derive(Debug, Clone, PartialEq)]
pub struct FailureCount {
    pub cause: String,
    pub count: usize,
    /// The whole message of the first sample that failed this way.
    pub first: String,
}

impl FailureCount {
    /// "2 of 200: went into a loop: the helm could not check the swing".
    pub fn sentence(&self, samples: usize) -> String {
        format!("{} of {samples}: {}", self.count, self.cause)
    }

    /// "; the first: MESSAGE" where the first sample's message says more than the
    /// cause, else nothing.
    pub fn first_detail(&self) -> String {
        if self.first == self.cause {
            String::new()
        } else {
            format!("; the first: {}", self.first)
        }
    }
}

impl MonteCarlo {
    /// The samples whose values count (their runs completed their maneuver).
    pub fn completed(&self) -> usize {
        self.samples.iter().filter(|s| s.outcome.is_ok()).count()
    }

    /// The failed samples by cause, the most common first (in sample order among
    /// equals).
    pub fn failures(&self) -> Vec<FailureCount> {
        let mut out: Vec<FailureCount> = Vec::new();
        for failure in self.samples.iter().filter_map(|s| s.outcome.as_ref().err()) {
            match out.iter_mut().find(|f| f.cause == failure.cause()) {
                Some(f) => f.count += 1,
                None => out.push(FailureCount {
                    cause: failure.cause().to_owned(),
                    count: 1,
                    first: failure.to_string(),
                }),
            }
        }
        // Stable: equal counts keep their first sample's order.
        out.sort_by_key(|f| std::cmp::Reverse(f.count));
        out
    }

    /// The fraction of the samples that failed with `cause`.
    pub fn probability_of(&self, failure: &FailureCount) -> f64 {
        failure.count as f64 / self.samples.len().max(1) as f64
    }
}
