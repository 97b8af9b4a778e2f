//! The coefficient sensitivity sweep against direct perturbed runs, and the ranking of
//! known strong and weak effects.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use quadrant::characteristics::Characteristics;
use quadrant::coefficients::{catalogue, find};
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::model::ship::Ship;
use quadrant::sensitivity::{SensitivityRow, Sweep, SweepRuns, SweepSetup, run_sweep, sweep};
use quadrant::ship::file::ShipFile;

fn maneuver(spec: &str) -> Maneuver {
    match Maneuver::parse(spec) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

fn setup(maneuver_spec: &str) -> SweepSetup {
    SweepSetup::new(Condition::Csrs, maneuver(maneuver_spec))
}

/// The CSRS turning:-35 tactical-diameter sweep at +-10 %, run once for all tests, with
/// the progress calls it made: (calls, largest done, total).
fn turning_sweep() -> &'static (Sweep, usize, usize, usize) {
    static SWEEP: OnceLock<(Sweep, usize, usize, usize)> = OnceLock::new();
    SWEEP.get_or_init(|| {
        let calls = AtomicUsize::new(0);
        let largest = AtomicUsize::new(0);
        let total = AtomicUsize::new(0);
        let result = sweep(
            &common::tanker_file(),
            &setup("turning:-35"),
            "tactical_diameter_m",
            &|done, all| {
                calls.fetch_add(1, Ordering::Relaxed);
                largest.fetch_max(done, Ordering::Relaxed);
                total.store(all, Ordering::Relaxed);
            },
            &AtomicBool::new(false),
        );
        match result {
            Ok(s) => (
                s,
                calls.into_inner(),
                largest.into_inner(),
                total.into_inner(),
            ),
            Err(e) => panic!("{e}"),
        }
    })
}

fn row<'a>(sweep: &'a Sweep, key: &str) -> &'a SensitivityRow {
    match sweep.rows.iter().find(|r| r.key == key) {
        Some(r) => r,
        None => panic!("no row {key}"),
    }
}

/// The tactical diameter of the tanker with `key` set to `value`, simulated directly.
fn direct_tactical_diameter(file: &ShipFile, key: &str, value: f64) -> f64 {
    let coefficients = catalogue(file);
    let Some(coefficient) = find(&coefficients, key) else {
        panic!("no coefficient {key}");
    };
    let mut perturbed = file.clone();
    coefficient.set(&mut perturbed, value);
    let ship = Ship::from_file(&perturbed);
    let setup = RunSetup::new(&ship, Condition::Csrs, maneuver("turning:-35"));
    let run = match simulate(&ship, &setup) {
        Ok(run) => run,
        Err(e) => panic!("{e}"),
    };
    let Characteristics::Turning(turning) = Characteristics::of(&run) else {
        panic!("not a turning circle");
    };
    match turning.tactical_diameter_m {
        Some(d) => d,
        None => panic!("no tactical diameter"),
    }
}

#[test]
fn the_k_lr_row_equals_direct_perturbed_runs() {
    let (sweep, ..) = turning_sweep();
    let file = common::tanker_file();
    // Table 5, CSRS -35 deg: 1167 m; the base is the unperturbed run.
    common::assert_close(sweep.base, 1167.0, 0.01 * 1167.0, "base tactical diameter");
    let k_lr = row(sweep, "rudder.k_LR");
    assert_eq!(k_lr.base_value, file.rudder.k_LR);
    assert_eq!(k_lr.symbol, "k_LR");
    for (side, factor) in [(&k_lr.minus, 0.9), (&k_lr.plus, 1.1)] {
        let value = file.rudder.k_LR * factor;
        assert!((side.coefficient_value - value).abs() <= 1e-15 * value.abs());
        let direct = direct_tactical_diameter(&file, "rudder.k_LR", side.coefficient_value);
        let swept = match &side.characteristic {
            Ok(d) => *d,
            Err(e) => panic!("{e}"),
        };
        assert!(
            (swept - direct).abs() <= 1e-9 * direct.abs(),
            "swept {swept} against direct {direct}"
        );
        let change = (direct - sweep.base) / sweep.base * 100.0;
        assert_eq!(side.change_percent(sweep.base), Some(change));
    }
    // More rudder lift turns tighter.
    let plus = k_lr.plus.change_percent(sweep.base).unwrap_or(0.0);
    let minus = k_lr.minus.change_percent(sweep.base).unwrap_or(0.0);
    assert!(plus < -1.0 && minus > 1.0, "{minus} {plus}");
}

#[test]
fn rudder_lift_outranks_the_surge_cross_term_for_the_tactical_diameter() {
    let (sweep, ..) = turning_sweep();
    let rank = |key: &str| match sweep.rows.iter().position(|r| r.key == key) {
        Some(i) => i,
        None => panic!("no row {key}"),
    };
    let k_lr = rank("rudder.k_LR");
    let x_vv = rank("ideal_fluid.X_vv_bis");
    assert!(k_lr < x_vv, "k_LR {k_lr} against X_vv {x_vv}");
    let effect = |key: &str| row(sweep, key).effect_percent(sweep.base).unwrap_or(0.0);
    assert!(
        effect("rudder.k_LR") > 5.0 * effect("ideal_fluid.X_vv_bis"),
        "{} against {}",
        effect("rudder.k_LR"),
        effect("ideal_fluid.X_vv_bis")
    );
    // Sorted by |elasticity|, largest first.
    let elasticities: Vec<f64> = sweep
        .rows
        .iter()
        .filter_map(|r| r.elasticity(sweep.base, sweep.percent))
        .map(f64::abs)
        .collect();
    assert!(
        elasticities.windows(2).all(|w| w[0] >= w[1]),
        "{elasticities:?}"
    );
    // k_LR's elasticity from its two sides by hand.
    let k = row(sweep, "rudder.k_LR");
    let (Ok(minus), Ok(plus)) = (&k.minus.characteristic, &k.plus.characteristic) else {
        panic!("k_LR not computed");
    };
    let by_hand = (plus - minus) / (2.0 * sweep.base) / 0.1;
    assert_eq!(k.elasticity(sweep.base, 10.0), Some(by_hand));
    assert!(by_hand < -0.1, "{by_hand}");
}

#[test]
fn every_swept_coefficient_has_a_row_and_progress_reaches_the_total() {
    let (sweep, calls, largest, total) = turning_sweep();
    let file = common::tanker_file();
    let coefficients = catalogue(&file);
    // Every coefficient is either a row or left out; zeros and main dimensions out.
    for c in &coefficients {
        let rows = sweep.rows.iter().filter(|r| r.key == c.key).count();
        let left_out = sweep.left_out.iter().filter(|l| l.key == c.key).count();
        assert_eq!(rows + left_out, 1, "{}", c.key);
        let expected_out =
            c.get(&file) == 0.0 || c.group == quadrant::coefficients::Group::Dimensions;
        assert_eq!(left_out == 1, expected_out, "{}", c.key);
    }
    assert!(sweep.rows.len() > 60, "{}", sweep.rows.len());
    assert_eq!(*total, 1 + 2 * sweep.rows.len());
    assert_eq!(*calls, *total);
    assert_eq!(*largest, *total);
}

#[test]
fn no_zero_valued_coefficient_is_perturbed_relatively() {
    let (sweep, ..) = turning_sweep();
    // C_DR0(0 deg) is 0 in the tanker: it is named among the left out, not swept.
    assert!(sweep.rows.iter().all(|r| r.base_value != 0.0));
    assert!(
        sweep
            .left_out
            .iter()
            .any(|l| l.key == "rudder.table.C_DR0[0]")
    );
    for r in &sweep.rows {
        for (side, factor) in [(&r.minus, 0.9), (&r.plus, 1.1)] {
            let relative = side.coefficient_value / r.base_value;
            assert!((relative - factor).abs() < 1e-12, "{}: {relative}", r.key);
        }
    }
    assert!(row(sweep, "rudder.k_LR").error(10.0).is_none());
}

/// The runs of the CSRS 35 deg turn, every characteristic at once.
fn turning_runs() -> &'static SweepRuns {
    static RUNS: OnceLock<SweepRuns> = OnceLock::new();
    RUNS.get_or_init(|| {
        match run_sweep(
            &common::tanker_file(),
            &setup("turning:-35"),
            &|_, _| {},
            &AtomicBool::new(false),
        ) {
            Ok(r) => r,
            Err(e) => panic!("{e}"),
        }
    })
}

#[test]
fn the_matrix_row_for_k_lr_equals_direct_perturbed_runs() {
    let matrix = turning_runs().matrix();
    let file = common::tanker_file();
    let k_lr = file.rudder.k_LR;
    let run_of = |value: f64| {
        let mut perturbed = file.clone();
        perturbed.rudder.k_LR = value;
        let ship = Ship::from_file(&perturbed);
        let run_setup = RunSetup::new(&ship, Condition::Csrs, maneuver("turning:-35"));
        Characteristics::of(&simulate(&ship, &run_setup).unwrap())
    };
    let (base, minus, plus) = (run_of(k_lr), run_of(0.9 * k_lr), run_of(1.1 * k_lr));
    assert!(
        matrix.characteristics.len() >= 10,
        "{:?}",
        matrix.characteristics
    );
    for (column, c) in matrix.characteristics.iter().enumerate() {
        let (b, m, p) = (
            base.get(*c).unwrap(),
            minus.get(*c).unwrap(),
            plus.get(*c).unwrap(),
        );
        let direct = (p - m) / (2.0 * b) / 0.1;
        let swept = matrix.get("rudder.k_LR", *c).unwrap();
        assert!(
            (swept - direct).abs() <= 1e-9 * direct.abs().max(1e-6),
            "{c}: swept {swept}, direct {direct}"
        );
        assert_eq!(matrix.base[column], b);
    }
    // The tactical diameter's column agrees with the one-characteristic ranking.
    let (sweep, ..) = turning_sweep();
    assert_eq!(
        matrix.get(
            "rudder.k_LR",
            quadrant::characteristics::Characteristic::TacticalDiameter
        ),
        row(sweep, "rudder.k_LR").elasticity(sweep.base, 10.0)
    );
    // Rows with the largest effect first.
    let largest: Vec<f64> = matrix.rows.iter().filter_map(|r| r.largest()).collect();
    assert!(largest.windows(2).all(|w| w[0] >= w[1]));
}

#[test]
fn the_first_overshoot_sweep_of_a_zigzag() {
    let result = match sweep(
        &common::tanker_file(),
        &setup("zigzag:20/20"),
        "first overshoot",
        &|_, _| {},
        &AtomicBool::new(false),
    ) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(result.characteristic.key(), "alpha_01_deg");
    // Table 4, CSRS 20/20: alpha_01 = 7.6 deg.
    common::assert_close(result.base, 7.6, 0.3, "base first overshoot");
    let effect = |key: &str| row(&result, key).effect_percent(result.base).unwrap_or(0.0);
    assert!(effect("rudder.k_LR") > 5.0 * effect("ideal_fluid.X_vv_bis"));
    // A monotone effect: the two sides change the overshoot in opposite directions.
    let k_lr = row(&result, "rudder.k_LR");
    let minus = k_lr.minus.change_percent(result.base).unwrap_or(0.0);
    let plus = k_lr.plus.change_percent(result.base).unwrap_or(0.0);
    assert!(minus * plus < 0.0, "{minus} {plus}");
}
