//! Reproduction of the paper's Tables 4 and 5 (the issue's acceptance thresholds).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::tanker;
use quadrant::model::rudder::TableReading;
use quadrant::model::ship::Ship;
use quadrant::validate::readings::{
    column_means, compare_readings, signed_error_pct, summary_markdown,
};
use quadrant::validate::{ReferenceTables, TableReport, ValidationReport, validate};

/// The tanker with its rudder table read as `reading` says.
fn tanker_read(reading: TableReading) -> Ship {
    let mut ship = tanker();
    ship.rudder.table = ship.rudder.table.with_reading(reading);
    ship
}

fn validated(reading: TableReading) -> ValidationReport {
    validate(&tanker_read(reading), &ReferenceTables::default()).unwrap()
}

#[test]
fn the_tanker_file_reads_its_table_smoothly() {
    assert_eq!(tanker().rudder.table.reading(), TableReading::Pchip);
}

#[test]
fn the_smooth_reading_meets_the_issue_22_targets() {
    let report = validated(TableReading::Pchip);
    let (t4, t5) = (&report.table4, &report.table5);
    assert!(
        t4.median_abs_err_pct <= 0.35,
        "Table 4 median {}",
        t4.median_abs_err_pct
    );
    assert!(
        t5.median_abs_err_pct <= 0.25,
        "Table 5 median {}",
        t5.median_abs_err_pct
    );
}

#[test]
fn the_linear_reading_reproduces_the_validation_before_the_choice_existed() {
    // `quadrant validate --json` as it printed before `rudder.table.interpolation`
    // existed, when every table was read with straight lines.
    let json = serde_json::to_string_pretty(&validated(TableReading::Linear)).unwrap() + "\n";
    assert_eq!(json, include_str!("goldens/validate_linear.json"));
}

#[test]
fn docs_model_md_quotes_the_comparison_of_the_readings() {
    // The table under "Reading Table 3 between its points" is the first part of
    // `quadrant validate --compare-readings`, verbatim.
    let comparison = compare_readings(&tanker(), &ReferenceTables::default()).unwrap();
    let summary = summary_markdown(&comparison);
    let docs = include_str!("../docs/model.md");
    assert!(
        docs.contains(&summary),
        "docs/model.md lacks the comparison; it is now:\n{summary}"
    );
    // The reading's effect, column by column, as docs/model.md states it: the
    // zigzag times and the turns' steady speed move toward the paper.
    let means = column_means(&comparison.linear.table4, &comparison.pchip.table4);
    for column in ["T_a_s", "T_c_s", "T_s", "y0_max_m"] {
        let Some(m) = means.iter().find(|m| m.column == column) else {
            panic!("no column {column}");
        };
        assert!(
            m.pchip_pct.abs() < m.linear_pct.abs(),
            "{column}: {} against {}",
            m.pchip_pct,
            m.linear_pct
        );
    }
}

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

/// The signed mean error in percent of `column` over the rows of `table` whose
/// condition is `condition` and whose label contains `label`.
fn signed_mean(table: &TableReport, condition: &str, label: &str, column: &str) -> f64 {
    let errors: Vec<f64> = table
        .rows
        .iter()
        .filter(|r| r.condition == condition && r.label.contains(label))
        .flat_map(|r| &r.cells)
        .filter(|c| c.column == column)
        .filter_map(|c| signed_error_pct(c.paper, c.simulated))
        .collect();
    assert!(!errors.is_empty(), "no {condition} {label} {column}");
    errors.iter().sum::<f64>() / errors.len() as f64
}

#[test]
fn docs_model_md_names_the_residual() {
    // The numbers of "What stays unexplained" in docs/model.md, Section 9, from the
    // cells of `quadrant validate --compare-readings`.
    let c = compare_readings(&tanker(), &ReferenceTables::default()).unwrap();
    let (lin5, cub5) = (&c.linear.table5, &c.pchip.table5);
    let cub4 = &c.pchip.table4;
    let one = |v: f64| format!("{v:+.1}");
    let u = "U_steady_kn";
    assert_eq!(one(signed_mean(cub5, "CSRS", "", u)), "-0.7");
    assert_eq!(one(signed_mean(lin5, "CSRS", "", u)), "-1.3");
    assert_eq!(one(signed_mean(cub5, "CPRM", "", u)), "-0.2");
    assert_eq!(one(signed_mean(lin5, "CPRM", "", u)), "-0.6");
    let r = "R_steady_m";
    assert_eq!(one(signed_mean(cub5, "CSRS", "", r)), "-0.7");
    assert_eq!(format!("{:+.2}", signed_mean(cub5, "CPRM", "", r)), "-0.35");
    assert_eq!(one(signed_mean(lin5, "CSRS", "", r)), "-0.5");
    assert_eq!(one(signed_mean(lin5, "CPRM", "", r)), "-0.1");
    let five = "delta_m_deg=5 ";
    assert_eq!(one(signed_mean(cub4, "CPRM", five, "T_b1_s")), "-1.1");
    assert_eq!(one(signed_mean(cub4, "CPRM", five, "alpha_02_deg")), "+0.9");
    assert_eq!(one(signed_mean(cub4, "CSRS", five, "alpha_02_deg")), "-0.8");
    let t_a = signed_mean(cub4, "CSRS", "delta_m_deg=35 psi_s_deg=10", "T_a_s");
    assert_eq!(one(t_a), "+2.4");
    assert_eq!(format!("{:.2}", cub4.max_abs_err_pct), format!("{t_a:.2}"));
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
