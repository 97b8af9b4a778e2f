//! `quadrant.trials`, `quadrant.sensitivity` and `quadrant.spp`: the studies of the
//! command line, with the same library calls and the same JSON, and the GIL released
//! while they simulate.

use std::sync::atomic::AtomicBool;

use numpy::IntoPyArray;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use quadrant::self_propulsion::self_propulsion_point;
use quadrant::sensitivity::json::matrix_json;
use quadrant::sensitivity::{PERCENT_RANGE, SensitivityError, SweepSetup, run_sweep};
use quadrant::study::StudySubject;
use quadrant::trials::json::report_json;
use quadrant::trials::run_trials;
use quadrant::units::{m_s_to_knots, rps_to_rpm};

use crate::errors::{simulation_error, spec_error};
use crate::run::{approach_speed_m_s, parse_condition};
use crate::ship::PyShip;

/// A JSON value as Python objects, through Python's json module (floats digit for digit).
fn to_python<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).map_err(spec_error)?;
    py.import("json")?.getattr("loads")?.call1((text,))
}

/// The MSC.137 trials with spiral and pull-out, as `quadrant trials --json`.
#[pyfunction]
#[pyo3(signature = (ship, condition = "csrs", speed_kn = None))]
pub fn trials<'py>(
    py: Python<'py>,
    ship: &Bound<'py, PyShip>,
    condition: &str,
    speed_kn: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let ship = ship.get();
    let condition = parse_condition(condition)?;
    let speed_m_s = approach_speed_m_s(ship, speed_kn)?;
    let model = &ship.model;
    let report = py
        .detach(|| run_trials(model, condition, speed_m_s))
        .map_err(simulation_error)?;
    let source = if speed_kn.is_some() {
        "speed_kn"
    } else {
        "the ship file's approach speed"
    };
    to_python(py, &report_json(&report, source))
}

/// Every coefficient moved by -p % and +p %, and the elasticity of every characteristic
/// of the maneuver (or, with `maneuver=None`, every margin of the MSC.137 criteria):
/// `quadrant sensitivity --all --json`, plus the matrix as a NumPy array (rows the
/// coefficients, columns the characteristics, NaN where an elasticity is missing) with
/// its `row_labels` and `column_labels`.
#[pyfunction]
#[pyo3(signature = (ship, condition = "csrs", maneuver = Some("zigzag:20/20"), percent = 10.0, all = true, dimensions = false, speed_kn = None))]
#[allow(clippy::too_many_arguments)]
pub fn sensitivity<'py>(
    py: Python<'py>,
    ship: &Bound<'py, PyShip>,
    condition: &str,
    maneuver: Option<&str>,
    percent: f64,
    all: bool,
    dimensions: bool,
    speed_kn: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    if !all {
        return Err(spec_error(
            "all=False: the package gives the whole matrix; rank one characteristic by \
             sorting its column of `matrix`",
        ));
    }
    let (lo, hi) = PERCENT_RANGE;
    if !(percent > lo && percent < hi) {
        return Err(spec_error(format!(
            "percent={percent} is not a percentage above {lo} and below {hi}"
        )));
    }
    let ship = ship.get();
    let condition = parse_condition(condition)?;
    let (file, subject, spec) = study_subject(ship, speed_kn, maneuver)?;
    let setup = SweepSetup {
        percent,
        include_dimensions: dimensions,
        ..SweepSetup::new(condition, subject)
    };
    let never = AtomicBool::new(false);
    let runs = py
        .detach(|| run_sweep(&file, &setup, &|_, _| {}, &never))
        .map_err(|e: SensitivityError| simulation_error(format!("{spec}: {e}")))?;
    let matrix = runs.matrix();
    let result = to_python(py, &matrix_json(&matrix))?;
    let dict = result.cast::<PyDict>()?;
    let columns = matrix.characteristics.len();
    let mut values = Array2::<f64>::from_elem((matrix.rows.len(), columns), f64::NAN);
    for (i, row) in matrix.rows.iter().enumerate() {
        for (j, e) in row.elasticities.iter().enumerate() {
            if let Some(e) = e {
                values[[i, j]] = *e;
            }
        }
    }
    dict.set_item("matrix", values.into_pyarray(py))?;
    let rows: Vec<&str> = matrix.rows.iter().map(|r| r.key.as_str()).collect();
    dict.set_item("row_labels", rows)?;
    let labels: Vec<&str> = matrix.characteristics.iter().map(|c| c.key()).collect();
    dict.set_item("column_labels", labels)?;
    Ok(result)
}

/// The self-propulsion point, keyed as `quadrant spp --json`.
#[pyfunction]
#[pyo3(signature = (ship, condition = "csrs", speed_kn = None))]
pub fn spp<'py>(
    py: Python<'py>,
    ship: &Bound<'py, PyShip>,
    condition: &str,
    speed_kn: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let ship = ship.get();
    let condition = parse_condition(condition)?;
    let speed = approach_speed_m_s(ship, speed_kn)?;
    let point = self_propulsion_point(&ship.model, condition, speed).map_err(simulation_error)?;
    let dict = PyDict::new(py);
    dict.set_item("condition", condition.to_string())?;
    dict.set_item("speed_kn", m_s_to_knots(speed))?;
    dict.set_item("n_rpm", rps_to_rpm(point.shaft_rate_rps))?;
    dict.set_item("steam_fraction", point.steam_fraction)?;
    dict.set_item("power_fraction", point.power_fraction)?;
    dict.set_item(
        "power_fraction_of_one_turbine",
        point.power_fraction_of_one_turbine,
    )?;
    dict.set_item("propellers", ship.model.propeller.count)?;
    dict.set_item("thrust_kn", point.thrust_n * 1e-3)?;
    dict.set_item("torque_knm", point.propeller_torque_n_m * 1e-3)?;
    Ok(dict)
}

/// The ship file at `speed_kn` (if given), and the study's subject: the maneuver that
/// `maneuver` names, or the MSC.137 trials where it is None, with its spec for messages.
pub(crate) fn study_subject(
    ship: &PyShip,
    speed_kn: Option<f64>,
    maneuver: Option<&str>,
) -> PyResult<(quadrant::ship::file::ShipFile, StudySubject, String)> {
    let mut file = ship.file.clone();
    if let Some(v) = speed_kn {
        approach_speed_m_s(ship, Some(v))?;
        file.approach_speed_kn = v;
    }
    let (subject, spec) = match maneuver {
        Some(text) => (
            quadrant::maneuver::Maneuver::parse(text)
                .map_err(spec_error)?
                .into(),
            text.trim().to_owned(),
        ),
        None => (
            StudySubject::Trials,
            format!("MSC.137 trials at {:.1} kn", file.approach_speed_kn),
        ),
    };
    Ok((file, subject, spec))
}
