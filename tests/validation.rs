//! Reproduction of the paper's Tables 4 and 5 (the acceptance thresholds).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::tanker;
use quadrant::validate::{ReferenceTables, validate};

#[test]
fn tables_4_and_5_are_reproduced() {
    let report = validate(&tanker(), &ReferenceTables::default()).unwrap();
    let t4 = &report.table4;
    let t5 = &report.table5;
    assert_eq!(t4.rows.len(), 18);
    assert_eq!(t5.rows.len(), 32);
    // Every non-blank cell was simulated: 18 rows of 11 columns less the two blank T.
    let cells: usize = t4.rows.iter().map(|r| r.cells.len()).sum();
    assert_eq!(cells, 18 * 11 - 2);
    assert!(
        t4.rows
            .iter()
            .flat_map(|r| &r.cells)
            .all(|c| c.simulated.is_some())
    );
    assert!(
        t4.median_abs_err_pct <= 1.0,
        "Table 4 median {}",
        t4.median_abs_err_pct
    );
    assert!(
        t4.max_abs_err_pct <= 4.0,
        "Table 4 max {}",
        t4.max_abs_err_pct
    );
    assert!(
        t5.median_abs_err_pct <= 1.0,
        "Table 5 median {}",
        t5.median_abs_err_pct
    );
    assert!(
        t5.max_abs_err_pct <= 3.0,
        "Table 5 max {}",
        t5.max_abs_err_pct
    );
}

#[test]
fn a_broken_reference_row_names_file_and_line() {
    let bad = "condition,delta_deg,advance_m\nCPRM,5.0,2603\nXXXX,5.0,1\n";
    let tables = ReferenceTables {
        table4: (quadrant::validate::TABLE4_CSV, "t4.csv"),
        table5: (bad, "t5.csv"),
    };
    let message = validate(&tanker(), &tables)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(message.starts_with("t5.csv:3:"), "{message}");
    assert!(message.contains("XXXX"), "{message}");
}
