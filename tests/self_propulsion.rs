//! Self-propulsion points of the tanker at 15 kn (docs/model.md §12).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::{assert_close, tanker};
use quadrant::condition::Condition;
use quadrant::model::Velocity;
use quadrant::model::forces::{ForceInputs, evaluate};
use quadrant::model::motion::{Controls, ShaftDrive, ShipState, derivative};
use quadrant::self_propulsion::self_propulsion_point;
use quadrant::units::{knots_to_m_s, rps_to_rpm};

#[test]
fn ship_condition_matches_the_paper() {
    let ship = tanker();
    let point = self_propulsion_point(&ship, Condition::Csrs, knots_to_m_s(15.0)).unwrap();
    assert_close(rps_to_rpm(point.shaft_rate_rps), 85.8, 0.1, "n (RPM)");
    assert_close(point.steam_fraction, 0.79, 0.01, "q*");
    assert_close(point.power_fraction, 0.76, 0.01, "power fraction");
    // CPRS shares the ship's resistance and wake, so the same rate.
    let cprs = self_propulsion_point(&ship, Condition::Cprs, knots_to_m_s(15.0)).unwrap();
    assert_close(
        cprs.shaft_rate_rps,
        point.shaft_rate_rps,
        1e-12,
        "CPRS rate",
    );
}

#[test]
fn model_condition_gives_99_1_rpm() {
    let ship = tanker();
    let point = self_propulsion_point(&ship, Condition::Cprm, knots_to_m_s(15.0)).unwrap();
    assert_close(rps_to_rpm(point.shaft_rate_rps), 99.1, 0.1, "n (RPM)");
}

#[test]
fn thrust_balances_resistance_and_the_shaft_is_in_equilibrium() {
    let ship = tanker();
    let speed = knots_to_m_s(15.0);
    let point = self_propulsion_point(&ship, Condition::Csrs, speed).unwrap();
    let forces = evaluate(
        &ship,
        Condition::Csrs.scale(),
        &ForceInputs {
            velocity: Velocity {
                u_m_s: speed,
                v_m_s: 0.0,
                r_rad_s: 0.0,
            },
            shaft_rate_rps: point.shaft_rate_rps,
            rudder_angle_rad: 0.0,
        },
    );
    // (1 - t) T = R_T.
    assert_close(
        (1.0 - 0.191) * forces.propeller_state.thrust_n,
        -forces.resistance.x_n,
        1e-3,
        "X balance",
    );
    // Steady straight motion at the point: every acceleration vanishes, Eqs. (4)-(7).
    let state = ShipState {
        u_m_s: speed,
        shaft_rate_rps: point.shaft_rate_rps,
        ..ShipState::default()
    };
    let controls = Controls {
        rudder_angle_rad: 0.0,
        shaft: ShaftDrive::Steam {
            steam_fraction: point.steam_fraction,
        },
    };
    let d = derivative(&ship, Condition::Csrs.scale(), &state, &controls);
    assert_close(d.rate[3], 0.0, 1e-12, "u'");
    assert_close(d.rate[6], 0.0, 1e-12, "n'");
    // The single screw's side force (Y_PT+ = -0.03) makes a small sway and yaw
    // acceleration even on a straight course.
    assert!(d.rate[4] < 0.0 && d.rate[4] > -1e-3, "v' {}", d.rate[4]);
}

#[test]
fn zero_speed_needs_no_thrust() {
    let ship = tanker();
    let point = self_propulsion_point(&ship, Condition::Csrs, 0.0).unwrap();
    assert_eq!(point.shaft_rate_rps, 0.0);
    assert_eq!(point.thrust_n, 0.0);
}
