//! Coefficient sensitivity: for one maneuver and one of its characteristics (Tables 4
//! and 5, or the crashback's stopping figures), every coefficient of the ship file is
//! moved by -p % and +p % in turn, each perturbed ship is simulated (in parallel), and
//! the change of the characteristic is reported per coefficient, largest effect first.
//!
//! A coefficient whose value is 0 has no relative change; it is moved by p % of the
//! width of its slider range ([`crate::coefficients::Coefficient::range`]) instead. A
//! negative coefficient moved by "-p %" becomes value (1 - p/100), i.e. smaller in
//! magnitude. A perturbed ship that fails validation, or whose run fails or does not
//! reach the characteristic, gives that side of the row an error instead of a value.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use thiserror::Error;

use crate::characteristics::{Characteristic, Characteristics, characteristics_of};
use crate::coefficients::{Coefficient, Group, catalogue};
use crate::condition::Condition;
use crate::maneuver::{Maneuver, RunSetup, simulate};
use crate::model::ship::Ship;
use crate::ship::file::ShipFile;
use crate::ship::validate::validate;

/// The percentages [`sweep`] accepts: above 0 and below 100 (at 100 % the "-p %" side
/// would zero every coefficient).
pub const PERCENT_RANGE: (f64, f64) = (0.0, 100.0);
/// The default perturbation of the issue and the command line, in %.
pub const DEFAULT_PERCENT: f64 = 10.0;

/// Why a sweep could not start or could not run its base case.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SensitivityError {
    #[error("unknown characteristic `{name}` for {maneuver}; valid: {valid}")]
    UnknownCharacteristic {
        name: String,
        maneuver: &'static str,
        valid: String,
    },
    #[error(
        "a schedule of orders has no characteristics to sweep; use a zigzag, turning circle or crashback"
    )]
    NoCharacteristics,
    #[error("the perturbation must be a percentage above 0 and below 100, not {0}")]
    InvalidPercent(f64),
    #[error("the unperturbed ship is invalid: {0}")]
    InvalidShip(String),
    #[error("the unperturbed run fails: {0}")]
    BaseRun(String),
    #[error("the unperturbed run does not reach {0}")]
    BaseNotReached(Characteristic),
    #[error("the unperturbed run's {0} is 0, so its change in % is undefined")]
    BaseZero(Characteristic),
}

/// What to sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    pub condition: Condition,
    pub maneuver: Maneuver,
    /// A characteristic's key (e.g. `tactical_diameter_m`) or
    /// the leading words of its title (e.g. "tactical diameter"); see
    /// [`resolve_characteristic`].
    pub characteristic: String,
    /// p: each coefficient is moved to value (1 - p/100) and value (1 + p/100).
    pub percent: f64,
}

/// One side (-p % or +p %) of a row.
#[derive(Debug, Clone, PartialEq)]
pub struct Side {
    /// The coefficient's perturbed value, in the ship file's units.
    pub coefficient_value: f64,
    /// The characteristic of the perturbed run, in the columns' units, or why there
    /// is none.
    pub characteristic: Result<f64, String>,
}

impl Side {
    /// Change of the characteristic against `base`, in % of |base|.
    pub fn change_percent(&self, base: f64) -> Option<f64> {
        let value = self.characteristic.as_ref().ok()?;
        Some((value - base) / base.abs() * 100.0)
    }
}

/// The effect of one coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityRow {
    /// The coefficient's key in the ship file ([`crate::coefficients::find`]).
    pub key: String,
    pub symbol: String,
    pub group: Group,
    /// The coefficient's unperturbed value.
    pub base_value: f64,
    pub minus: Side,
    pub plus: Side,
}

impl SensitivityRow {
    /// The larger |change| of the two sides in %; None if neither was computed.
    pub fn effect_percent(&self, base: f64) -> Option<f64> {
        [&self.minus, &self.plus]
            .into_iter()
            .filter_map(|side| side.change_percent(base))
            .map(f64::abs)
            .reduce(f64::max)
    }

    /// Why a side could not be computed ("at -10 %: ..."), both sides joined; None
    /// when both were.
    pub fn error(&self, percent: f64) -> Option<String> {
        let messages: Vec<String> = [("-", &self.minus), ("+", &self.plus)]
            .into_iter()
            .filter_map(|(sign, side)| {
                side.characteristic
                    .as_ref()
                    .err()
                    .map(|e| format!("at {sign}{percent} %: {e}"))
            })
            .collect();
        (!messages.is_empty()).then(|| messages.join("; "))
    }
}

/// A finished sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub ship_name: String,
    pub condition: Condition,
    pub characteristic: Characteristic,
    pub percent: f64,
    /// The characteristic of the unperturbed run.
    pub base: f64,
    /// One row per coefficient of [`catalogue`], largest [`SensitivityRow::effect_percent`]
    /// first; rows with no computed side last (in catalogue order).
    pub rows: Vec<SensitivityRow>,
}

/// The characteristic `name` stands for among `maneuver`'s: a key (any case), or the
/// leading words of exactly one title with its symbol and unit ("tactical diameter",
/// "first overshoot"; `_` and `-` read as spaces).
pub fn resolve_characteristic(
    maneuver: &Maneuver,
    name: &str,
) -> Result<Characteristic, SensitivityError> {
    let offered = characteristics_of(maneuver);
    if offered.is_empty() {
        return Err(SensitivityError::NoCharacteristics);
    }
    let wanted = name.trim();
    if let Some(exact) = offered
        .iter()
        .find(|c| c.key().eq_ignore_ascii_case(wanted))
    {
        return Ok(*exact);
    }
    let words = wanted.to_lowercase().replace(['_', '-'], " ");
    let by_title: Vec<Characteristic> = offered
        .iter()
        .copied()
        .filter(|c| {
            c.label()
                .strip_prefix(words.as_str())
                .is_some_and(|rest| rest.starts_with(' '))
        })
        .collect();
    match by_title.as_slice() {
        [one] if !words.is_empty() => Ok(*one),
        _ => Err(SensitivityError::UnknownCharacteristic {
            name: wanted.to_string(),
            maneuver: maneuver_kind(maneuver),
            valid: offered
                .iter()
                .map(|c| c.key())
                .collect::<Vec<_>>()
                .join(", "),
        }),
    }
}

fn maneuver_kind(maneuver: &Maneuver) -> &'static str {
    match maneuver {
        Maneuver::Zigzag(_) => "a zigzag",
        Maneuver::Turning(_) => "a turning circle",
        Maneuver::Crashback(_) => "a crashback",
        Maneuver::Orders(_) => "a schedule of orders",
    }
}

/// The coefficient's -p % and +p % values (see the module documentation for 0).
pub fn perturbed_values(coefficient: &Coefficient, value: f64, percent: f64) -> [f64; 2] {
    let fraction = percent / 100.0;
    if value == 0.0 {
        let step = fraction * (coefficient.range.1 - coefficient.range.0);
        [-step, step]
    } else {
        [value * (1.0 - fraction), value * (1.0 + fraction)]
    }
}

/// Simulates `file` and reads the characteristic `name` from its run; an error says
/// why the ship is invalid, why the run failed, or that it never reached `name`.
pub fn characteristic_of(
    file: &ShipFile,
    condition: Condition,
    maneuver: &Maneuver,
    name: Characteristic,
) -> Result<f64, String> {
    reached(file, condition, maneuver, name)?
        .ok_or_else(|| format!("the run does not reach {name}"))
}

/// [`characteristic_of`] with "not reached" as None.
fn reached(
    file: &ShipFile,
    condition: Condition,
    maneuver: &Maneuver,
    name: Characteristic,
) -> Result<Option<f64>, String> {
    validate(file).map_err(|violations| match violations.first() {
        Some(first) => format!("invalid ship: {first}"),
        None => "invalid ship".to_string(),
    })?;
    let ship = Ship::from_file(file);
    let setup = RunSetup::new(&ship, condition, maneuver.clone());
    let run = simulate(&ship, &setup).map_err(|e| e.to_string())?;
    Ok(Characteristics::of(&run)
        .get(name)
        .filter(|v| v.is_finite()))
}

/// Runs the sweep of `spec` over every coefficient of `file`: the base run first, then
/// two perturbed runs per coefficient on rayon's pool. `progress(done, total)` is
/// called after each run (from worker threads, in no particular order of calls, with
/// `done` rising to `total`).
pub fn sweep(
    file: &ShipFile,
    spec: &SweepSpec,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Sweep, SensitivityError> {
    let name = resolve_characteristic(&spec.maneuver, &spec.characteristic)?;
    let percent = spec.percent;
    if !(percent > PERCENT_RANGE.0 && percent < PERCENT_RANGE.1) {
        return Err(SensitivityError::InvalidPercent(percent));
    }
    if let Err(violations) = validate(file) {
        let first = violations.first().map(ToString::to_string);
        return Err(SensitivityError::InvalidShip(first.unwrap_or_default()));
    }
    let coefficients = catalogue(file);
    let total = 1 + 2 * coefficients.len();
    let base = reached(file, spec.condition, &spec.maneuver, name)
        .map_err(SensitivityError::BaseRun)?
        .ok_or(SensitivityError::BaseNotReached(name))?;
    if base == 0.0 {
        return Err(SensitivityError::BaseZero(name));
    }
    let done = AtomicUsize::new(1);
    progress(1, total);

    // Both sides of every coefficient as one flat list, so that the pool balances.
    let sides: Vec<Side> = (0..2 * coefficients.len())
        .into_par_iter()
        .map(|index| {
            let coefficient = &coefficients[index / 2];
            let values = perturbed_values(coefficient, coefficient.get(file), percent);
            let value = values[index % 2];
            let mut perturbed = file.clone();
            coefficient.set(&mut perturbed, value);
            let characteristic =
                characteristic_of(&perturbed, spec.condition, &spec.maneuver, name);
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            Side {
                coefficient_value: value,
                characteristic,
            }
        })
        .collect();

    let mut sides = sides.into_iter();
    let mut rows: Vec<SensitivityRow> = coefficients
        .iter()
        .filter_map(|c| {
            Some(SensitivityRow {
                key: c.key.clone(),
                symbol: c.symbol.clone(),
                group: c.group,
                base_value: c.get(file),
                minus: sides.next()?,
                plus: sides.next()?,
            })
        })
        .collect();
    // Stable: equal effects keep catalogue order, uncomputed rows go last.
    rows.sort_by(|a, b| {
        let key = |row: &SensitivityRow| row.effect_percent(base).unwrap_or(f64::NEG_INFINITY);
        key(b).total_cmp(&key(a))
    });
    Ok(Sweep {
        ship_name: file.name.clone(),
        condition: spec.condition,
        characteristic: name,
        percent,
        base,
        rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tanker() -> ShipFile {
        match crate::ship::io::bundled_tanker() {
            Ok(file) => file,
            Err(e) => panic!("{e}"),
        }
    }

    fn maneuver(spec: &str) -> Maneuver {
        match Maneuver::parse(spec) {
            Ok(m) => m,
            Err(e) => panic!("{e}"),
        }
    }

    #[test]
    fn characteristics_resolve_by_column_name_or_title_words() {
        let turning = maneuver("turning:-35");
        let zigzag = maneuver("zigzag:20/20");
        let crashback = maneuver("crashback:0");
        let cases = [
            (&turning, "tactical_diameter_m", "tactical_diameter_m"),
            (&turning, "TACTICAL_DIAMETER_M", "tactical_diameter_m"),
            (&turning, "tactical diameter", "tactical_diameter_m"),
            (&turning, "tactical_diameter", "tactical_diameter_m"),
            (&turning, "advance", "advance_m"),
            (&turning, "steady turning radius", "R_steady_m"),
            (&zigzag, "first overshoot", "alpha_01_deg"),
            (&zigzag, "second-overshoot", "alpha_02_deg"),
            (&crashback, "head reach", "head_reach_m"),
            (&crashback, "stop time", "stop_time_s"),
        ];
        for (m, name, expected) in cases {
            let resolved = resolve_characteristic(m, name).map(Characteristic::key);
            assert_eq!(resolved, Ok(expected), "{name}");
        }
    }

    #[test]
    fn unknown_or_ambiguous_characteristics_list_the_valid_ones() {
        let turning = maneuver("turning:-35");
        // "steady" begins four titles; "first overshoot" is a zigzag's.
        for name in ["steady", "first overshoot", "", "diameter"] {
            let Err(error) = resolve_characteristic(&turning, name) else {
                panic!("{name} resolved");
            };
            let message = error.to_string();
            assert!(message.contains("a turning circle"), "{message}");
            for valid in characteristics_of(&turning) {
                let key = valid.key();
                assert!(message.contains(key), "{message} lacks {key}");
            }
        }
    }

    #[test]
    fn zero_values_move_by_a_share_of_the_slider_range() {
        let file = tanker();
        let coefficients = catalogue(&file);
        let k_lr = match crate::coefficients::find(&coefficients, "rudder.k_LR") {
            Some(c) => c,
            None => panic!("no rudder.k_LR"),
        };
        let value = k_lr.get(&file);
        let [low, high] = perturbed_values(k_lr, value, 10.0);
        assert!((low - 0.9 * value).abs() <= 1e-15 * value.abs());
        assert!((high - 1.1 * value).abs() <= 1e-15 * value.abs());
        // At 0 the range is 0..10 (Magnitude rule): +-1.
        let mut zeroed = file.clone();
        zeroed.rudder.k_LR = 0.0;
        let zero_catalogue = catalogue(&zeroed);
        let Some(k_lr0) = crate::coefficients::find(&zero_catalogue, "rudder.k_LR") else {
            panic!("no rudder.k_LR");
        };
        assert_eq!(perturbed_values(k_lr0, 0.0, 10.0), [-1.0, 1.0]);
    }

    #[test]
    fn bad_percentages_and_orders_are_refused_before_any_run() {
        let file = tanker();
        let never = |_: usize, _: usize| panic!("no run expected");
        for percent in [0.0, -5.0, 100.0, f64::NAN, f64::INFINITY] {
            let spec = SweepSpec {
                condition: Condition::Csrs,
                maneuver: maneuver("turning:-35"),
                characteristic: "tactical diameter".into(),
                percent,
            };
            let result = sweep(&file, &spec, &never).map(|_| ());
            assert!(
                matches!(result, Err(SensitivityError::InvalidPercent(p)) if p.to_bits() == percent.to_bits()),
                "{percent}: {result:?}"
            );
        }
        let orders = SweepSpec {
            condition: Condition::Csrs,
            maneuver: Maneuver::Orders(crate::maneuver::OrderSchedule {
                origin: "test".into(),
                duration_s: Some(100.0),
                orders: Vec::new(),
            }),
            characteristic: "head reach".into(),
            percent: 10.0,
        };
        assert_eq!(
            sweep(&file, &orders, &never).map(|_| ()),
            Err(SensitivityError::NoCharacteristics)
        );
    }

    #[test]
    fn a_base_run_without_the_characteristic_stops_the_sweep() {
        // No rudder, no turn: the tactical diameter is never reached.
        let spec = SweepSpec {
            condition: Condition::Csrs,
            maneuver: maneuver("turning:0"),
            characteristic: "tactical diameter".into(),
            percent: 10.0,
        };
        let never = |_: usize, _: usize| panic!("no progress expected");
        assert_eq!(
            sweep(&tanker(), &spec, &never).map(|_| ()),
            Err(SensitivityError::BaseNotReached(
                Characteristic::TacticalDiameter
            ))
        );
        let mut invalid = tanker();
        invalid.rudder.k_LR = -1.0;
        let Err(SensitivityError::InvalidShip(message)) = sweep(&invalid, &spec, &never) else {
            panic!("an invalid ship was swept");
        };
        assert!(message.contains("rudder.k_LR"), "{message}");
    }
}
