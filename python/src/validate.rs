//! `quadrant.validate()`: the paper's Tables 4 and 5 reproduced, the numbers of
//! `quadrant validate --json`.

use pyo3::prelude::*;

use quadrant::model::ship::Ship;
use quadrant::ship::io::bundled_tanker;
use quadrant::validate::{ReferenceTables, validate as validate_tables};

use crate::errors::{ship_file_error, validate_error};

/// The report as `validate --json` prints it, parsed by Python's json module (so the
/// floats are the CLI's, digit for digit).
#[pyfunction]
pub fn validate(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let ship = Ship::from_file(&bundled_tanker().map_err(ship_file_error)?);
    let report = py
        .detach(|| validate_tables(&ship, &ReferenceTables::default()))
        .map_err(validate_error)?;
    let text = serde_json::to_string(&report).map_err(validate_error)?;
    py.import("json")?.getattr("loads")?.call1((text,))
}
