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
    #[error(transparent)]
    Animation(#[from] crate::plot::animation::AnimationError),
}

/// The film of the Export menu: the slide defaults of `quadrant animate`.
pub const PLAYBACK_GIF: crate::plot::animation::AnimationSpec =
    crate::plot::animation::AnimationSpec {
        size: (960, 540),
        fps: 10.0,
        speedup: 30.0,
        from_s: 0.0,
        to_s: None,
        font_scale: 1.0,
    };

/// The edited run's playback (the file's run as its ghost) as a GIF at
/// [`PLAYBACK_GIF`].
pub fn playback_gif(
    ship: &crate::model::ship::Ship,
    run: &ManeuverRun,
    ghost: Option<&ManeuverRun>,
    label: String,
    path: &Path,
) -> Result<(), ExportError> {
    use crate::app::run_identity::RunIdentity;
    use crate::plot::figures::LabelledRun;
    let current = LabelledRun::new(label, run).with_style(RunIdentity::Edited.style());
    let ghost = ghost.map(|g| {
        LabelledRun::new(RunIdentity::FileValues.name(), g)
            .with_style(RunIdentity::FileValues.style())
    });
    crate::plot::animation::write_gif(
        path,
        ship,
        &current,
        ghost.as_ref(),
        &PLAYBACK_GIF,
        |_, _| {},
    )?;
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::condition::Condition;
    use crate::maneuver::{Maneuver, RunSetup, simulate};

    #[test]
    fn the_menus_gif_is_the_whole_run_at_the_slide_defaults() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml");
        let file = crate::ship::io::load_ship_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let ship = crate::model::ship::Ship::from_file(&file);
        let maneuver = Maneuver::parse("turning:-35").unwrap_or_else(|e| panic!("{e}"));
        let mut setup = RunSetup::new(&ship, Condition::Csrs, maneuver);
        setup.duration_s = Some(30.0);
        let run = simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"));
        let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
        let out = dir.path().join("playback.gif");
        playback_gif(&ship, &run, Some(&run), "turn".into(), &out)
            .unwrap_or_else(|e| panic!("{e}"));
        let bytes = std::fs::read(&out).unwrap_or_else(|e| panic!("{e}"));
        let mut decoder = gif::DecodeOptions::new()
            .read_info(bytes.as_slice())
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((decoder.width(), decoder.height()), (960, 540));
        let mut frames = 0;
        while decoder
            .read_next_frame()
            .unwrap_or_else(|e| panic!("{e}"))
            .is_some()
        {
            frames += 1;
        }
        // 30 s at x30 and 10 fps: a frame every 3 s, 0 to 30 s.
        assert_eq!(frames, 11);
    }
}
