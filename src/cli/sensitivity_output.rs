//! What `quadrant sensitivity` prints and writes: the ranking of one characteristic
//! and the matrix of every characteristic, as tables, CSV and JSON.

use quadrant::characteristics::Characteristic;
use quadrant::sensitivity::Sweep;
use quadrant::sensitivity::matrix::{Matrix, Unusable};
use quadrant::sensitivity::runs::{LeftOut, LeftOutReason};
use quadrant::trials::Criterion;

/// A number for the CSV; empty where there is none.
fn cell(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| v.to_string())
}

fn csv_bytes(rows: impl IntoIterator<Item = Vec<String>>) -> Result<Vec<u8>, String> {
    let format_error = |e: csv::Error| format!("cannot format the CSV: {e}");
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in rows {
        writer.write_record(&row).map_err(format_error)?;
    }
    writer
        .into_inner()
        .map_err(|e| format!("cannot format the CSV: {e}"))
}

/// The line naming what was not swept, if anything.
fn left_out_line(left_out: &[LeftOut]) -> Option<String> {
    let names = |reason: LeftOutReason| {
        left_out
            .iter()
            .filter(|l| l.reason == reason)
            .map(|l| l.symbol.as_str())
            .collect::<Vec<_>>()
    };
    let zero = names(LeftOutReason::Zero);
    let dimensions = names(LeftOutReason::Dimension);
    let mut parts = Vec::new();
    if !zero.is_empty() {
        parts.push(format!(
            "at 0, with no relative change: {}",
            zero.join(", ")
        ));
    }
    if !dimensions.is_empty() {
        parts.push(format!(
            "main dimensions (--dimensions sweeps them): {}",
            dimensions.join(", ")
        ));
    }
    (!parts.is_empty()).then(|| format!("not swept: {}", parts.join("; ")))
}

/// One row per swept coefficient: its values, the characteristic at each side, the
/// changes in % and the elasticity.
pub fn sweep_csv(result: &Sweep) -> Result<Vec<u8>, String> {
    let name = result.characteristic;
    let header = [
        "key",
        "symbol",
        "group",
        "base_value",
        "value_minus",
        "value_plus",
        &format!("{name}_minus"),
        &format!("{name}_plus"),
        "change_minus_percent",
        "change_plus_percent",
        "elasticity",
        "error",
    ]
    .map(str::to_string)
    .to_vec();
    let rows = result.rows.iter().map(|row| {
        vec![
            row.key.clone(),
            row.symbol.clone(),
            row.group.title().to_string(),
            row.base_value.to_string(),
            row.minus.coefficient_value.to_string(),
            row.plus.coefficient_value.to_string(),
            cell(row.minus.characteristic.as_ref().ok().copied()),
            cell(row.plus.characteristic.as_ref().ok().copied()),
            cell(row.minus.change_percent(result.base)),
            cell(row.plus.change_percent(result.base)),
            cell(row.elasticity(result.base, result.percent)),
            row.error(result.percent).unwrap_or_default(),
        ]
    });
    csv_bytes(std::iter::once(header).chain(rows))
}

/// Every swept coefficient, largest |elasticity| first, with the change of the
/// characteristic in % at each side and the elasticity; for a criterion's margin,
/// which may lie near 0, also the changes in its unit.
pub fn sweep_table(result: &Sweep, context: &str) -> String {
    let p = result.percent;
    let margin = Criterion::of_margin(result.characteristic).is_some();
    let unit = result.characteristic.unit();
    let mut out = format!(
        "{context}: {} = {:.4} unperturbed; each coefficient moved by -{p} % and +{p} %, \
         ranked by |elasticity| E = (dy/y)/(dc/c)\n",
        result.characteristic.label(),
        result.base
    );
    out += &format!(
        "  {:<22} {:<26} {:>12} {:>12} {:>9}",
        "coefficient",
        "group",
        format!("at -{p} %"),
        format!("at +{p} %"),
        "E"
    );
    if margin {
        out += &format!(
            " {:>14} {:>14}",
            format!("Δ at -{p} %"),
            format!("Δ at +{p} %")
        );
    }
    out.push('\n');
    let absolute = |side: &quadrant::sensitivity::Side| {
        side.characteristic
            .as_ref()
            .ok()
            .map_or("-".to_string(), |v| {
                format!("{:+.4} {unit}", v - result.base)
            })
    };
    let change = |value: Option<f64>| value.map_or("-".to_string(), |v| format!("{v:+.3} %"));
    for row in &result.rows {
        let elasticity = row
            .elasticity(result.base, p)
            .map_or("-".to_string(), |e| format!("{e:+.4}"));
        out += &format!(
            "  {:<22} {:<26} {:>12} {:>12} {:>9}",
            row.symbol,
            row.group.title(),
            change(row.minus.change_percent(result.base)),
            change(row.plus.change_percent(result.base)),
            elasticity
        );
        if margin {
            out += &format!(" {:>14} {:>14}", absolute(&row.minus), absolute(&row.plus));
        }
        if let Some(error) = row.error(p) {
            out += &format!("  ({error})");
        }
        out.push('\n');
    }
    if let Some(line) = left_out_line(&result.left_out) {
        out += &line;
        out.push('\n');
    }
    out
}

/// The matrix: one row per coefficient, one elasticity column per characteristic.
pub fn matrix_csv(matrix: &Matrix) -> Result<Vec<u8>, String> {
    let mut header: Vec<String> = ["key", "symbol", "group"].map(str::to_string).to_vec();
    header.extend(
        matrix
            .characteristics
            .iter()
            .map(|c| format!("E_{}", c.key())),
    );
    let rows = matrix.rows.iter().map(|row| {
        let mut cells = vec![
            row.key.clone(),
            row.symbol.clone(),
            row.group.title().to_string(),
        ];
        cells.extend(row.elasticities.iter().map(|e| cell(*e)));
        cells
    });
    csv_bytes(std::iter::once(header).chain(rows))
}

/// The matrix as a table, each column headed by its characteristic's symbol.
pub fn matrix_table(matrix: &Matrix, context: &str) -> String {
    let mut out = format!(
        "{context}: elasticities E = (dy/y)/(dc/c) from ±{} % runs; largest |E| first\n",
        matrix.percent
    );
    out += &format!("  {:<22}", "coefficient");
    for c in &matrix.characteristics {
        out += &format!(" {:>9}", short(*c));
    }
    out.push('\n');
    for row in &matrix.rows {
        out += &format!("  {:<22}", row.symbol);
        for e in &row.elasticities {
            out += &format!(" {:>9}", e.map_or("-".to_string(), |e| format!("{e:+.3}")));
        }
        out.push('\n');
    }
    out += "  columns: ";
    out += &matrix
        .characteristics
        .iter()
        .zip(&matrix.base)
        .map(|(c, b)| format!("{} = {} ({b:.4} unperturbed)", short(*c), c.label()))
        .collect::<Vec<_>>()
        .join("; ");
    out.push('\n');
    for (c, why) in &matrix.unusable {
        let reason = match why {
            Unusable::NotReached => "the unperturbed run does not reach it",
            Unusable::Zero => "it is 0 unperturbed",
        };
        out += &format!("  no column for {}: {reason}\n", c.label());
    }
    if let Some(line) = left_out_line(&matrix.left_out) {
        out += &line;
        out.push('\n');
    }
    out
}

/// A column head of at most 9 characters: the symbol, or the key; for a criterion's
/// margin "m_" and the criterion in brief (the table's last line spells it out).
fn short(c: Characteristic) -> String {
    let name = match Criterion::of_margin(c) {
        Some(Criterion::Advance) => "m_adv",
        Some(Criterion::TacticalDiameter) => "m_TD",
        Some(Criterion::InitialTurningReach) => "m_IT",
        Some(Criterion::Zigzag10FirstOvershoot) => "m_z10_1",
        Some(Criterion::Zigzag10SecondOvershoot) => "m_z10_2",
        Some(Criterion::Zigzag20FirstOvershoot) => "m_z20_1",
        Some(Criterion::StoppingTrackReach) => "m_stop",
        None if c.symbol().is_empty() => c.key(),
        None => c.symbol(),
    };
    name.chars().take(9).collect()
}
