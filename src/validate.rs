//! Reproduction of the paper's Table 4 (zigzags) and Table 5 (turning circles): every
//! row is simulated and compared with the printed values, cell by cell.

pub mod readings;

use std::sync::OnceLock;

use rayon::prelude::*;
use serde::Serialize;
use thiserror::Error;

use crate::characteristics::{Characteristic, Characteristics};
use crate::condition::Condition;
use crate::maneuver::turning::Turning;
use crate::maneuver::zigzag::Zigzag;
use crate::maneuver::{Maneuver, ManeuverError, RunSetup, simulate};
use crate::model::ship::Ship;
use crate::simulation::Integrator;

/// The paper's Tables 4 and 5 as shipped with Quadrant (`assets/reference/`).
pub const TABLE4_CSV: &str = include_str!("../assets/reference/tanker_table4_zigzag.csv");
pub const TABLE5_CSV: &str = include_str!("../assets/reference/tanker_table5_turning.csv");

#[derive(Debug, Error)]
pub enum ValidateError {
    #[error("{origin}:{line}: {message}")]
    Reference {
        origin: String,
        line: usize,
        message: String,
    },
    #[error("{row}: {source}")]
    Run {
        row: String,
        #[source]
        source: ManeuverError,
    },
}

/// One compared cell.
#[derive(Debug, Clone, Serialize)]
pub struct Cell {
    pub column: String,
    pub paper: f64,
    pub simulated: Option<f64>,
    /// |simulated - paper| / |paper| in percent; None where the run lacks the value.
    pub abs_err_pct: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// The row's identifying columns, e.g. condition CPRM, delta_m_deg 20, psi_s_deg 20.
    pub condition: String,
    pub label: String,
    pub cells: Vec<Cell>,
}

#[derive(Debug, Clone, Serialize)]
pub struct TableReport {
    pub median_abs_err_pct: f64,
    pub max_abs_err_pct: f64,
    pub rows: Vec<Row>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ValidationReport {
    pub table4: TableReport,
    pub table5: TableReport,
}

/// A row of a reference table: the maneuver it describes and the printed values.
struct ReferenceRow {
    condition: Condition,
    maneuver: Maneuver,
    label: String,
    values: Vec<(String, f64)>,
}

/// Reads a reference table whose first `keys` columns identify the run.
fn read_reference(
    csv_text: &str,
    origin: &str,
    keys: usize,
    maneuver: impl Fn(&[f64]) -> Maneuver,
) -> Result<Vec<ReferenceRow>, ValidateError> {
    let mut reader = csv::Reader::from_reader(csv_text.as_bytes());
    let fail = |line: usize, message: String| ValidateError::Reference {
        origin: origin.to_string(),
        line,
        message,
    };
    let headers = reader
        .headers()
        .map_err(|e| fail(1, e.to_string()))?
        .clone();
    let mut rows = Vec::new();
    for (index, record) in reader.records().enumerate() {
        let line = index + 2;
        let record = record.map_err(|e| fail(line, e.to_string()))?;
        let condition: Condition = record
            .get(0)
            .unwrap_or_default()
            .parse()
            .map_err(|e: String| fail(line, format!("column `condition`: {e}")))?;
        let mut numbers = Vec::new();
        let mut values = Vec::new();
        for (column, cell) in headers.iter().zip(record.iter()).skip(1) {
            if cell.trim().is_empty() {
                continue;
            }
            let value: f64 = cell
                .trim()
                .parse()
                .map_err(|_| fail(line, format!("column `{column}`: `{cell}` is not a number")))?;
            if numbers.len() < keys - 1 {
                numbers.push(value);
            } else {
                values.push((column.to_string(), value));
            }
        }
        if numbers.len() < keys - 1 {
            return Err(fail(
                line,
                format!("the first {keys} columns must identify the run"),
            ));
        }
        let label = headers
            .iter()
            .zip(record.iter())
            .take(keys)
            .map(|(h, v)| format!("{h}={v}"))
            .collect::<Vec<_>>()
            .join(" ");
        rows.push(ReferenceRow {
            condition,
            maneuver: maneuver(&numbers),
            label,
            values,
        });
    }
    Ok(rows)
}

/// Table 4's rows: zigzags keyed by delta_m and psi_s (deg), starboard first.
fn read_table4(csv_text: &str, origin: &str) -> Result<Vec<ReferenceRow>, ValidateError> {
    read_reference(csv_text, origin, 3, |k| {
        Maneuver::Zigzag(Zigzag {
            rudder_angle_rad: k[0].to_radians(),
            heading_switch_rad: k[1].to_radians(),
            port_first: false,
        })
    })
}

/// Table 5's rows: turning circles keyed by the rudder angle (deg).
fn read_table5(csv_text: &str, origin: &str) -> Result<Vec<ReferenceRow>, ValidateError> {
    read_reference(csv_text, origin, 2, |k| {
        Maneuver::Turning(Turning {
            rudder_angle_rad: k[0].to_radians(),
        })
    })
}

fn compare(
    ship: &Ship,
    rows: Vec<ReferenceRow>,
    integrator: Integrator,
) -> Result<TableReport, ValidateError> {
    let compared: Result<Vec<Row>, ValidateError> = rows
        .into_par_iter()
        .map(|row| {
            let mut setup = RunSetup::new(ship, row.condition, row.maneuver.clone());
            setup.integrator = integrator;
            let run = simulate(ship, &setup).map_err(|source| ValidateError::Run {
                row: row.label.clone(),
                source,
            })?;
            let characteristics = Characteristics::of(&run);
            let cells = row
                .values
                .iter()
                .map(|(column, paper)| {
                    let simulated =
                        Characteristic::from_key(column).and_then(|c| characteristics.get(c));
                    Cell {
                        column: column.clone(),
                        paper: *paper,
                        simulated,
                        abs_err_pct: simulated.map(|s| 100.0 * (s - paper).abs() / paper.abs()),
                    }
                })
                .collect();
            Ok(Row {
                condition: row.condition.to_string(),
                label: row.label,
                cells,
            })
        })
        .collect();
    let rows = compared?;
    // A cell the simulation could not produce counts as an infinite error.
    let mut errors: Vec<f64> = rows
        .iter()
        .flat_map(|r| {
            r.cells
                .iter()
                .map(|c| c.abs_err_pct.unwrap_or(f64::INFINITY))
        })
        .collect();
    errors.sort_by(f64::total_cmp);
    Ok(TableReport {
        median_abs_err_pct: median(&errors),
        max_abs_err_pct: errors.last().copied().unwrap_or(0.0),
        rows,
    })
}

fn median(sorted: &[f64]) -> f64 {
    match sorted.len() {
        0 => 0.0,
        n if n % 2 == 1 => sorted[n / 2],
        n => 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]),
    }
}

/// The reference tables' text: Table 4 and Table 5, with the names used in messages.
pub struct ReferenceTables<'a> {
    pub table4: (&'a str, &'a str),
    pub table5: (&'a str, &'a str),
}

impl Default for ReferenceTables<'static> {
    fn default() -> Self {
        Self {
            table4: (TABLE4_CSV, "tanker_table4_zigzag.csv"),
            table5: (TABLE5_CSV, "tanker_table5_turning.csv"),
        }
    }
}

/// Simulates every row of both tables for `ship` (the tanker).
pub fn validate(
    ship: &Ship,
    tables: &ReferenceTables<'_>,
) -> Result<ValidationReport, ValidateError> {
    validate_with(ship, tables, Integrator::default())
}

/// [`validate`] with the given integrator, e.g. a fine fixed-step reference.
pub fn validate_with(
    ship: &Ship,
    tables: &ReferenceTables<'_>,
    integrator: Integrator,
) -> Result<ValidationReport, ValidateError> {
    let zigzags = read_table4(tables.table4.0, tables.table4.1)?;
    let turns = read_table5(tables.table5.0, tables.table5.1)?;
    let (table4, table5) = rayon::join(
        || compare(ship, zigzags, integrator),
        || compare(ship, turns, integrator),
    );
    Ok(ValidationReport {
        table4: table4?,
        table5: table5?,
    })
}

/// The ship of the paper's tables (the name in `ships/tanker.toml`).
pub const PAPER_SHIP_NAME: &str = "HSVA tanker (model 2507)";
/// The approach speed of every row of Tables 4 and 5, in knots.
pub const PAPER_SPEED_KN: f64 = 15.0;

/// The paper's printed characteristics for a run, where they apply: the paper's
/// tanker at its 15 kn approach speed, in a condition and maneuver that Table 4 or
/// Table 5 has a row for. None for any other ship, speed, condition or maneuver.
pub fn paper_reference(
    ship_name: &str,
    approach_speed_kn: f64,
    condition: Condition,
    maneuver: &Maneuver,
) -> Option<Vec<(String, f64)>> {
    let applies = ship_name == PAPER_SHIP_NAME && (approach_speed_kn - PAPER_SPEED_KN).abs() < 1e-9;
    if !applies {
        return None;
    }
    paper_values(condition, maneuver)
}

/// The paper's printed characteristics for a maneuver of the tanker at 15 kn, where
/// Table 4 or Table 5 has that row.
pub fn paper_values(condition: Condition, maneuver: &Maneuver) -> Option<Vec<(String, f64)>> {
    // Parsed once: the app's characteristics view asks at every frame.
    static TABLE4: OnceLock<Vec<ReferenceRow>> = OnceLock::new();
    static TABLE5: OnceLock<Vec<ReferenceRow>> = OnceLock::new();
    // The bundled tables are tested to parse; were one not to, it would have no rows.
    let rows = match maneuver {
        Maneuver::Zigzag(_) => {
            TABLE4.get_or_init(|| read_table4(TABLE4_CSV, "table 4").unwrap_or_default())
        }
        Maneuver::Turning(_) => {
            TABLE5.get_or_init(|| read_table5(TABLE5_CSV, "table 5").unwrap_or_default())
        }
        _ => return None,
    };
    let same = |a: f64, b: f64| (a - b).abs() < 1e-9;
    rows.iter()
        .find(|row| {
            row.condition == condition
                && match (&row.maneuver, maneuver) {
                    (Maneuver::Zigzag(a), Maneuver::Zigzag(b)) => {
                        same(a.rudder_angle_rad, b.rudder_angle_rad)
                            && same(a.heading_switch_rad, b.heading_switch_rad)
                    }
                    (Maneuver::Turning(a), Maneuver::Turning(b)) => {
                        same(a.rudder_angle_rad, b.rudder_angle_rad)
                    }
                    _ => false,
                }
        })
        .map(|row| row.values.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_rows_are_found_by_condition_and_maneuver() {
        let turn = Maneuver::Turning(Turning {
            rudder_angle_rad: (-35f64).to_radians(),
        });
        let values = paper_values(Condition::Csrs, &turn).unwrap_or_default();
        assert!(values.contains(&("tactical_diameter_m".to_string(), 1167.0)));
        let zigzag = Maneuver::Zigzag(Zigzag {
            rudder_angle_rad: 20f64.to_radians(),
            heading_switch_rad: 20f64.to_radians(),
            port_first: false,
        });
        let values = paper_values(Condition::Cprm, &zigzag).unwrap_or_default();
        assert!(values.contains(&("alpha_01_deg".to_string(), 8.5)));
        assert!(paper_values(Condition::Cprs, &zigzag).is_none());
        let odd = Maneuver::Turning(Turning {
            rudder_angle_rad: 7f64.to_radians(),
        });
        assert!(paper_values(Condition::Csrs, &odd).is_none());
    }

    #[test]
    fn the_paper_applies_to_its_tanker_at_15_kn_only() {
        let turn = Maneuver::Turning(Turning {
            rudder_angle_rad: (-35f64).to_radians(),
        });
        let tanker = crate::ship::io::bundled_tanker().expect("the bundled tanker loads");
        assert_eq!(tanker.name, PAPER_SHIP_NAME);
        assert_eq!(tanker.approach_speed_kn, PAPER_SPEED_KN);
        let values = paper_reference(&tanker.name, 15.0, Condition::Csrs, &turn);
        assert_eq!(values, paper_values(Condition::Csrs, &turn));
        assert!(values.is_some());
        assert!(paper_reference(&tanker.name, 14.0, Condition::Csrs, &turn).is_none());
        assert!(paper_reference("Mariner", 15.0, Condition::Csrs, &turn).is_none());
        let zigzag = Maneuver::Zigzag(Zigzag {
            rudder_angle_rad: 20f64.to_radians(),
            heading_switch_rad: 20f64.to_radians(),
            port_first: false,
        });
        assert!(paper_reference(PAPER_SHIP_NAME, 15.0, Condition::Cprm, &zigzag).is_some());
        assert!(paper_reference(PAPER_SHIP_NAME, 15.0, Condition::Cprs, &zigzag).is_none());
    }
}
