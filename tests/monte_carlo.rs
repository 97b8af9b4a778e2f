//! Monte Carlo studies: spread 0 reproduces the nominal run, the same seed the same
//! bytes, a wider spread a wider band.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use std::sync::atomic::AtomicBool;

use quadrant::characteristics::Characteristic;
use quadrant::condition::Condition;
use quadrant::maneuver::Maneuver;
use quadrant::monte_carlo::{
    Distribution, MonteCarlo, MonteCarloError, MonteCarloSetup, monte_carlo,
};

fn study(maneuver: &str, samples: usize, spread_percent: f64, seed: u64) -> MonteCarlo {
    let setup = MonteCarloSetup {
        condition: Condition::Csrs,
        subject: Maneuver::parse(maneuver).unwrap().into(),
        samples,
        spread_percent,
        distribution: Distribution::Normal,
        groups: MonteCarloSetup::default_groups(),
        seed,
    };
    monte_carlo(
        &common::tanker_file(),
        &setup,
        &|_, _| {},
        &AtomicBool::new(false),
    )
    .unwrap()
}

#[test]
fn spread_zero_gives_the_nominal_run_at_every_percentile() {
    let s = study("turning:-35", 8, 0.0, 3);
    assert_eq!(s.samples.len(), 8);
    assert_eq!(s.redraws(), 0);
    for spread in s.spreads() {
        let spread = spread.unwrap();
        let nominal = spread.nominal.unwrap();
        assert_eq!(spread.count, 8);
        for value in [spread.p5, spread.p50, spread.p95] {
            assert_eq!(value, nominal, "{:?}", spread.characteristic);
        }
        // The mean of eight equal values, to rounding of the sum.
        assert!((spread.mean - nominal).abs() <= 1e-12 * nominal.abs());
    }
    // Table 5, CSRS -35 deg: tactical diameter 1167 m.
    let index = s
        .characteristics
        .iter()
        .position(|c| *c == Characteristic::TacticalDiameter)
        .unwrap();
    let diameter = s.spreads()[index].unwrap().p50;
    common::assert_close(diameter, 1167.0, 12.0, "tactical diameter");
    // The band has no width: both edges lie on the median, which is the nominal track.
    let envelope = s.envelope();
    for ((low, high), median) in envelope
        .low
        .iter()
        .zip(&envelope.high)
        .zip(&envelope.median)
    {
        assert!((low[0] - median[0]).abs() < 1e-9 && (high[1] - median[1]).abs() < 1e-9);
    }
    assert_eq!(envelope.median.len(), s.nominal.track.len());
    assert_eq!(envelope.median[10], s.nominal.track[10]);
}

#[test]
fn a_wider_spread_gives_a_wider_band_and_spread_of_the_tactical_diameter() {
    let width = |s: &MonteCarlo| {
        let envelope = s.envelope();
        // Across the median track after 300 s, in the turn.
        let k = (300.0 / quadrant::monte_carlo::TRACK_INTERVAL_S) as usize;
        let (low, high) = (envelope.low[k], envelope.high[k]);
        (high[0] - low[0]).hypot(high[1] - low[1])
    };
    let narrow = study("turning:-35", 40, 2.0, 11);
    let wide = study("turning:-35", 40, 6.0, 11);
    let (w_narrow, w_wide) = (width(&narrow), width(&wide));
    assert!(w_narrow > 1.0, "{w_narrow}");
    assert!(w_wide > 2.0 * w_narrow, "{w_narrow} {w_wide}");
    let range = |s: &MonteCarlo| {
        let index = s
            .characteristics
            .iter()
            .position(|c| *c == Characteristic::TacticalDiameter)
            .unwrap();
        let spread = s.spreads()[index].unwrap();
        spread.p95 - spread.p5
    };
    assert!(range(&wide) > 2.0 * range(&narrow));
    // The coefficient with the largest elasticity of the tactical diameter in a sweep
    // correlates with it in the same direction, and strongly.
    let runs = quadrant::sensitivity::run_sweep(
        &common::tanker_file(),
        &quadrant::sensitivity::SweepSetup::new(
            Condition::Csrs,
            Maneuver::parse("turning:-35").unwrap(),
        ),
        &|_, _| {},
        &AtomicBool::new(false),
    )
    .unwrap();
    let ranking = runs.ranking(Characteristic::TacticalDiameter).unwrap();
    let top = &ranking.rows[0];
    let elasticity = top.elasticity(ranking.base, ranking.percent).unwrap();
    let coefficient = wide
        .coefficients
        .iter()
        .position(|c| c.key == top.key)
        .unwrap();
    let diameter = wide
        .characteristics
        .iter()
        .position(|c| *c == Characteristic::TacticalDiameter)
        .unwrap();
    let rho = wide.rank_correlations()[coefficient][diameter].unwrap();
    assert!(
        rho * elasticity > 0.0 && rho.abs() > 0.3,
        "{}: rho {rho}, E {elasticity}",
        top.key
    );
}

#[test]
fn the_same_seed_gives_byte_identical_csv_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let run = |seed: &str, name: &str| {
        let csv = dir.path().join(name);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_quadrant"))
            .args([
                "montecarlo",
                "--condition",
                "csrs",
                "--maneuver",
                "zigzag:20/20",
                "--samples",
                "24",
                "--spread",
                "5",
                "--seed",
                seed,
                "--json",
                "--csv",
                csv.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        (out.stdout, std::fs::read(csv).unwrap())
    };
    let (json_a, csv_a) = run("7", "a.csv");
    let (json_b, csv_b) = run("7", "b.csv");
    let (_, csv_c) = run("8", "c.csv");
    assert_eq!(csv_a, csv_b);
    assert_eq!(json_a, json_b);
    assert_ne!(csv_a, csv_c);
    // One row per sample, the drawn coefficients and the characteristics as columns.
    let mut reader = csv::Reader::from_reader(csv_a.as_slice());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(&header[..2], ["sample", "redraws"]);
    assert!(header.contains(&"rudder.k_LR".to_string()));
    assert!(header.contains(&"alpha_01_deg".to_string()));
    assert!(!header.contains(&"dimensions.Lpp_m".to_string()));
    assert_eq!(reader.records().count(), 24);
    let json: serde_json::Value = serde_json::from_slice(&json_a).unwrap();
    let alpha = json["characteristics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["key"] == "alpha_01_deg")
        .unwrap();
    let (p5, p50, p95) = (
        alpha["p5"].as_f64().unwrap(),
        alpha["p50"].as_f64().unwrap(),
        alpha["p95"].as_f64().unwrap(),
    );
    assert!(p5 < p50 && p50 < p95, "{p5} {p50} {p95}");
    // Table 4, CSRS 20/20: alpha_01 = 7.6 deg, within the band.
    assert!(p5 < 7.7 && p95 > 7.5, "{p5} {p95}");
}

#[test]
fn bad_arguments_are_one_line() {
    for (args, needle) in [
        (vec!["--spread", "60"], "is not a percentage from 0 to 50"),
        (
            vec!["--spread", "5", "--groups", "rudder,hull"],
            "`hull` is not a group; valid: approach",
        ),
        (
            vec!["--spread", "5", "--distribution", "cauchy"],
            "not a distribution; valid: normal, uniform",
        ),
        (
            vec!["--spread", "5", "--histogram", "head reach"],
            "--histogram: unknown characteristic",
        ),
    ] {
        let mut all = vec![
            "montecarlo",
            "--condition",
            "csrs",
            "--maneuver",
            "zigzag:20/20",
            "--samples",
            "2",
        ];
        all.extend(args);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_quadrant"))
            .args(&all)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(needle), "{stderr}");
    }
}

#[test]
fn cancel_stops_a_study_between_samples() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let setup = MonteCarloSetup {
        condition: Condition::Csrs,
        subject: Maneuver::parse("turning:-35").unwrap().into(),
        samples: 2000,
        spread_percent: 5.0,
        distribution: Distribution::Normal,
        groups: MonteCarloSetup::default_groups(),
        seed: 1,
    };
    let cancel = AtomicBool::new(false);
    let most = AtomicUsize::new(0);
    // Cancel once 10 runs are done, as the app's Cancel button would mid-study.
    let progress = |done: usize, _total: usize| {
        most.fetch_max(done, Ordering::Relaxed);
        if done >= 10 {
            cancel.store(true, Ordering::Relaxed);
        }
    };
    let outcome = monte_carlo(&common::tanker_file(), &setup, &progress, &cancel);
    assert_eq!(outcome.unwrap_err(), MonteCarloError::Cancelled);
    // Only the samples already started when the flag was set still finish: a few per
    // worker thread, not the 2001 runs of the whole study.
    let done = most.load(Ordering::Relaxed);
    let threads = rayon::current_num_threads();
    assert!(
        (10..=10 + 2 * threads).contains(&done),
        "{done} runs with {threads} threads"
    );
}
