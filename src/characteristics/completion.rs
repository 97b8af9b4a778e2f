//! Whether a run completed its maneuver's own definition, so that its characteristics
//! are values of that maneuver. A study (a Monte Carlo sample, a sensitivity side)
//! counts a run that did not as a failure by cause, never as a value: a zigzag whose
//! ship went round in a loop has a first "overshoot" of 240 deg, which is no overshoot.
//!
//! - Zigzag (Table 4): each of the three swings its characteristics need (up to the
//!   third check, for the period) starts at an execute and is checked (r = 0) within
//!   the run, before the ship has turned through 180 deg from the approach course. A
//!   swing checked only beyond that has turned the ship round: it went into a loop.
//! - Turning circle (Table 5): the heading passes the marks 90, 180 and 360 deg.
//! - Initial turning (MSC.137 5.3.1.2): the heading reaches the maneuver's angle.
//! - Crashback: the ship stops (u reaches 0).
//! - Spirals and the pull-out hold each step until it is steady or its time is up
//!   (`maneuver::steady`); their characteristics say themselves what a run reached. A
//!   schedule of orders has no definition to complete.

use std::f64::consts::PI;

use thiserror::Error;

use super::PAST_ROOT_S;
use crate::maneuver::zigzag::Zigzag;
use crate::maneuver::{Maneuver, ManeuverRun};
use crate::simulation::history::{Component, History};

/// The swings of a zigzag that Table 4's characteristics need (the period ends at the
/// third check).
const ZIGZAG_SWINGS: usize = 3;
/// The turning circle's heading marks, in degrees (advance and T_90, tactical diameter
/// and T_180, the largest transfer and the steady turn).
const TURNING_MARKS_DEG: [f64; 3] = [90.0, 180.0, 360.0];

/// How a run fell short of its maneuver's definition.
#[derive(Debug, Error, Clone, Copy, PartialEq)]
pub enum Incomplete {
    /// Swing `swing` (1 the first) turned the ship through 180 deg before r = 0.
    #[error("went into a loop: the helm could not check the swing")]
    Loop { swing: usize },
    /// Swing `swing` was still going when the run ended.
    #[error("the swing was not checked within the run")]
    Unchecked { swing: usize },
    /// The heading never reached execute `execute` (1 the first): the rudder could not
    /// turn the ship by psi_s, or bring it back through the base course.
    #[error("the heading never reached the execute heading")]
    NoExecute { execute: usize },
    /// A turn that never passed heading mark `mark_deg`.
    #[error("the turn never reached its {mark_deg} deg heading mark")]
    MarkNotReached { mark_deg: f64 },
    /// A crashback in which u never reached 0.
    #[error("the ship never stopped")]
    NotStopped,
}

impl Incomplete {
    /// The cause in a few words, the same for every run that falls short the same
    /// way (for counting by cause); [`std::fmt::Display`] says the same.
    pub fn cause(&self) -> String {
        self.to_string()
    }
}

/// Ok if `run` completed its maneuver's definition (the module's list).
pub fn completion(run: &ManeuverRun) -> Result<(), Incomplete> {
    let history = &run.history;
    match &run.setup.maneuver {
        Maneuver::Zigzag(zigzag) => zigzag_completion(history, zigzag),
        Maneuver::Turning(turning) if turning.rudder_angle_rad != 0.0 => {
            let turn = -turning.rudder_angle_rad.signum();
            for mark_deg in TURNING_MARKS_DEG {
                if history
                    .crossing(Component::Psi, turn * mark_deg.to_radians(), 0.0)
                    .is_none()
                {
                    return Err(Incomplete::MarkNotReached { mark_deg });
                }
            }
            Ok(())
        }
        Maneuver::InitialTurning(turning) => history
            .crossing(Component::Psi, turning.final_heading_rad(), 0.0)
            .map(|_| ())
            .ok_or(Incomplete::MarkNotReached {
                mark_deg: turning.heading_change_rad.to_degrees(),
            }),
        Maneuver::Crashback(_) => history
            .crossing(Component::U, 0.0, 0.0)
            .map(|_| ())
            .ok_or(Incomplete::NotStopped),
        Maneuver::Turning(_)
        | Maneuver::Spiral(_)
        | Maneuver::ReverseSpiral(_)
        | Maneuver::Pullout(_)
        | Maneuver::Orders(_) => Ok(()),
    }
}

/// The zigzag's swings, as [`super::zigzag::ZigzagCharacteristics::of`] finds them:
/// execute k at psi = +-psi_s after check k - 1, check k at the next r = 0.
fn zigzag_completion(history: &History, zigzag: &Zigzag) -> Result<(), Incomplete> {
    let mut side = zigzag.first_side();
    let mut after_s = 0.0;
    for swing in 1..=ZIGZAG_SWINGS {
        let execute = history
            .crossing(Component::Psi, side * zigzag.heading_switch_rad, after_s)
            .ok_or(Incomplete::NoExecute { execute: swing })?;
        let check = history.crossing(Component::R, 0.0, execute + PAST_ROOT_S);
        // The heading peaks at the check; unchecked, it peaks by the run's end.
        let end_s = check.unwrap_or_else(|| history.duration_s());
        let turned = history
            .max_abs(Component::Psi, execute, end_s)
            .unwrap_or(0.0);
        if turned >= PI {
            return Err(Incomplete::Loop { swing });
        }
        after_s = check.ok_or(Incomplete::Unchecked { swing })?;
        side = -side;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::condition::Condition;
    use crate::maneuver::{RunSetup, simulate};
    use crate::model::ship::Ship;

    fn run_of(file: &crate::ship::file::ShipFile, spec: &str) -> ManeuverRun {
        let ship = Ship::from_file(file);
        let maneuver = Maneuver::parse(spec).unwrap_or_else(|e| panic!("{e}"));
        let setup = RunSetup::new(&ship, Condition::Csrs, maneuver);
        simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"))
    }

    fn tanker() -> crate::ship::file::ShipFile {
        crate::ship::io::bundled_tanker().unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn the_tankers_maneuvers_complete() {
        let file = tanker();
        for spec in ["zigzag:20/20", "zigzag:10/10", "turning:-35", "crashback:0"] {
            assert_eq!(completion(&run_of(&file, spec)), Ok(()), "{spec}");
        }
    }

    #[test]
    fn a_ship_that_cannot_check_its_swing_goes_into_a_loop() {
        // With 12 % of its rudder area the tanker checks its first swing only after
        // turning through more than 180 deg; with 10 % never.
        let mut file = tanker();
        file.rudder.A_R_m2 *= 0.1;
        let run = run_of(&file, "zigzag:20/20");
        assert_eq!(completion(&run), Err(Incomplete::Loop { swing: 1 }));
        file.rudder.A_R_m2 = tanker().rudder.A_R_m2 * 0.12;
        let run = run_of(&file, "zigzag:20/20");
        assert_eq!(completion(&run), Err(Incomplete::Loop { swing: 1 }));
        assert_eq!(
            Incomplete::Loop { swing: 1 }.cause(),
            "went into a loop: the helm could not check the swing"
        );
        // The characteristics alone would call it an overshoot of 171 deg.
        let values = crate::characteristics::Characteristics::of(&run);
        let overshoot = values.get(crate::characteristics::Characteristic::FirstOvershoot);
        assert!(
            overshoot.is_some_and(|o| (o - 170.6).abs() < 0.5),
            "{overshoot:?}"
        );
        // With 13 % it checks the swing at 129 deg: an overshoot of 109 deg, complete.
        file.rudder.A_R_m2 = tanker().rudder.A_R_m2 * 0.13;
        let run = run_of(&file, "zigzag:20/20");
        assert_eq!(completion(&run), Ok(()));
        let values = crate::characteristics::Characteristics::of(&run);
        let overshoot = values.get(crate::characteristics::Characteristic::FirstOvershoot);
        assert!(
            overshoot.is_some_and(|o| (o - 109.3).abs() < 0.5),
            "{overshoot:?}"
        );
    }
}
