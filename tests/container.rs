//! The container carrier (ships/container.toml, estimated coefficients) behaves as the
//! paper reports in Sect. 3.3, measured against the tanker at its own conditions.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::{assert_close, tanker};
use quadrant::characteristics::Characteristics;
use quadrant::characteristics::crashback::CrashbackCharacteristics;
use quadrant::characteristics::turning::TurningCharacteristics;
use quadrant::characteristics::zigzag::ZigzagCharacteristics;
use quadrant::condition::Condition;
use quadrant::maneuver::crashback::Crashback;
use quadrant::maneuver::turning::Turning;
use quadrant::maneuver::zigzag::Zigzag;
use quadrant::maneuver::{Maneuver, ManeuverRun, RunSetup, simulate};
use quadrant::model::Velocity;
use quadrant::model::forces::{ForceInputs, evaluate};
use quadrant::model::ship::{Scale, Ship};
use quadrant::self_propulsion::self_propulsion_point;
use quadrant::ship::file::ShipFile;
use quadrant::ship::io::{BUNDLED_CONTAINER, BUNDLED_SHIPS, bundled_ship, load_ship_file};
use quadrant::simulation::history::Component;
use quadrant::units::{knots_to_m_s, rps_to_rpm};

fn container_file() -> ShipFile {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/container.toml");
    match load_ship_file(&path) {
        Ok(file) => file,
        Err(e) => panic!("{e}"),
    }
}

fn container() -> Ship {
    Ship::from_file(&container_file())
}

fn run(
    ship: &Ship,
    condition: Condition,
    maneuver: Maneuver,
    duration_s: Option<f64>,
) -> ManeuverRun {
    let mut setup = RunSetup::new(ship, condition, maneuver);
    setup.duration_s = duration_s;
    match simulate(ship, &setup) {
        Ok(run) => run,
        Err(e) => panic!("{}: {e}", ship.name),
    }
}

/// A hard turn long enough for a full circle and the steady state of both ships.
fn hard_turn(
    ship: &Ship,
    condition: Condition,
    rudder_deg: f64,
) -> (ManeuverRun, TurningCharacteristics) {
    let turning = Turning {
        rudder_angle_rad: rudder_deg.to_radians(),
    };
    let run = run(ship, condition, Maneuver::Turning(turning), Some(1500.0));
    let c = TurningCharacteristics::of(&run.history, &turning, run.setup.approach_speed_m_s);
    (run, c)
}

fn zigzag_20_20(ship: &Ship, condition: Condition) -> ZigzagCharacteristics {
    let zigzag = Zigzag {
        rudder_angle_rad: 20f64.to_radians(),
        heading_switch_rad: 20f64.to_radians(),
        port_first: false,
    };
    let run = run(ship, condition, Maneuver::Zigzag(zigzag), None);
    ZigzagCharacteristics::of(&run.history, &zigzag)
}

fn crashback(ship: &Ship, rudder_deg: f64) -> CrashbackCharacteristics {
    let maneuver = Maneuver::Crashback(Crashback {
        rudder_angle_rad: rudder_deg.to_radians(),
    });
    match Characteristics::of(&run(ship, Condition::Csrs, maneuver, None)) {
        Characteristics::Crashback(c) => c,
        other => panic!("not a crashback: {other:?}"),
    }
}

fn value(x: Option<f64>, what: &str) -> f64 {
    x.unwrap_or_else(|| panic!("no {what}"))
}

/// The last time |r| is more than 2 % away from the steady yaw rate: when the steady
/// turn is reached.
fn settling_time_s(run: &ManeuverRun, steady_yaw_rate_rad_s: f64) -> f64 {
    let steady = steady_yaw_rate_rad_s.abs();
    run.history
        .samples
        .iter()
        .filter(|s| (s.state.r_rad_s.abs() - steady).abs() > 0.02 * steady)
        .map(|s| s.time_s)
        .fold(0.0, f64::max)
}

/// y0 when |psi| first reaches 360 deg: the offset from the original track after one
/// full circle, as a fraction of the tactical diameter.
fn offset_after_full_circle(run: &ManeuverRun, c: &TurningCharacteristics) -> f64 {
    let sign = if c.steady_yaw_rate_rad_s.unwrap_or(0.0) < 0.0 {
        -1.0
    } else {
        1.0
    };
    let t360 = value(
        run.history
            .crossing(Component::Psi, sign * 2.0 * std::f64::consts::PI, 0.0),
        "full circle",
    );
    let y0 = value(run.history.value_at(Component::Y0, t360), "y0 at 360 deg");
    (y0 / value(c.tactical_diameter_m, "tactical diameter")).abs()
}

#[test]
fn the_file_is_estimated_twin_screw_and_bundled() {
    let file = container_file();
    assert!(file.estimated);
    let ship = Ship::from_file(&file);
    assert_eq!(ship.propeller.count, 2);
    assert!(ship.propeller.symmetric_pair);
    assert!(!ship.rudder.in_slipstream);
    assert_eq!(ship.approach_speed_m_s, knots_to_m_s(16.0));
    // The app's list of bundled ships names it as estimated, and it loads from there.
    assert!(
        BUNDLED_SHIPS
            .iter()
            .any(|(name, _)| *name == BUNDLED_CONTAINER)
    );
    assert!(BUNDLED_CONTAINER.contains("estimated"));
    match bundled_ship(BUNDLED_CONTAINER) {
        Some(Ok(bundled)) => assert_eq!(bundled, file),
        _ => panic!("the bundled container carrier does not load"),
    }
    // The tanker stays a single screw with measured coefficients.
    let t = tanker();
    assert!(!t.estimated && t.propeller.count == 1 && !t.propeller.symmetric_pair);
}

#[test]
fn a_symmetric_pair_and_a_rudder_outside_the_slipstream() {
    let ship = container();
    let at = |rps: f64, rudder_deg: f64| {
        let inputs = ForceInputs {
            velocity: Velocity {
                u_m_s: ship.approach_speed_m_s,
                v_m_s: -0.4,
                r_rad_s: 0.002,
            },
            shaft_rate_rps: rps,
            rudder_angle_rad: rudder_deg.to_radians(),
        };
        evaluate(&ship, Scale::Ship, &inputs)
    };
    for rps in [1.25, -1.0] {
        let f = at(rps, 20.0);
        // Two propellers: twice one propeller's thrust, no side force ahead or astern.
        assert!(f.propeller_state.thrust_n.abs() > 1e5);
        assert_close(
            f.propeller.x_n,
            2.0 * (1.0 - ship.thrust_deduction) * f.propeller_state.thrust_n,
            1e-6,
            "X_P",
        );
        assert_eq!((f.propeller.y_n, f.propeller.n_n_m), (0.0, 0.0));
        // A_RP = 0: the rudder sees the hull's wake only, whatever the propellers do.
        let (_, w_r) = ship.wake(Scale::Ship);
        assert_close(
            f.rudder_state.mean_axial_speed_m_s,
            (1.0 - w_r) * ship.approach_speed_m_s,
            1e-12,
            "ubar_R",
        );
        assert_eq!(f.rudder, at(0.5, 20.0).rudder);
    }
}

#[test]
fn self_propulsion_points_match_the_paper() {
    let ship = container();
    let speed = knots_to_m_s(16.0);
    let model = self_propulsion_point(&ship, Condition::Cprm, speed).expect("MSPP");
    assert_close(rps_to_rpm(model.shaft_rate_rps), 85.8, 0.5, "MSPP RPM");
    let full = self_propulsion_point(&ship, Condition::Csrs, speed).expect("SSPP");
    assert_close(rps_to_rpm(full.shaft_rate_rps), 74.7, 0.5, "SSPP RPM");
    // "30% rated power or 28% rated steam flux": the power of both shafts against one
    // turbine's rating, the steam per turbine (docs/container.md).
    assert_close(full.power_fraction_of_one_turbine, 0.30, 0.02, "SSPP power");
    assert_close(full.steam_fraction, 0.28, 0.01, "SSPP steam");
    assert_close(
        full.power_fraction,
        0.15,
        0.01,
        "SSPP power of the whole plant",
    );
    // Each shaft carries one propeller's torque: the twin-screw self-propulsion thrust is
    // half the single-screw thrust that the same resistance would need.
    let resistance = ship.resistance(Scale::Ship).resistance_n(
        speed,
        ship.mass_kg,
        ship.hull.length_m,
        ship.gravity_m_s2,
    );
    assert_close(
        2.0 * (1.0 - ship.thrust_deduction) * full.thrust_n,
        resistance,
        1e-3 * resistance,
        "thrust balance",
    );
    // For one shaft the two counts of power agree.
    let t = self_propulsion_point(&tanker(), Condition::Csrs, knots_to_m_s(15.0)).expect("tanker");
    assert_eq!(t.power_fraction, t.power_fraction_of_one_turbine);
}

#[test]
fn hard_turns_twice_the_radius_sooner_steady_symmetric_and_closing() {
    let tanker = tanker();
    let ship = container();
    for condition in [Condition::Cprm, Condition::Csrs] {
        let (tanker_run, t) = hard_turn(&tanker, condition, -35.0);
        let (run, c) = hard_turn(&ship, condition, -35.0);
        let radius = value(c.steady_radius_m, "container radius");
        let tanker_radius = value(t.steady_radius_m, "tanker radius");
        let ratio = radius / tanker_radius;
        assert!(
            (1.6..=2.6).contains(&ratio),
            "{condition}: radius {radius} / {tanker_radius} = {ratio}"
        );

        // The steady state comes much sooner (the tanker loses 60-70 % of its speed).
        let settle = settling_time_s(&run, value(c.steady_yaw_rate_rad_s, "r"));
        let tanker_settle = settling_time_s(&tanker_run, value(t.steady_yaw_rate_rad_s, "r"));
        assert!(
            settle < 0.7 * tanker_settle,
            "{condition}: settles at {settle} s vs {tanker_settle} s"
        );

        // Back almost on the original track after a full circle; the tanker is not.
        let offset = offset_after_full_circle(&run, &c);
        let tanker_offset = offset_after_full_circle(&tanker_run, &t);
        assert!(
            offset < 0.03,
            "{condition}: offset {offset} of the tactical diameter"
        );
        assert!(
            tanker_offset > 0.2,
            "{condition}: tanker offset {tanker_offset}"
        );

        // No bias to starboard: the port turn mirrors the starboard turn.
        let (_, port) = hard_turn(&ship, condition, 35.0);
        for (starboard, port, what) in [
            (c.steady_radius_m, port.steady_radius_m, "radius"),
            (c.advance_m, port.advance_m, "advance"),
            (
                c.tactical_diameter_m,
                port.tactical_diameter_m.map(|y| -y),
                "tactical diameter",
            ),
            (
                c.steady_drift_rad,
                port.steady_drift_rad.map(|b| -b),
                "drift",
            ),
        ] {
            let (s, p) = (value(starboard, what), value(port, what));
            assert_close(p, s, 1e-6 * s.abs(), what);
        }
        // The tanker's single screw does bias it: its port radius is over 5 % larger.
        let (_, tanker_port) = hard_turn(&tanker, condition, 35.0);
        assert!(value(tanker_port.steady_radius_m, "tanker port radius") > 1.05 * tanker_radius);
    }
}

#[test]
fn zigzag_overshoots_like_the_tanker() {
    let tanker = tanker();
    let ship = container();
    for condition in [Condition::Cprm, Condition::Csrs] {
        let t = zigzag_20_20(&tanker, condition);
        let c = zigzag_20_20(&ship, condition);
        for (ours, theirs, what) in [
            (c.overshoot1_rad, t.overshoot1_rad, "first overshoot"),
            (c.overshoot2_rad, t.overshoot2_rad, "second overshoot"),
        ] {
            let (ours, theirs) = (value(ours, what), value(theirs, what));
            assert!(
                (ours / theirs - 1.0).abs() <= 0.3,
                "{condition} {what}: {} deg vs the tanker's {} deg",
                ours.to_degrees(),
                theirs.to_degrees()
            );
        }
    }
}

#[test]
fn crashback_far_shorter_than_the_tanker_and_shortened_by_rudder() {
    let tanker_straight = crashback(&tanker(), 0.0);
    let ship = container();
    let straight = crashback(&ship, 0.0);
    let rudder = crashback(&ship, -35.0);
    let stop = value(straight.stop_time_s, "stop time");
    let reach = value(straight.head_reach_m, "head reach");
    let tanker_stop = value(tanker_straight.stop_time_s, "tanker stop time");
    let tanker_reach = value(tanker_straight.head_reach_m, "tanker head reach");
    assert!(
        stop < 0.5 * tanker_stop,
        "stop {stop} s vs the tanker's {tanker_stop} s"
    );
    assert!(
        reach < 0.7 * tanker_reach,
        "reach {reach} m vs the tanker's {tanker_reach} m"
    );
    // A symmetric pair stops straight with the rudder amidships.
    assert!(value(straight.lateral_deviation_m, "deviation").abs() < 1.0);
    // Rudder hard over during the crashback shortens both.
    assert!(value(rudder.stop_time_s, "stop time with rudder") < 0.95 * stop);
    assert!(value(rudder.head_reach_m, "head reach with rudder") < 0.9 * reach);
}

#[test]
fn hard_turn_advance_matches_the_crashback_head_reach() {
    let ship = container();
    let reach = value(crashback(&ship, 0.0).head_reach_m, "head reach");
    let (_, turn) = hard_turn(&ship, Condition::Csrs, -35.0);
    let advance = value(turn.advance_m, "advance");
    assert!(
        (advance / reach - 1.0).abs() <= 0.2,
        "advance {advance} m vs head reach {reach} m"
    );
    // In marked contrast to the tanker, whose turn advances half as far as it stops.
    let tanker = tanker();
    let tanker_reach = value(crashback(&tanker, 0.0).head_reach_m, "tanker head reach");
    let (_, tanker_turn) = hard_turn(&tanker, Condition::Csrs, -35.0);
    assert!(value(tanker_turn.advance_m, "tanker advance") < 0.6 * tanker_reach);
}
