//! The adaptive integrator inside the simulator: steps end on the controls' breakpoints,
//! events land on their roots, and the step adapts to the motion.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::tanker;
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::simulation::Integrator;
use quadrant::simulation::history::Component;

fn run(spec: &str, integrator: Integrator) -> quadrant::maneuver::ManeuverRun {
    let ship = tanker();
    let mut setup = RunSetup::new(&ship, Condition::Csrs, Maneuver::parse(spec).unwrap());
    setup.integrator = integrator;
    simulate(&ship, &setup).unwrap()
}

#[test]
fn steps_end_where_the_rudder_stops() {
    // Hard starboard at 2.32 deg/s: the rudder reaches -35 deg at 35 / 2.32 s, a
    // breakpoint of its rate. A sample sits exactly there, and the rudder angle is
    // linear in time on every sample before it and constant after.
    let run = run("turning:-35", Integrator::default());
    let arrival = 35.0 / 2.32;
    let samples = &run.history.samples;
    assert!(
        samples.iter().any(|s| (s.time_s - arrival).abs() < 1e-9),
        "no sample at {arrival} s"
    );
    for s in samples {
        let expected = -(2.32 * s.time_s).min(35.0);
        assert!(
            (s.rudder_angle_rad.to_degrees() - expected).abs() < 1e-9,
            "t = {}: {} deg",
            s.time_s,
            s.rudder_angle_rad.to_degrees()
        );
    }
}

#[test]
fn zigzag_executes_land_on_the_switch_heading_at_the_reference_time() {
    // The first execute (psi = +20 deg) of the adaptive run: exactly at the heading, and
    // at the time a fine fixed-step run crosses it.
    let adaptive = run("zigzag:20/20", Integrator::default());
    let reference = run("zigzag:20/20", Integrator::Rk4 { step_s: 0.02 });
    let psi_s = 20f64.to_radians();
    let execute = |history: &quadrant::simulation::history::History| {
        history.crossing(Component::Psi, psi_s, 0.0).unwrap()
    };
    let t = execute(&adaptive.history);
    let sample = adaptive
        .history
        .samples
        .iter()
        .find(|s| (s.time_s - t).abs() < 1e-9)
        .expect("a sample at the execute");
    assert!(
        (sample.state.psi_rad - psi_s).abs() < 1e-10,
        "{}",
        sample.state.psi_rad
    );
    let t_reference = execute(&reference.history);
    assert!((t - t_reference).abs() < 1e-4, "{t} vs {t_reference}");
}

#[test]
fn steps_grow_in_the_steady_turn_and_samples_stay_close() {
    let run = run("turning:-35", Integrator::default());
    let samples = &run.history.samples;
    let gaps: Vec<f64> = samples
        .windows(2)
        .map(|w| w[1].time_s - w[0].time_s)
        .collect();
    let longest = gaps.iter().copied().fold(0.0, f64::max);
    assert!(
        longest <= quadrant::simulation::MAX_SAMPLE_INTERVAL_S + 1e-9,
        "{longest}"
    );
    // Far fewer samples than a 0.25 s fixed step would record over the same run.
    let fixed_step_samples = run.history.duration_s() / 0.25;
    assert!(
        (samples.len() as f64) < 0.25 * fixed_step_samples,
        "{} samples over {} s",
        samples.len(),
        run.history.duration_s()
    );
}

#[test]
fn tighter_tolerances_converge_on_the_reference() {
    // The stop time of a crashback, an event (u = 0), against a fine fixed-step run.
    let stop = |integrator| {
        run("crashback:0", integrator)
            .history
            .crossing(Component::U, 0.0, 0.0)
            .unwrap()
    };
    let reference = stop(Integrator::Rk4 { step_s: 0.05 });
    let loose = (stop(Integrator::DormandPrince { tolerance: 1e-5 }) - reference).abs();
    let tight = (stop(Integrator::DormandPrince { tolerance: 1e-9 }) - reference).abs();
    assert!(loose < 0.5 && tight < 1e-2, "{loose} {tight}");
    assert!(tight < loose, "{tight} vs {loose}");
}

#[test]
fn bad_integrator_settings_are_refused() {
    let ship = tanker();
    for integrator in [
        Integrator::Rk4 { step_s: 0.0 },
        Integrator::Rk4 { step_s: f64::NAN },
        Integrator::DormandPrince { tolerance: 0.0 },
        Integrator::DormandPrince { tolerance: 2.0 },
    ] {
        let mut setup = RunSetup::new(
            &ship,
            Condition::Csrs,
            Maneuver::parse("turning:-35").unwrap(),
        );
        setup.integrator = integrator;
        let message = simulate(&ship, &setup)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(message.contains("integration"), "{message}");
    }
}
