//! The desktop app: egui around the simulation core, a slider for every coefficient,
//! live re-simulation against a ghost of the file's values, and exports through rfd.

mod export;
mod plot_texture;
mod plot_view;
pub mod session;
mod ui;
pub mod views;
mod worker;

use std::path::PathBuf;

pub use ui::{ExportFormat, QuadrantApp};

use crate::maneuver::Maneuver;
use views::View;

/// How the app starts (`quadrant gui`).
#[derive(Debug, Clone, Default)]
pub struct GuiOptions {
    pub ship: Option<PathBuf>,
    pub maneuver: Option<Maneuver>,
    pub view: Option<View>,
    /// Render the first frames, save the window to this PNG and exit.
    pub screenshot: Option<PathBuf>,
}

/// Opens the window and runs until it closes.
pub fn run(options: GuiOptions) -> Result<(), String> {
    let native = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("Quadrant")
            .with_inner_size([1280.0, 800.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    let app = QuadrantApp::from_options(&options)?;
    let screenshot_error = app.screenshot_error();
    eframe::run_native(
        "Quadrant",
        native,
        Box::new(move |cc| Ok(Box::new(app.attach(cc)))),
    )
    .map_err(|e| format!("cannot open the window: {e}"))?;
    match screenshot_error.lock().map(|e| e.clone()) {
        Ok(Some(message)) => Err(message),
        _ => Ok(()),
    }
}
