//! The desktop app: egui around the simulation core, a slider for every coefficient,
//! live re-simulation against a ghost of the file's values, and exports through rfd.

mod export;
mod paint_callbacks;
mod plot_texture;
mod plot_view;
pub mod sensitivity_view;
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

/// The window: 1280x800 on wgpu, one sample a pixel (egui anti-aliases its shapes by
/// feathering, the plots are drawn with 4x MSAA into their own textures). egui's
/// dithering is off: the interface has no gradients to band, and on a software
/// rasterizer its per-pixel noise costs time.
pub fn native_options() -> eframe::NativeOptions {
    eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("Quadrant")
            .with_inner_size([1280.0, 800.0]),
        renderer: eframe::Renderer::Wgpu,
        dithering: false,
        multisampling: WINDOW_SAMPLES,
        ..Default::default()
    }
}

/// Samples per pixel of the window.
pub const WINDOW_SAMPLES: u16 = 1;

/// How egui's renderer draws the window of [`native_options`] (for benchmarks that
/// render the window offscreen the way the real one is drawn).
pub fn renderer_options() -> eframe::egui_wgpu::RendererOptions {
    let native = native_options();
    eframe::egui_wgpu::RendererOptions {
        msaa_samples: u32::from(native.multisampling),
        depth_stencil_format: None,
        dithering: native.dithering,
        predictable_texture_filtering: false,
    }
}

/// Opens the window and runs until it closes.
pub fn run(options: GuiOptions) -> Result<(), String> {
    let native = native_options();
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
