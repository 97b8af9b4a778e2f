//! Exports from the app: the current view as PNG or SVG, the time history as CSV, the
//! edited ship as TOML. All are written atomically; a failure leaves any existing file
//! as it was and comes back as an [`ExportError`].

use std::io;
use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::atomic_write::write_atomically;
use crate::history_csv;
use crate::maneuver::ManeuverRun;
use crate::model::ship::Ship;
use crate::plot::export::write_figures;
use crate::plot::figure::Figure;
use crate::ship::file::ShipFile;
use crate::ship::io::{ShipFileError, save_ship_file};
use crate::simulation::resample::{ResampleError, resample, sample_times};

/// PNG export resolutions offered in the app.
pub const PNG_SIZES: [(u32, u32); 4] = [(1200, 800), (1920, 1080), (2400, 1600), (3000, 2000)];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExportFormat {
    Png,
    Svg,
}

#[derive(Debug, Error)]
pub enum ExportError {
    #[error("the {view} view has no plot to export")]
    NoPlot { view: &'static str },
    #[error(transparent)]
    Figures(#[from] crate::plot::export::ExportError),
    #[error("cannot format the CSV: {0}")]
    Csv(#[from] csv::Error),
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        path: PathBuf,
        #[source]
        source: io::Error,
    },
    #[error(transparent)]
    Ship(#[from] ShipFileError),
    #[error("the CSV's sampling: {0}")]
    Sampling(#[from] ResampleError),
    #[error("there is no finished run to export")]
    NoRun,
}

/// Writes `figures` side by side as one image of `size` pixels.
pub fn figures(
    figures: &[Figure],
    size: (u32, u32),
    path: &Path,
    format: ExportFormat,
) -> Result<(), ExportError> {
    let (png, svg) = match format {
        ExportFormat::Png => (Some(path), None),
        ExportFormat::Svg => (None, Some(path)),
    };
    Ok(write_figures(figures, size, png, svg)?)
}

/// The run's history as CSV: the integrator's samples, or with `sample_s` rows that
/// far apart plus the events (see [`crate::simulation::resample`]). `ship` is the
/// run's ship, whose forces are evaluated at the new instants. A `comment` (what was
/// edited) goes first, as a line starting with `#`.
pub fn history_csv(
    run: &ManeuverRun,
    ship: &Ship,
    sample_s: Option<f64>,
    comment: Option<&str>,
    path: &Path,
) -> Result<(), ExportError> {
    let mut bytes = comment.map_or_else(Vec::new, |c| format!("# {c}\n").into_bytes());
    bytes.extend(match sample_s {
        Some(interval_s) => {
            let times = sample_times(&run.history, interval_s, true)?;
            let sampled = resample(&run.history, ship, run.setup.condition.scale(), &times);
            history_csv::to_csv(&sampled)?
        }
        None => history_csv::to_csv(&run.history)?,
    });
    write_atomically(path, &bytes).map_err(|source| ExportError::Write {
        path: path.to_owned(),
        source,
    })
}

pub fn ship_toml(ship: &ShipFile, path: &Path) -> Result<(), ExportError> {
    Ok(save_ship_file(ship, path)?)
}
