//! Shared by the figure builders' tests: the bundled tanker and hand-made runs.

use crate::condition::Condition;
use crate::maneuver::turning::Turning;
use crate::maneuver::{Maneuver, ManeuverRun, RunSetup};
use crate::model::forces::ForceBreakdown;
use crate::model::motion::{STATE_LEN, ShipState};
use crate::model::ship::Ship;
use crate::self_propulsion::SelfPropulsionPoint;
use crate::ship::file::ShipFile;
use crate::ship::io::load_ship_file;
use crate::simulation::history::{History, Sample};

pub fn tanker_file() -> ShipFile {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml");
    match load_ship_file(&path) {
        Ok(file) => file,
        Err(e) => panic!("{e}"),
    }
}

pub fn tanker() -> Ship {
    Ship::from_file(&tanker_file())
}

/// A run whose samples at t = 0, 1, ... are the given states (rates zero, so the
/// history's Hermite interpolation holds each sample's value near it).
pub fn run_of_states(ship: &Ship, states: &[ShipState]) -> ManeuverRun {
    let samples = states
        .iter()
        .enumerate()
        .map(|(i, state)| Sample {
            time_s: i as f64,
            state: *state,
            rate: [0.0; STATE_LEN],
            rudder_angle_rad: 0.0,
            steam_fraction: None,
            engine_torque_n_m: 0.0,
            forces: ForceBreakdown::default(),
            track_m: 0.0,
        })
        .collect();
    ManeuverRun {
        setup: RunSetup::new(
            ship,
            Condition::Cprm,
            Maneuver::Turning(Turning {
                rudder_angle_rad: 0.0,
            }),
        ),
        approach: SelfPropulsionPoint {
            speed_m_s: ship.approach_speed_m_s,
            shaft_rate_rps: 0.0,
            thrust_n: 0.0,
            propeller_torque_n_m: 0.0,
            steam_fraction: 0.0,
            power_fraction: 0.0,
            power_fraction_of_one_turbine: 0.0,
        },
        history: History { samples },
        length_m: ship.hull.length_m,
        steps: Vec::new(),
    }
}
