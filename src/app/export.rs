//! Exports from the app: the current view as PNG or SVG, the time history as CSV, the
//! edited ship as TOML. All are written atomically; a failure leaves any existing file
//! as it was and comes back as a message.

use std::path::Path;

use crate::atomic_write::write_atomically;
use crate::history_csv;
use crate::maneuver::ManeuverRun;
use crate::plot::export::write_figures;
use crate::plot::figure::Figure;
use crate::ship::file::ShipFile;
use crate::ship::io::save_ship_file;

/// PNG export resolutions offered in the app.
pub const PNG_SIZES: [(u32, u32); 4] = [(1200, 800), (1920, 1080), (2400, 1600), (3000, 2000)];

pub fn figures_png(figures: &[Figure], size: (u32, u32), path: &Path) -> Result<(), String> {
    write_figures(figures, size, Some(path), None).map_err(|e| e.to_string())
}

pub fn figures_svg(figures: &[Figure], size: (u32, u32), path: &Path) -> Result<(), String> {
    write_figures(figures, size, None, Some(path)).map_err(|e| e.to_string())
}

pub fn history_csv(run: &ManeuverRun, path: &Path) -> Result<(), String> {
    let bytes =
        history_csv::to_csv(&run.history).map_err(|e| format!("cannot format the CSV: {e}"))?;
    write_atomically(path, &bytes).map_err(|e| format!("{}: cannot write: {e}", path.display()))
}

pub fn ship_toml(ship: &ShipFile, path: &Path) -> Result<(), String> {
    save_ship_file(ship, path).map_err(|e| e.to_string())
}
