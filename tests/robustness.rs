//! Hostile input and extreme runs (issue 6): the orders schedule and the maneuver spec
//! under arbitrary text, random coefficient sets within the sliders' ranges, and runs
//! at the edges of the model (no headway, propeller stopped, full astern from rest,
//! 40 deg helm in reverse flow). Nothing may panic; a run either ends with finite
//! values everywhere or stops with a one-line message that gives the time and state.
//!
//! The property tests take their number of cases from PROPTEST_CASES (256 by default);
//! a long fuzzing session is `PROPTEST_CASES=200000 cargo test --release --test robustness`.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use proptest::prelude::*;
use quadrant::characteristics::Characteristics;
use quadrant::coefficients::{Group, catalogue};
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, ManeuverError, ManeuverRun, OrderSchedule, RunSetup, simulate};
use quadrant::model::ship::Ship;
use quadrant::ship::file::ShipFile;
use quadrant::ship::validate::validate;
use quadrant::units::knots_to_m_s;

const ORIGIN: &str = "orders.toml";

const EXAMPLE_ORDERS: &str = "duration_s = 900.0

[[order]]
time_s = 0.0
helm_deg = 35.0

[[order]]
time_s = 300.0
helm_deg = 0.0
rpm = 0.0
ramp_s = 60.0
";

/// Every recorded value of the run is finite, and so is every characteristic.
fn assert_finite(run: &ManeuverRun) -> Result<(), TestCaseError> {
    for s in &run.history.samples {
        let values = s.state.to_array();
        prop_assert!(
            values.iter().chain(s.rate.iter()).all(|v| v.is_finite())
                && s.forces.is_finite()
                && s.rudder_angle_rad.is_finite()
                && s.track_m.is_finite(),
            "a non-finite value at t = {} s",
            s.time_s
        );
    }
    for (name, value) in Characteristics::of(run).values() {
        prop_assert!(value.is_none_or(f64::is_finite), "{} = {:?}", name, value);
    }
    Ok(())
}

/// A failed run says why in one line; a diverged one names the time and the state.
fn assert_one_line(error: &ManeuverError) -> Result<(), TestCaseError> {
    let message = error.to_string();
    prop_assert!(
        !message.is_empty() && !message.contains('\n'),
        "{}",
        message
    );
    if let ManeuverError::Simulation(_) = error {
        prop_assert!(
            message.contains("t = ") && message.contains("u = ") && message.contains("RPM"),
            "{}",
            message
        );
    }
    Ok(())
}

fn run_checked(ship: &Ship, setup: &RunSetup) -> Result<Option<ManeuverRun>, TestCaseError> {
    match simulate(ship, setup) {
        Ok(run) => {
            assert_finite(&run)?;
            Ok(Some(run))
        }
        Err(e) => {
            assert_one_line(&e)?;
            Ok(None)
        }
    }
}

fn setup(ship: &Ship, condition: Condition, spec: &str, duration_s: f64) -> RunSetup {
    let maneuver = Maneuver::parse(spec).unwrap_or_else(|e| panic!("{spec}: {e}"));
    let mut setup = RunSetup::new(ship, condition, maneuver);
    setup.duration_s = Some(duration_s);
    setup
}

fn maneuver_spec() -> impl Strategy<Value = String> {
    prop_oneof![
        (1.0f64..35.0, 1.0f64..35.0).prop_map(|(d, p)| format!("zigzag:{d:.1}/{p:.1}")),
        (-35.0f64..35.0).prop_map(|d| format!("turning:{d:.1}")),
        (-35.0f64..35.0).prop_map(|d| format!("crashback:{d:.1}")),
    ]
}

fn condition() -> impl Strategy<Value = Condition> {
    prop_oneof![
        Just(Condition::Cprm),
        Just(Condition::Cprs),
        Just(Condition::Csrs)
    ]
}

proptest! {
    #[test]
    fn orders_from_arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        let text = String::from_utf8_lossy(&bytes);
        if let Err(e) = OrderSchedule::parse(&text, ORIGIN) {
            let message = e.to_string();
            prop_assert!(!message.contains('\n') && message.starts_with(ORIGIN), "{}", message);
        }
    }

    #[test]
    fn mutated_orders_never_panic(
        edits in proptest::collection::vec(
            (any::<prop::sample::Index>(), 0usize..6, "[0-9\\-.e\\n\\[\\]=a-z_#]{0,6}"),
            1..4,
        )
    ) {
        let mut text = EXAMPLE_ORDERS.to_owned();
        for (at, cut, insert) in edits {
            let start = at.index(text.len() + 1);
            let end = (start + cut).min(text.len());
            text.replace_range(start..end, &insert);
        }
        match OrderSchedule::parse(&text, ORIGIN) {
            Ok(schedule) => {
                // What parses must also run, or say why it cannot, without a panic.
                let ship = common::tanker();
                let mut setup = RunSetup::new(&ship, Condition::Cprm, Maneuver::Orders(schedule));
                setup.duration_s = Some(120.0);
                run_checked(&ship, &setup)?;
            }
            Err(e) => {
                let message = e.to_string();
                prop_assert!(!message.contains('\n') && message.starts_with(ORIGIN), "{}", message);
            }
        }
    }

    #[test]
    fn maneuver_specs_from_arbitrary_text_never_panic(spec in "\\PC{0,24}|(zigzag|turning|crashback|orders):[-0-9./e+naif]{0,12}") {
        if let Err(message) = Maneuver::parse(&spec) {
            prop_assert!(!message.is_empty() && !message.contains('\n'), "{}", message);
        }
    }

    #[test]
    fn random_coefficients_within_the_slider_ranges_never_panic(
        picks in proptest::collection::vec((any::<prop::sample::Index>(), 0.0f64..=1.0), 1..12),
        spec in maneuver_spec(),
        condition in condition(),
    ) {
        let mut file: ShipFile = common::tanker_file();
        let coefficients = catalogue(&file);
        for (which, at) in picks {
            let c = &coefficients[which.index(coefficients.len())];
            let (lo, hi) = c.range;
            c.set(&mut file, lo + at * (hi - lo));
        }
        // The sliders only apply values that pass validation; so does this.
        prop_assume!(validate(&file).is_ok());
        let ship = Ship::from_file(&file);
        run_checked(&ship, &setup(&ship, condition, &spec, 400.0))?;
    }

    #[test]
    fn random_orders_never_panic_or_go_silently_non_finite(
        orders in proptest::collection::vec(
            (0.0f64..600.0, prop::option::of(-40.0f64..=40.0), prop::option::of(-1.0f64..=1.0), 0.0f64..60.0),
            1..6,
        ),
        condition in condition(),
    ) {
        let ship = common::tanker();
        let mut text = String::from("duration_s = 700.0\n");
        for (time_s, helm_deg, engine, ramp_s) in orders {
            text.push_str(&format!("[[order]]\ntime_s = {time_s:?}\nramp_s = {ramp_s:?}\n"));
            if let Some(helm) = helm_deg {
                text.push_str(&format!("helm_deg = {helm:?}\n"));
            }
            match (engine, condition) {
                (Some(q), Condition::Csrs) => text.push_str(&format!("steam_fraction = {q:?}\n")),
                (Some(q), _) => text.push_str(&format!("rpm = {:?}\n", q * 100.0)),
                (None, _) => {}
            }
        }
        match OrderSchedule::parse(&text, ORIGIN) {
            Ok(schedule) => {
                let setup = RunSetup::new(&ship, condition, Maneuver::Orders(schedule));
                run_checked(&ship, &setup)?;
            }
            Err(e) => prop_assert!(!e.to_string().contains('\n')),
        }
    }
}

/// The tanker with approach speed `speed_kn`, run under `spec` for `duration_s`.
fn extreme(condition: Condition, speed_kn: f64, spec: &str, duration_s: f64) -> ManeuverRun {
    let ship = common::tanker();
    let mut setup = setup(&ship, condition, spec, duration_s);
    setup.approach_speed_m_s = knots_to_m_s(speed_kn);
    match run_checked(&ship, &setup) {
        Ok(Some(run)) => run,
        Ok(None) => panic!("{spec} at {speed_kn} kn stopped with an error"),
        Err(e) => panic!("{spec} at {speed_kn} kn: {e}"),
    }
}

/// The tanker under a schedule of orders (from `approach_kn`, or its own approach
/// speed), checked finite throughout.
fn run_orders(condition: Condition, text: &str, approach_kn: Option<f64>) -> ManeuverRun {
    let ship = common::tanker();
    let schedule = OrderSchedule::parse(text, ORIGIN).unwrap_or_else(|e| panic!("{e}"));
    let mut setup = RunSetup::new(&ship, condition, Maneuver::Orders(schedule));
    if let Some(speed_kn) = approach_kn {
        setup.approach_speed_m_s = knots_to_m_s(speed_kn);
    }
    let run = simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"));
    assert_finite(&run).unwrap_or_else(|e| panic!("{e}"));
    run
}

fn last(run: &ManeuverRun) -> quadrant::model::motion::ShipState {
    run.history
        .samples
        .last()
        .map(|s| s.state)
        .unwrap_or_default()
}

#[test]
fn a_ship_without_headway_stays_where_it_is_under_helm() {
    // At rest the self-propulsion point is the propeller stopped: rudder alone moves
    // nothing, in either kind of condition.
    for condition in [Condition::Cprm, Condition::Csrs] {
        let run = extreme(condition, 0.0, "turning:-35", 300.0);
        let end = last(&run);
        assert!(end.u_m_s.abs() < 1e-9 && end.x0_m.abs() < 1e-6, "{end:?}");
        assert!(end.shaft_rate_rps.abs() < 1e-9, "{end:?}");
    }
}

#[test]
fn full_astern_from_rest_backs_the_ship() {
    let ship = common::tanker();
    let text =
        "duration_s = 900.0\n[[order]]\ntime_s = 0.0\nsteam_fraction = -1.0\nramp_s = 27.0\n";
    let schedule = OrderSchedule::parse(text, ORIGIN).unwrap_or_else(|e| panic!("{e}"));
    let mut setup = RunSetup::new(&ship, Condition::Csrs, Maneuver::Orders(schedule));
    setup.approach_speed_m_s = 0.0;
    let run = simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"));
    assert_finite(&run).unwrap_or_else(|e| panic!("{e}"));
    let end = last(&run);
    // Astern at some knots with the shaft turning astern, and a single screw's
    // transverse force has swung the stern round: the tanker backs and turns.
    assert!(
        end.shaft_rate_rps < -1.0 && end.speed_m_s() > 1.0,
        "{end:?}"
    );
    assert!(end.psi_rad.abs() > 0.5, "{end:?}");
}

#[test]
fn the_propeller_stopped_leaves_the_ship_coasting_to_rest() {
    let ship = common::tanker();
    let text =
        "duration_s = 1800.0\n[[order]]\ntime_s = 0.0\nrpm = 0.0\nramp_s = 1.0\nhelm_deg = 35.0\n";
    let schedule = OrderSchedule::parse(text, ORIGIN).unwrap_or_else(|e| panic!("{e}"));
    let setup = RunSetup::new(&ship, Condition::Cprm, Maneuver::Orders(schedule));
    let run = simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"));
    assert_finite(&run).unwrap_or_else(|e| panic!("{e}"));
    let (start, end) = (run.history.samples[0].state, last(&run));
    assert!(end.shaft_rate_rps.abs() < 1e-9, "{end:?}");
    assert!(
        end.speed_m_s() < 0.5 * start.speed_m_s(),
        "{start:?} {end:?}"
    );
}

#[test]
fn forty_degrees_of_helm_in_reverse_flow_stays_finite() {
    // Full astern until the ship makes sternway, then the helm from hard port to hard
    // starboard: the rudder meets flow from astern at the gear's 40 deg limit.
    let text = "duration_s = 1800.0
[[order]]
time_s = 0.0
steam_fraction = -1.0
ramp_s = 27.0
[[order]]
time_s = 1000.0
helm_deg = 40.0
[[order]]
time_s = 1400.0
helm_deg = -40.0
";
    let run = run_orders(Condition::Csrs, text, None);
    let at = |t: f64| {
        run.history
            .samples
            .iter()
            .find(|s| s.time_s >= t)
            .unwrap_or_else(|| panic!("no sample at {t} s"))
    };
    assert!(
        at(1000.0).state.u_m_s < 0.0,
        "not astern at the first order"
    );
    assert!((at(1800.0).rudder_angle_rad.to_degrees() + 40.0).abs() < 1e-6);
}

#[test]
fn a_crashback_without_headway_is_refused_with_a_reason() {
    let ship = common::tanker();
    let mut setup = setup(&ship, Condition::Csrs, "crashback:0", 1.0);
    setup.duration_s = None;
    setup.approach_speed_m_s = 0.0;
    let message = match simulate(&ship, &setup) {
        Ok(_) => panic!("a crashback from rest was run"),
        Err(e) => e.to_string(),
    };
    assert!(
        message.contains("headway") && !message.contains('\n'),
        "{message}"
    );
}

#[test]
fn the_catalogue_ranges_cover_every_group_the_sweep_draws_from() {
    // The random-coefficient property above draws from the whole catalogue: make sure
    // it holds the groups whose extremes matter most.
    let coefficients = catalogue(&common::tanker_file());
    for group in [
        Group::HullLifting,
        Group::CrossFlow,
        Group::Propeller,
        Group::RudderInteraction,
    ] {
        assert!(coefficients.iter().any(|c| c.group == group), "{group:?}");
    }
}

// Issue 23: orders files as files, and the newer commands' arguments.

/// `[[order]]` tables at the given times, each with a helm order, one per 4 lines
/// after a first line, so order i stands at line 2 + 4 i.
fn orders_text(times: &[f64]) -> String {
    let mut text = String::from("duration_s = 99999.0\n");
    for (i, t) in times.iter().enumerate() {
        let helm = if i % 2 == 0 { 10.0 } else { -10.0 };
        text.push_str(&format!(
            "[[order]]\ntime_s = {t:?}\nhelm_deg = {helm:?}\n\n"
        ));
    }
    text
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// An orders file of arbitrary bytes, read from disk as the command line reads
    /// it: a one-line message naming the file, or a schedule.
    #[test]
    fn orders_files_of_arbitrary_bytes_load_or_say_why(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("orders.toml");
        std::fs::write(&path, &bytes).unwrap();
        if let Err(e) = OrderSchedule::load(&path) {
            let message = e.to_string();
            prop_assert!(!message.contains('\n') && message.starts_with(&path.display().to_string()), "{}", message);
        }
    }

    /// Many orders: every order knows its own line (found in one pass of the file).
    #[test]
    fn each_order_of_a_long_file_knows_its_line(steps in proptest::collection::vec(0.0f64..50.0, 1..400)) {
        let times: Vec<f64> = steps.iter().scan(0.0, |t, dt| { *t += dt; Some(*t) }).collect();
        let schedule = OrderSchedule::parse(&orders_text(&times), ORIGIN).unwrap();
        prop_assert_eq!(schedule.orders.len(), times.len());
        for (i, order) in schedule.orders.iter().enumerate() {
            prop_assert_eq!(order.line, Some(2 + 4 * i));
            prop_assert_eq!(order.time_s, times[i]);
        }
    }
}

#[cfg(feature = "plot")]
proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// `animate`'s rates, span and size: refused with one line, or a film of at most
    /// MAX_FRAMES frames of at most MAX_FRAME_PIXELS pixels.
    #[test]
    fn film_specs_are_bounded_or_refused(
        fps in prop_oneof![-1e300f64..1e300, 0.0f64..60.0, Just(f64::NAN)],
        speedup in prop_oneof![-1e300f64..1e300, 0.5f64..1100.0, Just(f64::INFINITY)],
        from_s in prop_oneof![0.0f64..1000.0, -1e300f64..1e300],
        to_s in prop::option::of(prop_oneof![0.0f64..2000.0, -1e300f64..1e300]),
        width in 64u32..=8192,
        height in 64u32..=8192,
        end_s in 0.0f64..100_000.0,
    ) {
        use quadrant::plot::animation::{AnimationSpec, MAX_FRAMES, MAX_FRAME_PIXELS, frame_times};
        let spec = AnimationSpec { size: (width, height), fps, speedup, from_s, to_s, font_scale: 1.0 };
        match frame_times(&spec, end_s) {
            Ok(times) => {
                prop_assert!(!times.is_empty() && times.len() <= MAX_FRAMES);
                prop_assert!(u64::from(width) * u64::from(height) <= MAX_FRAME_PIXELS);
                prop_assert!(times.iter().all(|t| t.is_finite() && *t <= end_s + 1e-6));
            }
            Err(e) => {
                let message = e.to_string();
                prop_assert!(!message.contains('\n') && message.len() < 300, "{}", message);
            }
        }
    }
}

/// One argument of a newer command with a hostile value.
fn hostile_value() -> impl Strategy<Value = String> {
    prop_oneof![
        "[-0-9.e+]{0,8}",
        Just("1e300".to_string()),
        Just("-1e300".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just(String::new()),
        "\\PC{0,12}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// trials, montecarlo, sensitivity and animate under hostile values of their
    /// arguments: each ends at once with one line on stderr (an unwritable output is
    /// among the arguments, so whatever parses stops at the output check, before any
    /// run).
    #[test]
    fn the_newer_commands_refuse_hostile_arguments_in_one_line(
        command in 0usize..4,
        flag in 0usize..6,
        value in hostile_value(),
    ) {
        let (base, flags): (&[&str], [&str; 6]) = match command {
            0 => (&["trials", "--csv", "/nonexistent/x.csv"], ["--speed-kn", "--condition", "--size", "--ship", "--report", "--csv"]),
            1 => (
                &["montecarlo", "--condition", "csrs", "--maneuver", "turning:-35", "--samples", "3", "--spread", "5", "--csv", "/nonexistent/x.csv"],
                ["--samples", "--spread", "--groups", "--seed", "--distribution", "--histogram"],
            ),
            2 => (
                &["sensitivity", "--condition", "csrs", "--maneuver", "turning:-35", "--all", "--csv", "/nonexistent/x.csv"],
                ["--percent", "--bars", "--size", "--maneuver", "--speed-kn", "--png"],
            ),
            _ => (
                &["animate", "--condition", "csrs", "--maneuver", "turning:-35", "--gif", "/nonexistent/x.gif"],
                ["--fps", "--speedup", "--size", "--from", "--to", "--maneuver"],
            ),
        };
        let mut args: Vec<String> = base.iter().map(|s| s.to_string()).collect();
        args.push(flags[flag].to_string());
        args.push(value);
        let out = assert_cmd::Command::cargo_bin("quadrant")
            .unwrap()
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(&args)
            .timeout(std::time::Duration::from_secs(30))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        prop_assert!(out.status.code().is_some_and(|c| c != 0), "{:?}: {:?} {}", args, out.status, stderr);
        prop_assert_eq!(stderr.trim_end().lines().count(), 1, "{:?}: {}", args, stderr);
        prop_assert!(stderr.starts_with("error: ") && !stderr.contains("panicked"), "{}", stderr);
    }
}
