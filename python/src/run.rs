//! `quadrant.run` and `quadrant.Run`: one maneuver, as `quadrant run` simulates it, with
//! its characteristics (keyed as `run --json`) and its history (the CSV's columns).

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use quadrant::characteristics;
use quadrant::condition::Condition;
use quadrant::history_csv;
use quadrant::maneuver::{Maneuver, ManeuverRun, RunSetup, simulate};
use quadrant::simulation::history::History;
use quadrant::simulation::resample::{resample, sample_times};
use quadrant::units::knots_to_m_s;

use crate::errors::{simulation_error, spec_error};
use crate::ship::PyShip;

#[pyclass(name = "Run", module = "quadrant", frozen)]
pub struct PyRun {
    ship: Py<PyShip>,
    condition: String,
    maneuver: String,
    speed_kn: Option<f64>,
    duration_s: Option<f64>,
    run: ManeuverRun,
}

/// The condition as the CLI's `--condition` reads it.
pub fn parse_condition(text: &str) -> PyResult<Condition> {
    text.parse().map_err(spec_error)
}

/// `speed_kn`, as the CLI's `--speed-kn` accepts it.
pub fn approach_speed_m_s(ship: &PyShip, speed_kn: Option<f64>) -> PyResult<f64> {
    match speed_kn {
        None => Ok(ship.model.approach_speed_m_s),
        Some(v) if v.is_finite() && (0.0..=60.0).contains(&v) => Ok(knots_to_m_s(v)),
        Some(v) => Err(spec_error(format!(
            "speed_kn={v} is not a speed in knots from 0 to 60"
        ))),
    }
}

fn history_dict<'py>(py: Python<'py>, history: &History) -> PyResult<Bound<'py, PyDict>> {
    let header = history_csv::header();
    let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(history.samples.len()); header.len()];
    for sample in &history.samples {
        for (column, value) in columns.iter_mut().zip(history_csv::row(sample)) {
            column.push(value);
        }
    }
    let dict = PyDict::new(py);
    for (name, column) in header.iter().zip(columns) {
        dict.set_item(name, column.into_pyarray(py))?;
    }
    Ok(dict)
}

/// Simulates `maneuver` on `ship` with the GIL released, as `quadrant run` does.
fn simulate_released(
    py: Python<'_>,
    ship: &PyShip,
    condition: &str,
    maneuver: &str,
    speed_kn: Option<f64>,
    duration_s: Option<f64>,
) -> PyResult<ManeuverRun> {
    let condition = parse_condition(condition)?;
    let spec = maneuver.trim();
    let parsed = Maneuver::parse(maneuver).map_err(spec_error)?;
    let mut setup = RunSetup::new(&ship.model, condition, parsed);
    setup.approach_speed_m_s = approach_speed_m_s(ship, speed_kn)?;
    setup.duration_s = duration_s;
    let model = &ship.model;
    py.detach(|| simulate(model, &setup))
        .map_err(|e| simulation_error(format!("{spec}: {e}")))
}

#[pymethods]
impl PyRun {
    /// The same as `quadrant.run(ship, condition, maneuver, speed_kn, duration_s)`.
    #[new]
    #[pyo3(signature = (ship, condition = "csrs", maneuver = "zigzag:20/20", speed_kn = None, duration_s = None))]
    fn new(
        py: Python<'_>,
        ship: Py<PyShip>,
        condition: &str,
        maneuver: &str,
        speed_kn: Option<f64>,
        duration_s: Option<f64>,
    ) -> PyResult<Self> {
        let run = simulate_released(py, ship.get(), condition, maneuver, speed_kn, duration_s)?;
        Ok(Self {
            ship,
            condition: condition.to_owned(),
            maneuver: maneuver.to_owned(),
            speed_kn,
            duration_s,
            run,
        })
    }

    /// The characteristics keyed as `quadrant run --json` (paper units; None where the
    /// run does not reach one); for orders, where the run ended.
    #[getter]
    fn characteristics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (key, value) in characteristics::report(&self.run) {
            dict.set_item(key, value)?;
        }
        Ok(dict)
    }

    /// The integrator's samples as NumPy arrays, one per column of `quadrant run --csv`
    /// (same names and units; NaN where the CSV has an empty cell).
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        history_dict(py, &self.run.history)
    }

    /// The history every `dt_s` seconds on its interpolant, plus (with `events`) the
    /// helm orders, the rudder reaching its angle, engine ramps' ends and the end of the
    /// run: `quadrant run --csv --sample-s DT [--no-events]`.
    #[pyo3(signature = (dt_s, events = true))]
    fn sample<'py>(
        &self,
        py: Python<'py>,
        dt_s: f64,
        events: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let times = sample_times(&self.run.history, dt_s, events)
            .map_err(|e| spec_error(format!("sample: {e}")))?;
        let ship = self.ship.get();
        let scale = self.run.setup.condition.scale();
        let history = &self.run.history;
        let sampled = py.detach(|| resample(history, &ship.model, scale, &times));
        history_dict(py, &sampled)
    }

    /// The history as a pandas DataFrame (pandas must be installed).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas")?;
        pandas.getattr("DataFrame")?.call1((self.history(py)?,))
    }

    /// The approach: speed (kn), shaft rate (RPM) and steam fraction at the
    /// self-propulsion point the run started from.
    #[getter]
    fn approach<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let a = &self.run.approach;
        let dict = PyDict::new(py);
        dict.set_item("U_kn", quadrant::units::m_s_to_knots(a.speed_m_s))?;
        dict.set_item("n_rpm", quadrant::units::rps_to_rpm(a.shaft_rate_rps))?;
        dict.set_item("steam_fraction", a.steam_fraction)?;
        Ok(dict)
    }

    #[getter]
    fn ship(&self, py: Python<'_>) -> Py<PyShip> {
        self.ship.clone_ref(py)
    }

    #[getter]
    fn condition(&self) -> &str {
        &self.condition
    }

    #[getter]
    fn maneuver(&self) -> &str {
        &self.maneuver
    }

    fn __repr__(&self) -> String {
        format!(
            "quadrant.Run({:?}, {}, {:?}, {} samples)",
            self.ship.get().file.name,
            self.condition,
            self.maneuver,
            self.run.history.samples.len()
        )
    }

    /// Pickles as its ship and setup; unpickling simulates again, which gives the same
    /// history bit for bit (the integration is deterministic).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, pyo3::types::PyType>,
        (Py<PyShip>, String, String, Option<f64>, Option<f64>),
    )> {
        let r = slf.get();
        Ok((
            slf.get_type(),
            (
                r.ship.clone_ref(slf.py()),
                r.condition.clone(),
                r.maneuver.clone(),
                r.speed_kn,
                r.duration_s,
            ),
        ))
    }
}

/// Simulates one maneuver as `quadrant run --condition C --maneuver SPEC` does.
#[pyfunction]
#[pyo3(signature = (ship, condition = "csrs", maneuver = "zigzag:20/20", speed_kn = None, duration_s = None))]
pub fn run(
    py: Python<'_>,
    ship: Py<PyShip>,
    condition: &str,
    maneuver: &str,
    speed_kn: Option<f64>,
    duration_s: Option<f64>,
) -> PyResult<PyRun> {
    PyRun::new(py, ship, condition, maneuver, speed_kn, duration_s)
}
