//! The tanker's crashbacks show the three features of Sect. 3.2.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::tanker;
use quadrant::characteristics::Characteristics;
use quadrant::characteristics::crashback::CrashbackCharacteristics;
use quadrant::characteristics::turning::TurningCharacteristics;
use quadrant::condition::Condition;
use quadrant::maneuver::crashback::Crashback;
use quadrant::maneuver::turning::Turning;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::model::ship::Ship;

fn crashback(ship: &Ship, rudder_deg: f64) -> CrashbackCharacteristics {
    let maneuver = Maneuver::Crashback(Crashback {
        rudder_angle_rad: rudder_deg.to_radians(),
    });
    let run = simulate(ship, &RunSetup::new(ship, Condition::Csrs, maneuver)).unwrap();
    match Characteristics::of(&run) {
        Characteristics::Crashback(c) => c,
        other => panic!("not a crashback: {other:?}"),
    }
}

#[test]
fn tanker_crashback_features() {
    let ship = tanker();
    let straight = crashback(&ship, 0.0);
    let hard_starboard = crashback(&ship, -35.0);
    let stop = straight.stop_time_s.unwrap();
    let stop_rudder = hard_starboard.stop_time_s.unwrap();
    let reach = straight.head_reach_m.unwrap();
    let reach_rudder = hard_starboard.head_reach_m.unwrap();

    // A long stop: many minutes and a couple of kilometres from 15 kn.
    assert!((600.0..1200.0).contains(&stop), "stop time {stop}");
    assert!((1500.0..2500.0).contains(&reach), "head reach {reach}");
    // First: with the rudder amidships it turns to starboard (the reversed single
    // screw's side force Y_PT-, N_PT-).
    assert!(straight.lateral_deviation_m.unwrap() > 300.0);
    assert!(straight.heading_change_rad.unwrap() > 45f64.to_radians());
    // Second: hard starboard rudder hardly changes the stop time ...
    assert!(
        (stop_rudder - stop).abs() < 0.1 * stop,
        "{stop} vs {stop_rudder}"
    );
    // ... but markedly shortens the head reach.
    assert!(reach_rudder < 0.8 * reach, "{reach} vs {reach_rudder}");
    // The track is longer than the straight-line reach.
    assert!(straight.track_reach_m.unwrap() > reach);

    // Third: a hard-starboard turning circle at full ahead has a shorter advance than either.
    let turn = Maneuver::Turning(Turning {
        rudder_angle_rad: (-35f64).to_radians(),
    });
    let run = simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, turn)).unwrap();
    let Characteristics::Turning(TurningCharacteristics { advance_m, .. }) =
        Characteristics::of(&run)
    else {
        panic!("not a turning circle");
    };
    let advance = advance_m.unwrap();
    assert!(
        advance < reach_rudder && advance < reach,
        "advance {advance}"
    );
}

#[test]
fn crashback_reverses_the_shaft_and_stops_at_u_zero() {
    let ship = tanker();
    let maneuver = Maneuver::Crashback(Crashback {
        rudder_angle_rad: 0.0,
    });
    let run = simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, maneuver)).unwrap();
    let last = run.history.last().unwrap();
    assert!(
        last.state.u_m_s.abs() < 1e-6,
        "u at the end {}",
        last.state.u_m_s
    );
    assert!(last.state.shaft_rate_rps < 0.0, "the shaft turns astern");
    assert_eq!(last.steam_fraction, Some(-1.0));
    // The steam reached full astern 27 s after the order, linearly: every sample on
    // the ramp lies on the line, and the ramp's end is a sample of its own.
    let q0 = run.approach.steam_fraction;
    let on_ramp: Vec<_> = run
        .history
        .samples
        .iter()
        .filter(|s| s.time_s <= 27.0)
        .collect();
    assert!(on_ramp.len() >= 5, "{} samples on the ramp", on_ramp.len());
    for s in &on_ramp {
        let expected = q0 + (-1.0 - q0) * s.time_s / 27.0;
        let steam = s.steam_fraction.unwrap();
        assert!(
            (steam - expected).abs() < 1e-12,
            "t = {}: {steam}",
            s.time_s
        );
    }
    assert_eq!(on_ramp.last().map(|s| s.time_s), Some(27.0));
    assert!(
        run.history
            .samples
            .iter()
            .filter(|s| s.time_s > 27.0)
            .all(|s| s.steam_fraction == Some(-1.0))
    );
}

#[test]
fn crashback_needs_a_steam_condition() {
    let ship = tanker();
    let maneuver = Maneuver::Crashback(Crashback {
        rudder_angle_rad: 0.0,
    });
    let message = simulate(&ship, &RunSetup::new(&ship, Condition::Cprm, maneuver))
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(message.contains("csrs"), "{message}");
}
