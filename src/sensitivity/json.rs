//! A sweep's matrix as JSON, as `quadrant sensitivity --all --json` prints it and the
//! Python package reads it.

use crate::sensitivity::matrix::Matrix;
use crate::sensitivity::runs::LeftOutReason;

/// `--all --json`: the columns with their unperturbed values, each row's elasticities
/// by characteristic key, and what was not swept.
pub fn matrix_json(matrix: &Matrix) -> serde_json::Value {
    let columns: Vec<serde_json::Value> = matrix
        .characteristics
        .iter()
        .zip(&matrix.base)
        .map(|(c, b)| serde_json::json!({"key": c.key(), "title": c.title(), "unit": c.unit(), "base": b}))
        .collect();
    let rows: Vec<serde_json::Value> = matrix
        .rows
        .iter()
        .map(|row| {
            let elasticities: serde_json::Map<String, serde_json::Value> = matrix
                .characteristics
                .iter()
                .zip(&row.elasticities)
                .map(|(c, e)| (c.key().to_string(), e.map_or(serde_json::Value::Null, serde_json::Value::from)))
                .collect();
            serde_json::json!({"key": row.key, "symbol": row.symbol, "group": row.group.title(), "elasticities": elasticities})
        })
        .collect();
    let left_out: Vec<serde_json::Value> = matrix
        .left_out
        .iter()
        .map(|l| {
            let reason = match l.reason {
                LeftOutReason::Zero => "zero",
                LeftOutReason::Dimension => "main dimension",
            };
            serde_json::json!({"key": l.key, "symbol": l.symbol, "reason": reason})
        })
        .collect();
    serde_json::json!({
        "percent": matrix.percent,
        "characteristics": columns,
        "rows": rows,
        "left_out": left_out,
    })
}
