//! The adaptive integrator against a fine fixed-step reference: every characteristic of
//! the validation set (Tables 4 and 5) and of the crashbacks within 0.1 %.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use common::tanker;
use quadrant::characteristics::Characteristics;
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::simulation::Integrator;
use quadrant::validate::{ReferenceTables, ValidationReport, validate_with};

const REFERENCE: Integrator = Integrator::Rk4 { step_s: 0.05 };
const AGREEMENT: f64 = 1e-3;

/// (what, adaptive, reference) for every simulated cell of both tables.
fn cells(adaptive: &ValidationReport, reference: &ValidationReport) -> Vec<(String, f64, f64)> {
    let mut out = Vec::new();
    for (a, r) in [
        (&adaptive.table4, &reference.table4),
        (&adaptive.table5, &reference.table5),
    ] {
        for (row_a, row_r) in a.rows.iter().zip(&r.rows) {
            for (cell_a, cell_r) in row_a.cells.iter().zip(&row_r.cells) {
                let what = format!("{} {}", row_a.label, cell_a.column);
                out.push((
                    what,
                    cell_a.simulated.unwrap_or(f64::NAN),
                    cell_r.simulated.unwrap_or(f64::NAN),
                ));
            }
        }
    }
    out
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn validation_set_agrees_with_the_fine_fixed_step_reference() {
    let ship = tanker();
    let tables = ReferenceTables::default();
    let adaptive = validate_with(&ship, &tables, Integrator::default()).unwrap();
    let reference = validate_with(&ship, &tables, REFERENCE).unwrap();
    let cells = cells(&adaptive, &reference);
    assert_eq!(cells.len(), 18 * 11 - 2 + 32 * 12);
    let worst = cells
        .iter()
        .map(|(what, a, r)| (relative(*a, *r), what, a, r))
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .unwrap();
    eprintln!(
        "largest difference: {:.2e} ({}: {} vs {})",
        worst.0, worst.1, worst.2, worst.3
    );
    for (what, a, r) in &cells {
        assert!(
            relative(*a, *r) <= AGREEMENT,
            "{what}: {a} vs reference {r}"
        );
    }
}

#[test]
fn crashbacks_agree_with_the_fine_fixed_step_reference() {
    let ship = tanker();
    for spec in ["crashback:0", "crashback:-35"] {
        let columns = |integrator: Integrator| {
            let mut setup = RunSetup::new(&ship, Condition::Csrs, Maneuver::parse(spec).unwrap());
            setup.integrator = integrator;
            Characteristics::of(&simulate(&ship, &setup).unwrap()).values()
        };
        let (adaptive, reference) = (columns(Integrator::default()), columns(REFERENCE));
        // Five stopping figures and the two reaches in ship lengths.
        assert_eq!(adaptive.len(), 7);
        for ((name, a), (_, r)) in adaptive.into_iter().zip(reference) {
            let (a, r) = (a.unwrap(), r.unwrap());
            eprintln!("{spec} {name}: {a} vs {r} ({:.2e})", relative(a, r));
            assert!(
                relative(a, r) <= AGREEMENT,
                "{spec} {name}: {a} vs reference {r}"
            );
        }
    }
}
