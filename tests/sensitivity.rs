//! The coefficient sensitivity sweep against direct perturbed runs, and the ranking of
//! known strong and weak effects.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use quadrant::characteristics::Characteristics;
use quadrant::coefficients::{catalogue, find};
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::model::ship::Ship;
use quadrant::sensitivity::{SensitivityRow, Sweep, SweepSpec, sweep};
use quadrant::ship::file::ShipFile;

fn maneuver(spec: &str) -> Maneuver {
    match Maneuver::parse(spec) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

fn spec(maneuver_spec: &str, characteristic: &str) -> SweepSpec {
    SweepSpec {
        condition: Condition::Csrs,
        maneuver: maneuver(maneuver_spec),
        characteristic: characteristic.to_string(),
        percent: 10.0,
    }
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
            &spec("turning:-35", "tactical_diameter_m"),
            &|done, all| {
                calls.fetch_add(1, Ordering::Relaxed);
                largest.fetch_max(done, Ordering::Relaxed);
                total.store(all, Ordering::Relaxed);
            },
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
    // The waterline length is listed but enters no equation.
    assert_eq!(effect("dimensions.LWL_m"), 0.0);
    // Sorted by the larger |change|, largest first.
    let effects: Vec<f64> = sweep
        .rows
        .iter()
        .filter_map(|r| r.effect_percent(sweep.base))
        .collect();
    assert!(effects.windows(2).all(|w| w[0] >= w[1]), "{effects:?}");
}

#[test]
fn every_coefficient_has_a_row_and_progress_reaches_the_total() {
    let (sweep, calls, largest, total) = turning_sweep();
    let coefficients = catalogue(&common::tanker_file());
    assert_eq!(sweep.rows.len(), coefficients.len());
    for c in &coefficients {
        assert_eq!(
            sweep.rows.iter().filter(|r| r.key == c.key).count(),
            1,
            "{}",
            c.key
        );
    }
    assert_eq!(*total, 1 + 2 * coefficients.len());
    assert_eq!(*calls, *total);
    assert_eq!(*largest, *total);
}

#[test]
fn an_invalid_perturbed_value_is_a_row_error_not_a_failure() {
    let (sweep, ..) = turning_sweep();
    // C_DR0(0 deg) is 0 in the tanker: it moves by 10 % of its slider range 0..1.2, and
    // -0.12 is no drag coefficient.
    let drag = row(sweep, "rudder.table.C_DR0[0]");
    assert_eq!(drag.base_value, 0.0);
    assert!((drag.minus.coefficient_value + 0.12).abs() < 1e-15);
    assert!((drag.plus.coefficient_value - 0.12).abs() < 1e-15);
    let Err(message) = &drag.minus.characteristic else {
        panic!("computed {:?}", drag.minus);
    };
    assert!(
        message.contains("rudder.table.C_DR0[0]") && message.contains("out of range"),
        "{message}"
    );
    // The other side still counts: more drag at the rudder's neutral angle, a tighter turn.
    assert!(
        drag.plus
            .change_percent(sweep.base)
            .is_some_and(|c| c < 0.0)
    );
    let error = drag.error(10.0).unwrap_or_default();
    assert!(error.starts_with("at -10 %: invalid ship: "), "{error}");
    assert!(row(sweep, "rudder.k_LR").error(10.0).is_none());
}

#[test]
fn the_first_overshoot_sweep_of_a_zigzag() {
    let result = match sweep(
        &common::tanker_file(),
        &spec("zigzag:20/20", "first overshoot"),
        &|_, _| {},
    ) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(result.characteristic.key(), "alpha_01_deg");
    // Table 4, CSRS 20/20: alpha_01 = 7.6 deg.
    common::assert_close(result.base, 7.6, 0.3, "base first overshoot");
    let effect = |key: &str| row(&result, key).effect_percent(result.base).unwrap_or(0.0);
    assert!(effect("rudder.k_LR") > 5.0 * effect("ideal_fluid.X_vv_bis"));
    assert_eq!(effect("dimensions.LWL_m"), 0.0);
    // A monotone effect: the two sides change the overshoot in opposite directions.
    let k_lr = row(&result, "rudder.k_LR");
    let minus = k_lr.minus.change_percent(result.base).unwrap_or(0.0);
    let plus = k_lr.plus.change_percent(result.base).unwrap_or(0.0);
    assert!(minus * plus < 0.0, "{minus} {plus}");
}
