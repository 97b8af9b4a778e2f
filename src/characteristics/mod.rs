//! Maneuver characteristics (defined in docs/model.md): Table 4 for zigzags, Table 5 for
//! turning circles, and the stopping figures of a crashback. Computed from a run's
//! history with crossings located on its interpolant. Values are SI;
//! [`Characteristics::values`] gives them in the paper's units, keyed by the
//! [`catalogue`].

pub mod catalogue;
pub mod completion;
pub mod crashback;
pub mod initial_turning;
pub mod pullout;
pub mod reverse_spiral;
pub mod spiral;
pub mod turning;
pub mod zigzag;

use crate::maneuver::{Maneuver, ManeuverRun};

pub use catalogue::Characteristic;
pub use completion::{Incomplete, completion};

/// A characteristic's value in the paper's units (its [`Characteristic::unit`]); None
/// where the run does not reach it.
pub type Value = (Characteristic, Option<f64>);

#[derive(Debug, Clone, PartialEq)]
pub enum Characteristics {
    Zigzag(zigzag::ZigzagCharacteristics),
    Turning(turning::TurningCharacteristics),
    Crashback(crashback::CrashbackCharacteristics),
    InitialTurning(initial_turning::InitialTurningCharacteristics),
    Spiral(spiral::SpiralResult),
    ReverseSpiral(reverse_spiral::ReverseSpiralResult),
    Pullout(pullout::PulloutResult),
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
            Maneuver::Crashback(_) => Characteristics::Crashback(
                crashback::CrashbackCharacteristics::of(&run.history, run.length_m),
            ),
            Maneuver::InitialTurning(t) => Characteristics::InitialTurning(
                initial_turning::InitialTurningCharacteristics::of(&run.history, t, run.length_m),
            ),
            Maneuver::Spiral(s) => Characteristics::Spiral(spiral::SpiralResult::of(
                &run.history,
                &run.steps,
                s,
                run.length_m,
            )),
            Maneuver::ReverseSpiral(_) => {
                let ship_time_s = run.length_m / run.setup.approach_speed_m_s.abs().max(1e-3);
                Characteristics::ReverseSpiral(reverse_spiral::ReverseSpiralResult::of(
                    &run.history,
                    &run.steps,
                    run.length_m,
                    ship_time_s,
                ))
            }
            Maneuver::Pullout(_) => Characteristics::Pullout(pullout::PulloutResult::of(
                &run.history,
                &run.steps,
                run.length_m,
            )),
            Maneuver::Orders(_) => Characteristics::None,
        }
    }

    pub fn values(&self) -> Vec<Value> {
        match self {
            Characteristics::Zigzag(z) => z.values(),
            Characteristics::Turning(t) => t.values(),
            Characteristics::Crashback(c) => c.values(),
            Characteristics::InitialTurning(t) => t.values(),
            Characteristics::Spiral(s) => s.values(),
            Characteristics::ReverseSpiral(s) => s.values(),
            Characteristics::Pullout(p) => p.values(),
            Characteristics::None => Vec::new(),
        }
    }

    /// The value of one characteristic, if this maneuver reports it and reaches it.
    pub fn get(&self, characteristic: Characteristic) -> Option<f64> {
        self.values()
            .into_iter()
            .find(|(c, _)| *c == characteristic)
            .and_then(|(_, v)| v)
    }
}

/// What a run reports, keyed as `quadrant run --json` and the Python package give it:
/// its characteristics in the paper's units, or for a schedule of orders (which has
/// none) where it ended (time, position, heading in degrees, speed in knots, RPM).
pub fn report(run: &ManeuverRun) -> Vec<(&'static str, Option<f64>)> {
    use crate::units::{m_s_to_knots, rad_to_deg, rps_to_rpm};
    let columns: Vec<(&'static str, Option<f64>)> = Characteristics::of(run)
        .values()
        .into_iter()
        .map(|(c, value)| (c.key(), value))
        .collect();
    match run.history.last() {
        Some(last) if columns.is_empty() => {
            let s = &last.state;
            vec![
                ("t_s", Some(last.time_s)),
                ("x0_m", Some(s.x0_m)),
                ("y0_m", Some(s.y0_m)),
                ("psi_deg", Some(rad_to_deg(s.psi_rad))),
                ("U_kn", Some(m_s_to_knots(s.speed_m_s()))),
                ("n_rpm", Some(rps_to_rpm(s.shaft_rate_rps))),
            ]
        }
        _ => columns,
    }
}

/// The characteristics a maneuver reports, in [`Characteristics::values`] order; empty
/// for a schedule of orders.
pub fn characteristics_of(maneuver: &Maneuver) -> Vec<Characteristic> {
    let empty = match maneuver {
        Maneuver::Zigzag(_) => Characteristics::Zigzag(Default::default()),
        Maneuver::Turning(_) => Characteristics::Turning(Default::default()),
        Maneuver::Crashback(_) => Characteristics::Crashback(Default::default()),
        Maneuver::InitialTurning(_) => Characteristics::InitialTurning(Default::default()),
        Maneuver::Spiral(_) => Characteristics::Spiral(Default::default()),
        Maneuver::ReverseSpiral(_) => Characteristics::ReverseSpiral(Default::default()),
        Maneuver::Pullout(_) => Characteristics::Pullout(Default::default()),
        Maneuver::Orders(_) => Characteristics::None,
    };
    empty.values().into_iter().map(|(c, _)| c).collect()
}

/// Offset past a located root before searching for the next one, so that the same
/// root is not found twice.
pub(crate) const PAST_ROOT_S: f64 = 1e-3;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_maneuver_reports_its_tables_columns() {
        let of = |spec: &str| match Maneuver::parse(spec) {
            Ok(m) => characteristics_of(&m),
            Err(e) => panic!("{e}"),
        };
        let zigzag = of("zigzag:20/20");
        assert_eq!(zigzag.len(), 11);
        assert_eq!(zigzag[6], Characteristic::FirstOvershoot);
        let turning = of("turning:-35");
        assert_eq!(turning.len(), 12);
        assert_eq!(turning[3], Characteristic::TacticalDiameter);
        let crashback = of("crashback:0");
        assert_eq!(crashback.len(), 7);
        assert_eq!(crashback[1], Characteristic::HeadReach);
        assert_eq!(crashback[6], Characteristic::TrackReachOverLength);
        let initial = of("initial-turning:10");
        assert_eq!(initial[2], Characteristic::InitialTurningTrackOverLength);
        let spiral = of("spiral:25");
        assert_eq!(spiral.len(), 4);
        let reverse = of("reverse-spiral:0.6");
        let pullout = of("pullout:20");
        assert_eq!(pullout.len(), 4);
        // Together with the trials' margins they are the whole catalogue, in its order.
        let all: Vec<_> = [
            zigzag,
            turning,
            crashback,
            initial,
            spiral,
            reverse,
            pullout,
            Characteristic::TRIALS_MARGINS.to_vec(),
        ]
        .concat();
        assert_eq!(all, Characteristic::ALL.to_vec());
    }
}
