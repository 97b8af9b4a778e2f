//! Maneuver characteristics (MODEL.md §6): Table 4 for zigzags, Table 5 for turning
//! circles, and the stopping figures of a crashback. Computed from a run's history
//! with crossings located on its interpolant. Values are SI; [`Characteristics::columns`]
//! gives them in the paper's units under the reference tables' column names.

pub mod crashback;
pub mod turning;
pub mod zigzag;

use crate::maneuver::{Maneuver, ManeuverRun};

/// A named value in the paper's units; None where the run does not reach it.
pub type Column = (&'static str, Option<f64>);

#[derive(Debug, Clone, PartialEq)]
pub enum Characteristics {
    Zigzag(zigzag::ZigzagCharacteristics),
    Turning(turning::TurningCharacteristics),
    Crashback(crashback::CrashbackCharacteristics),
    /// A schedule of orders has no standard characteristics.
    None,
}

impl Characteristics {
    pub fn of(run: &ManeuverRun) -> Self {
        match &run.setup.maneuver {
            Maneuver::Zigzag(z) => {
                Characteristics::Zigzag(zigzag::ZigzagCharacteristics::of(&run.history, z))
            }
            Maneuver::Turning(t) => Characteristics::Turning(turning::TurningCharacteristics::of(
                &run.history,
                t,
                run.setup.approach_speed_m_s,
            )),
            Maneuver::Crashback(_) => {
                Characteristics::Crashback(crashback::CrashbackCharacteristics::of(&run.history))
            }
            Maneuver::Orders(_) => Characteristics::None,
        }
    }

    pub fn columns(&self) -> Vec<Column> {
        match self {
            Characteristics::Zigzag(z) => z.columns(),
            Characteristics::Turning(t) => t.columns(),
            Characteristics::Crashback(c) => c.columns(),
            Characteristics::None => Vec::new(),
        }
    }
}

/// Offset past a located root before searching for the next one, so that the same
/// root is not found twice.
pub(crate) const PAST_ROOT_S: f64 = 1e-3;
