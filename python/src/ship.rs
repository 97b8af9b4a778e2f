//! `quadrant.Ship`: a ship file as loaded (and validated), with its SI model built once.
//! Immutable: `with_` gives an edited copy, so a run always knows the ship it ran.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use quadrant::coefficients::{catalogue, find};
use quadrant::model::ship::Ship;
use quadrant::ship::file::ShipFile;
use quadrant::ship::io::{
    BUNDLED_SHIPS, load_ship_file, parse_ship_file, save_ship_file, ship_file_to_toml,
};

use crate::errors::{coefficient_error, ship_file_error};

#[pyclass(name = "Ship", module = "quadrant", frozen)]
pub struct PyShip {
    pub file: ShipFile,
    pub model: Ship,
}

impl PyShip {
    pub fn from_file(file: ShipFile) -> Self {
        let model = Ship::from_file(&file);
        Self { file, model }
    }
}

/// The bundled ship files by their short names ("tanker", "container"): the file name
/// of `ships/NAME.toml`.
fn bundled_names() -> Vec<(&'static str, &'static str, &'static str)> {
    BUNDLED_SHIPS
        .iter()
        .filter_map(|(origin, text)| {
            let short = origin.strip_prefix("ships/")?.split(".toml").next()?;
            Some((short, *origin, *text))
        })
        .collect()
}

#[pymethods]
impl PyShip {
    /// A ship from ship-file TOML text; `origin` names it in messages.
    #[new]
    #[pyo3(signature = (toml, origin = "<string>"))]
    fn new(toml: &str, origin: &str) -> PyResult<Self> {
        let file = parse_ship_file(toml, origin).map_err(ship_file_error)?;
        Ok(Self::from_file(file))
    }

    /// A ship compiled into Quadrant: "tanker" (the paper's) or "container" (estimated).
    #[staticmethod]
    fn bundled(name: &str) -> PyResult<Self> {
        let names = bundled_names();
        match names.iter().find(|(short, _, _)| *short == name) {
            Some((_, origin, text)) => {
                let file = parse_ship_file(text, origin).map_err(ship_file_error)?;
                Ok(Self::from_file(file))
            }
            None => {
                let known: Vec<&str> = names.iter().map(|(short, _, _)| *short).collect();
                Err(ship_file_error(format!(
                    "no bundled ship `{name}`: give one of {}",
                    known.join(", ")
                )))
            }
        }
    }

    /// Reads, parses and validates a ship file (TOML, at most 1 MiB).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let file = load_ship_file(&path).map_err(ship_file_error)?;
        Ok(Self::from_file(file))
    }

    /// Writes the ship file atomically (a reader sees the old file or the whole new one).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        save_ship_file(&self.file, &path).map_err(ship_file_error)
    }

    /// The ship file as TOML text (what `save` writes; `Ship(text)` reads it back).
    fn to_toml(&self) -> String {
        ship_file_to_toml(&self.file)
    }

    #[getter]
    fn name(&self) -> &str {
        &self.file.name
    }

    /// The coefficient with this dotted key, e.g. `ship["rudder.k_LR"]`.
    fn __getitem__(&self, key: &str) -> PyResult<f64> {
        let list = catalogue(&self.file);
        let entry = find(&list, key).ok_or_else(|| unknown_key(key))?;
        Ok(entry.get(&self.file))
    }

    /// An edited copy: `ship.with_(**{"rudder.k_LR": 10.6})`. The copy is validated as
    /// a loaded file is; this ship is unchanged.
    #[pyo3(signature = (**edits))]
    fn with_(&self, edits: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut file = self.file.clone();
        let list = catalogue(&self.file);
        if let Some(edits) = edits {
            for (key, value) in edits.iter() {
                let key: String = key.extract()?;
                let value: f64 = value.extract()?;
                let entry = find(&list, &key).ok_or_else(|| unknown_key(&key))?;
                entry.set(&mut file, value);
            }
        }
        if let Err(violations) = quadrant::ship::validate::validate(&file) {
            let messages: Vec<String> = violations.iter().map(ToString::to_string).collect();
            return Err(coefficient_error(format!(
                "{}: {}",
                self.file.name,
                messages.join("; ")
            )));
        }
        Ok(Self::from_file(file))
    }

    /// The catalogue of numeric coefficients, one dict each: key, symbol, unit, group,
    /// equation, meaning and this ship's value.
    fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for c in catalogue(&self.file) {
            let entry = PyDict::new(py);
            entry.set_item("key", &c.key)?;
            entry.set_item("symbol", &c.symbol)?;
            entry.set_item("unit", c.unit)?;
            entry.set_item("group", c.group.key())?;
            entry.set_item("equation", c.equation)?;
            entry.set_item("meaning", c.meaning)?;
            entry.set_item("value", c.get(&self.file))?;
            list.append(entry)?;
        }
        Ok(list)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyShip>()
            .is_ok_and(|other| other.get().file == self.file)
    }

    fn __repr__(&self) -> String {
        format!("quadrant.Ship({:?})", self.file.name)
    }

    /// Pickles as its TOML text, which reads back to an identical ship (floats bit for bit).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, pyo3::types::PyType>, (String,))> {
        Ok((slf.get_type(), (ship_file_to_toml(&slf.get().file),)))
    }
}

fn unknown_key(key: &str) -> PyErr {
    coefficient_error(format!(
        "no coefficient `{key}`: see Ship.coefficients() for the keys, e.g. `rudder.k_LR`"
    ))
}
