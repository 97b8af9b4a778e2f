//! Playback: the arrows at sampled instants of a zigzag and a crashback add up to the
//! total force, each at its centre of action N / Y; the pivot point of a steady turn.

mod common;

use common::assert_close;
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, ManeuverRun, RunSetup, simulate};
use quadrant::model::Force3;
use quadrant::playback::{
    ActionPoint, LargestForces, Mechanism, Significance, force_arrows, instant_at, pivot_point_m,
};

fn run(spec: &str, duration_s: Option<f64>) -> ManeuverRun {
    let ship = common::tanker();
    let maneuver = Maneuver::parse(spec).unwrap_or_else(|e| panic!("{e}"));
    let mut setup = RunSetup::new(&ship, Condition::Csrs, maneuver);
    setup.duration_s = duration_s;
    simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"))
}

fn check_arrows_sum_to_total(run: &ManeuverRun, times_s: &[f64]) {
    let length_m = common::tanker().hull.length_m;
    let significance = Significance::of_largest(LargestForces::of_history(&run.history));
    for &t in times_s {
        let instant = instant_at(&run.history, t).unwrap_or_else(|| panic!("no instant"));
        assert!((instant.time_s - t).abs() < 1e-9);
        let arrows = force_arrows(&instant.forces, &Mechanism::ALL, length_m, significance);
        assert_eq!(arrows.len(), 7);
        let (parts, total) = arrows.split_at(6);
        let total = total[0];
        assert_eq!(total.mechanism, None);
        let sum = parts.iter().fold(Force3::ZERO, |s, a| s + a.force);
        let moment: f64 = parts.iter().map(|a| a.moment_about_midship_n_m()).sum();
        let scale = total.force.x_n.abs().max(total.force.y_n.abs()).max(1e3);
        assert_close(sum.x_n, total.force.x_n, 1e-9 * scale, "X");
        assert_close(sum.y_n, total.force.y_n, 1e-9 * scale, "Y");
        assert_close(moment, total.force.n_n_m, 1e-9 * scale * length_m, "N");
        // The total agrees with the recorded breakdown between samples too.
        let i = run.history.samples.partition_point(|s| s.time_s <= t);
        let before = run.history.samples[i - 1].forces.total();
        let after = run.history.samples[i.min(run.history.samples.len() - 1)]
            .forces
            .total();
        let (lo, hi) = (before.y_n.min(after.y_n), before.y_n.max(after.y_n));
        assert!(total.force.y_n >= lo - 1e-6 && total.force.y_n <= hi + 1e-6);
        for arrow in &arrows {
            let f = arrow.force;
            // A centre only for a side force worth drawing (5 % of the run's largest).
            let side = f.y_n.abs() >= significance.side_force_n && f.y_n != 0.0;
            let moment = f.n_n_m.abs() >= significance.moment_n_m && f.n_n_m != 0.0;
            match arrow.point {
                ActionPoint::OnHull { x_m } => {
                    assert!(side);
                    assert_eq!(x_m, f.n_n_m / f.y_n);
                    assert!(x_m.abs() <= 0.5 * length_m);
                }
                ActionPoint::BeyondHull { x_m, drawn_at_m } => {
                    assert!(side);
                    assert_eq!(x_m, f.n_n_m / f.y_n);
                    assert_eq!(drawn_at_m, (0.5 * length_m).copysign(x_m));
                }
                ActionPoint::Couple => {
                    assert!(moment);
                    assert!(!side || f.n_n_m.abs() >= 10.0 * length_m * f.y_n.abs());
                }
                ActionPoint::AxialOnly => assert!(!moment),
            }
        }
        // Resistance acts along the centreline only.
        assert_eq!(arrows[3].point, ActionPoint::AxialOnly);
        assert!(arrows[3].force.x_n < 0.0 || instant.state.u_m_s <= 0.0);
    }
}

#[test]
fn zigzag_arrows_add_up_to_the_total_at_their_centres_of_action() {
    let run = run("zigzag:20/20", None);
    check_arrows_sum_to_total(&run, &[3.3, 47.0, 120.0, 251.7, 400.2]);
    // At t = 120 s the helm is hard over and the rudder pushes the stern: its side
    // force acts abaft midship, about L/2 aft.
    let instant = instant_at(&run.history, 120.0).unwrap_or_else(|| panic!("no instant"));
    let significance = Significance::of_largest(LargestForces::of_history(&run.history));
    let rudder = force_arrows(&instant.forces, &[Mechanism::Rudder], 290.0, significance)[0];
    let x = rudder.point.x_m().unwrap_or(f64::NAN);
    assert!(x < -130.0 && x > -160.0, "rudder acts at {x} m");
}

#[test]
fn crashback_arrows_add_up_to_the_total_at_their_centres_of_action() {
    let run = run("crashback:0", None);
    let end = run.history.duration_s();
    check_arrows_sum_to_total(&run, &[1.0, 60.0, 0.3 * end, 0.6 * end, 0.95 * end]);
}

#[test]
fn pivot_point_of_the_steady_35_deg_starboard_turn() {
    let run = run("turning:-35", Some(1500.0));
    let last = run.history.last().unwrap_or_else(|| panic!("empty run"));
    let state = last.state;
    assert!(state.r_rad_s > 0.0 && state.v_m_s < 0.0, "{state:?}");
    let x_p = pivot_point_m(&state).unwrap_or(f64::NAN);
    // Steady: 300 s earlier the pivot point sat within 1 m of where it ends.
    let earlier = instant_at(&run.history, 1200.0).unwrap_or_else(|| panic!("no instant"));
    let x_earlier = pivot_point_m(&earlier.state).unwrap_or(f64::NAN);
    assert_close(x_earlier, x_p, 1.0, "x_p at 1200 s");
    // 129.1 m forward of midship: 0.445 L, inside the hull (L/2 = 145 m), near the bow
    // as for a full tanker hull in a hard turn (v = -0.785 m/s, r = 0.349 deg/s).
    assert_close(x_p, 129.1, 0.2, "x_p (m)");
    assert!(x_p > 0.0 && x_p < 145.0, "{x_p}");
}
