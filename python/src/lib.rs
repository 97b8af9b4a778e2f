//! The Python package `quadrant`: Quadrant's core (ships, runs, the paper's tables)
//! through PyO3. Each function calls the same library functions as the command line,
//! so the numbers are the CLI's, and releases the GIL while it simulates.

mod errors;
mod monte_carlo;
mod run;
mod ship;
mod studies;
mod validate;

use pyo3::prelude::*;

#[pymodule]
fn _quadrant(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<ship::PyShip>()?;
    m.add_class::<run::PyRun>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(validate::validate, m)?)?;
    m.add_function(wrap_pyfunction!(studies::trials, m)?)?;
    m.add_function(wrap_pyfunction!(studies::sensitivity, m)?)?;
    m.add_function(wrap_pyfunction!(studies::spp, m)?)?;
    m.add_function(wrap_pyfunction!(monte_carlo::montecarlo, m)?)?;
    Ok(())
}
