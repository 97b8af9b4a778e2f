//! What a study (a sensitivity sweep, a Monte Carlo study) runs on each ship it makes:
//! one maneuver, whose characteristics are those of the catalogue it reports, or the
//! standard trials, whose characteristics are the margins of the MSC.137 criteria
//! (docs/trials.md).
//!
//! A margin is limit - value in the criterion's unit (ship lengths or degrees),
//! positive when the criterion holds ([`crate::trials::Verdict::margin`]). The trials
//! subject runs [`Trial::CRITERIA`]: the MSC.137 set without the spiral and the
//! pull-out, which no criterion judges, at the ship's approach speed, in the study's
//! condition (the crash stop in CSRS, as in `quadrant trials`).

use thiserror::Error;

use crate::characteristics::{
    Characteristic, Characteristics, Incomplete, characteristics_of, completion,
};
use crate::condition::Condition;
use crate::maneuver::{Maneuver, ManeuverError, ManeuverRun, RunSetup, simulate};
use crate::model::ship::Ship;
use crate::self_propulsion::SelfPropulsionError;
use crate::trials::{Criterion, Trial, TrialsError, Verdict, run_trial_set};

/// The thing a study runs on each ship.
#[derive(Debug, Clone, PartialEq)]
pub enum StudySubject {
    /// One maneuver; its characteristics are [`characteristics_of`] it.
    Maneuver(Maneuver),
    /// The MSC.137 trials; the characteristics are [`Characteristic::TRIALS_MARGINS`].
    Trials,
}

impl From<Maneuver> for StudySubject {
    fn from(maneuver: Maneuver) -> Self {
        StudySubject::Maneuver(maneuver)
    }
}

/// Why a subject's run failed.
#[derive(Debug, Error)]
pub enum SubjectError {
    #[error(transparent)]
    Maneuver(#[from] ManeuverError),
    #[error(transparent)]
    Trials(#[from] TrialsError),
    /// The maneuver ran but did not complete its definition
    /// ([`crate::characteristics::completion`]): its characteristics are no values.
    #[error(transparent)]
    Incomplete(#[from] Incomplete),
}

impl SubjectError {
    /// The cause in a few words, the same for every run that fails the same way
    /// whatever its numbers: a study counts its failed runs by it.
    pub fn cause(&self) -> String {
        match self {
            SubjectError::Maneuver(e) => maneuver_cause(e).to_owned(),
            SubjectError::Trials(TrialsError::NoSpeed) => "no test speed".to_owned(),
            SubjectError::Trials(TrialsError::Run { trial, source }) => {
                format!("the {trial}: {}", maneuver_cause(source))
            }
            SubjectError::Incomplete(incomplete) => incomplete.cause(),
        }
    }
}

/// A maneuver's failure in a few words: the self-propulsion point's two ways of
/// failing by name, the rest by [`ManeuverError::cause`].
fn maneuver_cause(error: &ManeuverError) -> &'static str {
    match error {
        ManeuverError::SelfPropulsion(SelfPropulsionError::NoRate { .. }) => {
            "no propeller rate balances the resistance"
        }
        ManeuverError::SelfPropulsion(SelfPropulsionError::NoSteam { .. }) => {
            "the turbine cannot deliver the propeller torque"
        }
        other => other.cause().name(),
    }
}

/// One run of a subject on one ship.
#[derive(Debug, Clone)]
pub struct SubjectRun {
    /// Every characteristic of the subject, in [`StudySubject::characteristics`]
    /// order, in its catalogue unit; None where the run does not reach it or it is not
    /// finite.
    pub values: Vec<Option<f64>>,
    /// The maneuver's run (its history gives a track); None for the trials.
    pub run: Option<ManeuverRun>,
    /// The trials' verdicts, in [`Criterion::ALL`] order; empty for a maneuver.
    pub verdicts: Vec<Verdict>,
}

impl StudySubject {
    /// The characteristics the subject reports, in catalogue order; empty for a
    /// schedule of orders.
    pub fn characteristics(&self) -> Vec<Characteristic> {
        match self {
            StudySubject::Maneuver(maneuver) => characteristics_of(maneuver),
            StudySubject::Trials => Characteristic::TRIALS_MARGINS.to_vec(),
        }
    }

    /// The criteria judged on each run: MSC.137's for the trials, none for a maneuver.
    pub fn criteria(&self) -> Vec<Criterion> {
        match self {
            StudySubject::Maneuver(_) => Vec::new(),
            StudySubject::Trials => Criterion::ALL.to_vec(),
        }
    }

    /// The maneuver, if the subject is one.
    pub fn maneuver(&self) -> Option<&Maneuver> {
        match self {
            StudySubject::Maneuver(maneuver) => Some(maneuver),
            StudySubject::Trials => None,
        }
    }

    /// In words, for messages: "a zigzag", ..., "the MSC.137 trials".
    pub fn kind(&self) -> &'static str {
        match self {
            StudySubject::Maneuver(maneuver) => match maneuver {
                Maneuver::Zigzag(_) => "a zigzag",
                Maneuver::Turning(_) => "a turning circle",
                Maneuver::Crashback(_) => "a crashback",
                Maneuver::InitialTurning(_) => "an initial turning test",
                Maneuver::Spiral(_) => "a direct spiral",
                Maneuver::ReverseSpiral(_) => "a reverse spiral",
                Maneuver::Pullout(_) => "a pull-out",
                Maneuver::Orders(_) => "a schedule of orders",
            },
            StudySubject::Trials => "the MSC.137 trials",
        }
    }

    /// Runs the subject on `ship` at its approach speed in `condition` and reads
    /// every characteristic.
    pub fn run(&self, ship: &Ship, condition: Condition) -> Result<SubjectRun, SubjectError> {
        let offered = self.characteristics();
        match self {
            StudySubject::Maneuver(maneuver) => {
                let setup = RunSetup::new(ship, condition, maneuver.clone());
                let run = simulate(ship, &setup)?;
                completion(&run)?;
                let values = Characteristics::of(&run);
                Ok(SubjectRun {
                    values: offered
                        .iter()
                        .map(|c| values.get(*c).filter(|v| v.is_finite()))
                        .collect(),
                    run: Some(run),
                    verdicts: Vec::new(),
                })
            }
            StudySubject::Trials => {
                let report =
                    run_trial_set(ship, condition, ship.approach_speed_m_s, &Trial::CRITERIA)?;
                // A study counts the ship as failed by its first failed trial's cause.
                if let Some(failure) = report.first_failure() {
                    return Err(failure.into());
                }
                let values = offered
                    .iter()
                    .map(|c| {
                        let criterion = Criterion::of_margin(*c)?;
                        report.verdict(criterion)?.margin.filter(|m| m.is_finite())
                    })
                    .collect();
                Ok(SubjectRun {
                    values,
                    run: None,
                    verdicts: report.verdicts,
                })
            }
        }
    }
}
