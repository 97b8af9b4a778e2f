//! The model in all four quadrants: finite forces for every finite state, and the
//! port-starboard symmetry of a hull without propeller side force.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use proptest::prelude::*;
use quadrant::model::Velocity;
use quadrant::model::forces::{ForceBreakdown, ForceInputs, evaluate};
use quadrant::model::motion::{Controls, ShaftDrive, ShipState, derivative};
use quadrant::model::ship::{Scale, Ship};

fn symmetric_tanker() -> Ship {
    let mut file = common::tanker_file();
    file.propeller.Y_PT_plus = 0.0;
    file.propeller.N_PT_plus_bis = 0.0;
    file.propeller.Y_PT_minus = 0.0;
    file.propeller.N_PT_minus_bis = 0.0;
    Ship::from_file(&file)
}

fn inputs(u: f64, v: f64, r: f64, n: f64, delta_deg: f64) -> ForceInputs {
    ForceInputs {
        velocity: Velocity {
            u_m_s: u,
            v_m_s: v,
            r_rad_s: r,
        },
        shaft_rate_rps: n,
        rudder_angle_rad: delta_deg.to_radians(),
    }
}

/// Speeds from far astern to far ahead, with exact zeros often.
fn speed() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -12.0..12.0f64]
}

fn yaw_rate() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -0.05..0.05f64]
}

fn shaft_rate() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -2.5..2.5f64]
}

fn all_parts(b: &ForceBreakdown) -> [quadrant::model::Force3; 7] {
    [
        b.ideal_fluid,
        b.hull_lifting,
        b.cross_flow,
        b.resistance,
        b.propeller,
        b.rudder,
        b.total(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn forces_and_accelerations_are_finite(
        u in speed(), v in speed(), r in yaw_rate(), n in shaft_rate(),
        delta in -40.0..40.0f64, steam in -1.0..1.0f64, ship_scale in any::<bool>(),
    ) {
        let ship = common::tanker();
        let scale = if ship_scale { Scale::Ship } else { Scale::Model };
        let b = evaluate(&ship, scale, &inputs(u, v, r, n, delta));
        prop_assert!(b.is_finite(), "{b:?}");
        let state = ShipState { u_m_s: u, v_m_s: v, r_rad_s: r, shaft_rate_rps: n, ..ShipState::default() };
        let controls = Controls { rudder_angle_rad: delta.to_radians(), shaft: ShaftDrive::Steam { steam_fraction: steam } };
        let d = derivative(&ship, scale, &state, &controls);
        prop_assert!(d.rate.iter().all(|x| x.is_finite()), "{:?}", d.rate);
    }

    #[test]
    fn x_is_even_and_y_n_odd_under_mirroring(
        u in speed(), v in speed(), r in yaw_rate(), n in shaft_rate(), delta in -40.0..40.0f64,
    ) {
        let ship = symmetric_tanker();
        let there = evaluate(&ship, Scale::Ship, &inputs(u, v, r, n, delta));
        let mirrored = evaluate(&ship, Scale::Ship, &inputs(u, -v, -r, n, -delta));
        for (a, b) in all_parts(&there).iter().zip(all_parts(&mirrored)) {
            let scale = 1.0 + a.x_n.abs().max(a.y_n.abs()).max(a.n_n_m.abs() / 290.0);
            prop_assert!((a.x_n - b.x_n).abs() <= 1e-9 * scale, "X {} vs {}", a.x_n, b.x_n);
            prop_assert!((a.y_n + b.y_n).abs() <= 1e-9 * scale, "Y {} vs {}", a.y_n, b.y_n);
            prop_assert!((a.n_n_m + b.n_n_m).abs() <= 1e-9 * scale * 290.0, "N {} vs {}", a.n_n_m, b.n_n_m);
        }
    }
}

#[test]
fn special_states_are_finite() {
    let ship = common::tanker();
    for (u, v, r, n) in [
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 1.5),
        (0.0, 0.0, 0.0, -1.5),
        (5.0, 0.0, 0.0, 0.0),
        (-5.0, 0.0, 0.0, 0.0),
        (-5.0, 1.0, 0.01, 1.5),
        (0.0, 2.0, 0.0, 0.0),
        (0.0, 0.0, 0.02, 0.0),
    ] {
        for delta in [-40.0, 0.0, 40.0] {
            let b = evaluate(&ship, Scale::Ship, &inputs(u, v, r, n, delta));
            assert!(
                b.is_finite(),
                "u {u} v {v} r {r} n {n} delta {delta}: {b:?}"
            );
        }
    }
    let rest = evaluate(&ship, Scale::Ship, &inputs(0.0, 0.0, 0.0, 0.0, 0.0));
    assert_eq!(rest.total(), quadrant::model::Force3::ZERO);
}

#[test]
fn forces_oppose_motion_in_each_quadrant() {
    let ship = common::tanker();
    // Ahead and astern with the propeller stopped: resistance opposes surge.
    let ahead = evaluate(&ship, Scale::Ship, &inputs(5.0, 0.0, 0.0, 0.0, 0.0));
    let astern = evaluate(&ship, Scale::Ship, &inputs(-5.0, 0.0, 0.0, 0.0, 0.0));
    assert!(ahead.total().x_n < 0.0 && astern.total().x_n > 0.0);
    // Ship ahead, propeller astern (second quadrant): thrust astern.
    let braking = evaluate(&ship, Scale::Ship, &inputs(5.0, 0.0, 0.0, -1.0, 0.0));
    assert!(braking.propeller_state.thrust_n < 0.0);
    // Pure sway at zero speed: the cross flow resists it.
    let sway = evaluate(&ship, Scale::Ship, &inputs(0.0, 1.0, 0.0, 0.0, 0.0));
    assert!(sway.cross_flow.y_n < 0.0);
    assert_eq!(sway.hull_lifting.y_n, 0.0);
    // Yaw at zero speed: a resistive yaw moment.
    let yaw = evaluate(&ship, Scale::Ship, &inputs(0.0, 0.0, 0.01, 0.0, 0.0));
    assert!(yaw.cross_flow.n_n_m < 0.0);
}

#[test]
fn pure_drift_at_ninety_degrees_is_cross_flow_alone() {
    // docs/model.md §6: at beta = 90 deg the hull's Y' is a0 + a8/9 = 0.565.
    let ship = common::tanker();
    let speed = 2.0;
    let b = evaluate(&ship, Scale::Ship, &inputs(0.0, -speed, 0.0, 0.0, 0.0));
    let hull = b.hull_lifting + b.cross_flow + b.ideal_fluid;
    let factor = 0.5 * 1025.0 * speed * speed * ship.hull.length_m * ship.hull.draft_m;
    common::assert_close(
        hull.y_n / factor,
        0.207 + 3.218 / 9.0,
        1e-12,
        "Y' at beta = 90 deg",
    );
    assert_eq!(b.hull_lifting.y_n, 0.0);
    assert_eq!(
        b.ideal_fluid.n_n_m, 0.0,
        "no Munk moment without forward speed"
    );
}
