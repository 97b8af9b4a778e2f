//! The package's exceptions: one per kind of failure, each carrying the one-line message
//! the command line prints after `error: `.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    quadrant,
    QuadrantError,
    PyException,
    "Base of every error Quadrant raises."
);
create_exception!(
    quadrant,
    ShipFileError,
    QuadrantError,
    "A ship file that cannot be read, parsed, validated or written."
);
create_exception!(
    quadrant,
    SpecError,
    QuadrantError,
    "A condition, maneuver specification or argument that is not valid."
);
create_exception!(
    quadrant,
    CoefficientError,
    QuadrantError,
    "An unknown coefficient key, or an edit that breaks a physical rule."
);
create_exception!(
    quadrant,
    SimulationError,
    QuadrantError,
    "A run that cannot start or that stops (no self-propulsion point, a blow-up)."
);
create_exception!(
    quadrant,
    ValidateError,
    QuadrantError,
    "The paper's reference tables cannot be reproduced."
);

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("QuadrantError", py.get_type::<QuadrantError>())?;
    m.add("ShipFileError", py.get_type::<ShipFileError>())?;
    m.add("SpecError", py.get_type::<SpecError>())?;
    m.add("CoefficientError", py.get_type::<CoefficientError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("ValidateError", py.get_type::<ValidateError>())?;
    Ok(())
}

/// The message as one line, as the CLI prints it.
pub fn one_line(message: impl std::fmt::Display) -> String {
    message.to_string().replace('\n', " ")
}

pub fn ship_file_error(e: impl std::fmt::Display) -> PyErr {
    ShipFileError::new_err(one_line(e))
}

pub fn spec_error(e: impl std::fmt::Display) -> PyErr {
    SpecError::new_err(one_line(e))
}

pub fn coefficient_error(e: impl std::fmt::Display) -> PyErr {
    CoefficientError::new_err(one_line(e))
}

pub fn simulation_error(e: impl std::fmt::Display) -> PyErr {
    SimulationError::new_err(one_line(e))
}

pub fn validate_error(e: impl std::fmt::Display) -> PyErr {
    ValidateError::new_err(one_line(e))
}
