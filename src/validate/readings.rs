//! Tables 4 and 5 under both readings of the rudder table (straight lines and the
//! shape-preserving cubic, `src/model/pchip.rs`), with the signed mean error of
//! each column: the evidence for the tanker's `rudder.table.interpolation`.

use super::{ReferenceTables, TableReport, ValidateError, ValidationReport, validate};
use crate::model::rudder::TableReading;
use crate::model::ship::Ship;

/// Both tables validated once per reading of the same points.
#[derive(Debug, Clone)]
pub struct ReadingComparison {
    pub linear: ValidationReport,
    pub pchip: ValidationReport,
}

/// One column's signed mean error, 100 (simulated - paper) / |paper| averaged over
/// the rows that print it, under each reading.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnMean {
    pub column: String,
    pub cells: usize,
    pub linear_pct: f64,
    pub pchip_pct: f64,
}

/// Validates `ship` with its rudder table read straight and smooth.
pub fn compare_readings(
    ship: &Ship,
    tables: &ReferenceTables<'_>,
) -> Result<ReadingComparison, ValidateError> {
    let read = |reading: TableReading| {
        let mut variant = ship.clone();
        variant.rudder.table = ship.rudder.table.with_reading(reading);
        validate(&variant, tables)
    };
    Ok(ReadingComparison {
        linear: read(TableReading::Linear)?,
        pchip: read(TableReading::Pchip)?,
    })
}

/// The signed error of a cell in percent; None where the run lacks the value.
pub fn signed_error_pct(paper: f64, simulated: Option<f64>) -> Option<f64> {
    simulated.map(|s| 100.0 * (s - paper) / paper.abs())
}

/// Each column's signed mean error under both readings, in the table's column order.
/// Cells the simulation could not produce are left out of the mean (they already make
/// the median infinite).
pub fn column_means(linear: &TableReport, pchip: &TableReport) -> Vec<ColumnMean> {
    let mut means: Vec<ColumnMean> = Vec::new();
    let mut sums: Vec<(f64, f64, usize)> = Vec::new();
    for (row_l, row_p) in linear.rows.iter().zip(&pchip.rows) {
        for (cell_l, cell_p) in row_l.cells.iter().zip(&row_p.cells) {
            let (Some(l), Some(p)) = (
                signed_error_pct(cell_l.paper, cell_l.simulated),
                signed_error_pct(cell_p.paper, cell_p.simulated),
            ) else {
                continue;
            };
            let index = match means.iter().position(|m| m.column == cell_l.column) {
                Some(i) => i,
                None => {
                    means.push(ColumnMean {
                        column: cell_l.column.clone(),
                        cells: 0,
                        linear_pct: 0.0,
                        pchip_pct: 0.0,
                    });
                    sums.push((0.0, 0.0, 0));
                    means.len() - 1
                }
            };
            sums[index].0 += l;
            sums[index].1 += p;
            sums[index].2 += 1;
        }
    }
    for (mean, (l, p, n)) in means.iter_mut().zip(sums) {
        mean.cells = n;
        mean.linear_pct = l / n as f64;
        mean.pchip_pct = p / n as f64;
    }
    means
}

/// The summary as a Markdown table: per table the median and largest |error|, then
/// each column's signed mean, under both readings. docs/model.md quotes it verbatim.
pub fn summary_markdown(comparison: &ReadingComparison) -> String {
    let mut out = String::new();
    out.push_str("| table, column | cells | linear | pchip |\n|---|---|---|---|\n");
    for (name, linear, pchip) in [
        (
            "Table 4",
            &comparison.linear.table4,
            &comparison.pchip.table4,
        ),
        (
            "Table 5",
            &comparison.linear.table5,
            &comparison.pchip.table5,
        ),
    ] {
        let cells: usize = linear.rows.iter().map(|r| r.cells.len()).sum();
        line(
            &mut out,
            format!(
                "| **{name}** median / max \\|error\\| | {cells} | {:.2} / {:.2} % | {:.2} / {:.2} % |",
                linear.median_abs_err_pct,
                linear.max_abs_err_pct,
                pchip.median_abs_err_pct,
                pchip.max_abs_err_pct
            ),
        );
        for mean in column_means(linear, pchip) {
            line(
                &mut out,
                format!(
                    "| {name} `{}` signed mean | {} | {:+.2} % | {:+.2} % |",
                    mean.column, mean.cells, mean.linear_pct, mean.pchip_pct
                ),
            );
        }
    }
    out
}

/// Every cell under both readings, row by row, after the summary.
pub fn side_by_side(comparison: &ReadingComparison) -> String {
    let mut out = summary_markdown(comparison);
    for (name, linear, pchip) in [
        (
            "Table 4, zigzag maneuvers",
            &comparison.linear.table4,
            &comparison.pchip.table4,
        ),
        (
            "Table 5, turning circles",
            &comparison.linear.table5,
            &comparison.pchip.table5,
        ),
    ] {
        line(
            &mut out,
            format!("\n{name} (signed error = (simulated - paper) / |paper|)"),
        );
        for (row_l, row_p) in linear.rows.iter().zip(&pchip.rows) {
            line(&mut out, format!("  {}", row_l.label));
            line(
                &mut out,
                format!(
                    "    {:<20} {:>10}  {:>10} {:>9}  {:>10} {:>9}",
                    "column", "paper", "linear", "error", "pchip", "error"
                ),
            );
            for (cell_l, cell_p) in row_l.cells.iter().zip(&row_p.cells) {
                let value = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
                let error = |paper: f64, v: Option<f64>| {
                    signed_error_pct(paper, v).map_or("-".to_string(), |e| format!("{e:+.2} %"))
                };
                line(
                    &mut out,
                    format!(
                        "    {:<20} {:>10}  {:>10} {:>9}  {:>10} {:>9}",
                        cell_l.column,
                        cell_l.paper,
                        value(cell_l.simulated),
                        error(cell_l.paper, cell_l.simulated),
                        value(cell_p.simulated),
                        error(cell_p.paper, cell_p.simulated),
                    ),
                );
            }
        }
    }
    out
}

/// Appends `text` and a line break.
fn line(out: &mut String, text: String) {
    out.push_str(&text);
    out.push('\n');
}
