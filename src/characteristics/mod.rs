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

/// The column names a maneuver's characteristics offer, in [`Characteristics::columns`]
/// order; empty for a schedule of orders.
pub fn column_names(maneuver: &Maneuver) -> Vec<&'static str> {
    let empty = match maneuver {
        Maneuver::Zigzag(_) => Characteristics::Zigzag(Default::default()),
        Maneuver::Turning(_) => Characteristics::Turning(Default::default()),
        Maneuver::Crashback(_) => Characteristics::Crashback(Default::default()),
        Maneuver::Orders(_) => Characteristics::None,
    };
    empty.columns().into_iter().map(|(name, _)| name).collect()
}

/// A column's name in words with its unit, for titles and axes, e.g.
/// "tactical diameter (m)"; None for an unknown column.
pub fn column_title(name: &str) -> Option<&'static str> {
    Some(match name {
        "T_a_s" => "time to first execute T_a (s)",
        "T_b1_s" => "first execute to first check T_b1 (s)",
        "T_c_s" => "first check to zero heading T_c (s)",
        "T_r_s" => "reach time T_r (s)",
        "T_b2_s" => "second execute to second check T_b2 (s)",
        "T_s" => "zigzag period T (s)",
        "alpha_01_deg" => "first overshoot alpha_01 (deg)",
        "alpha_02_deg" => "second overshoot alpha_02 (deg)",
        "y0_max_m" => "largest lateral deviation y0_max (m)",
        "r_max1_deg_s" => "largest yaw rate to first check r_max1 (deg/s)",
        "r_max2_deg_s" => "largest yaw rate to second check r_max2 (deg/s)",
        "advance_m" => "advance (m)",
        "transfer_m" => "transfer (m)",
        "max_advance_m" => "maximum advance (m)",
        "tactical_diameter_m" => "tactical diameter (m)",
        "t90_s" => "time to 90 deg heading (s)",
        "t180_s" => "time to 180 deg heading (s)",
        "max_transfer_m" => "maximum transfer (m)",
        "R_steady_m" => "steady turning radius (m)",
        "beta_steady_deg" => "steady drift angle (deg)",
        "r_steady_deg_s" => "steady yaw rate (deg/s)",
        "U_steady_kn" => "steady speed (kn)",
        "U_over_U0" => "steady speed over approach speed (-)",
        "stop_time_s" => "stop time (s)",
        "head_reach_m" => "head reach (m)",
        "lateral_deviation_m" => "lateral deviation at the stop (m)",
        "heading_change_deg" => "heading change at the stop (deg)",
        "track_reach_m" => "track reach (m)",
        _ => return None,
    })
}

/// Offset past a located root before searching for the next one, so that the same
/// root is not found twice.
pub(crate) const PAST_ROOT_S: f64 = 1e-3;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_column_of_every_maneuver_has_a_title() {
        for spec in ["zigzag:20/20", "turning:-35", "crashback:0"] {
            let maneuver = match Maneuver::parse(spec) {
                Ok(m) => m,
                Err(e) => panic!("{e}"),
            };
            let names = column_names(&maneuver);
            assert!(names.len() >= 5, "{spec}: {names:?}");
            for name in names {
                assert!(column_title(name).is_some(), "{spec}: {name} has no title");
            }
        }
        let turning = Maneuver::parse("turning:-35").unwrap();
        assert_eq!(column_names(&turning)[3], "tactical_diameter_m");
        assert_eq!(
            column_title("alpha_01_deg"),
            Some("first overshoot alpha_01 (deg)")
        );
        assert_eq!(column_title("nonsense"), None);
    }
}
