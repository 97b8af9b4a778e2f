//! `--screenshot FILE`: once the first frames have settled and no run or sweep is
//! under way, the window is captured, written as PNG and closed.

use std::io;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use eframe::egui;
use thiserror::Error;

use crate::plot::offscreen::{RenderError, RgbaImage};

/// Frames drawn before a screenshot, so layout and textures have settled.
const SCREENSHOT_AFTER_FRAMES: u32 = 3;

#[derive(Debug, Error)]
pub enum ScreenshotError {
    #[error("cannot encode the screenshot: {0}")]
    Encode(#[from] RenderError),
    #[error("{}: cannot write the screenshot: {source}", path.display())]
    Write {
        path: PathBuf,
        #[source]
        source: io::Error,
    },
}

/// Where a failed screenshot leaves its error, for after the window has closed.
pub type ScreenshotOutcome = Arc<Mutex<Option<ScreenshotError>>>;

pub struct Screenshot {
    path: PathBuf,
    frames: u32,
    requested: bool,
    error: ScreenshotOutcome,
}

impl Screenshot {
    pub fn new(path: PathBuf, error: ScreenshotOutcome) -> Self {
        Self {
            path,
            frames: 0,
            requested: false,
            error,
        }
    }

    /// Counts a frame; once enough have passed and nothing is `busy`, asks egui for the
    /// window's image, writes it and closes the window.
    pub fn take_when_ready(&mut self, ctx: &egui::Context, busy: bool) {
        self.frames += 1;
        if self.requested || self.frames < SCREENSHOT_AFTER_FRAMES || busy {
            ctx.request_repaint();
            return;
        }
        self.requested = true;
        let path = self.path.clone();
        let error = Arc::clone(&self.error);
        let closer = ctx.clone();
        ctx.request_screenshot(move |image| {
            let rgba = RgbaImage {
                width: image.size[0] as u32,
                height: image.size[1] as u32,
                pixels: image.pixels.iter().flat_map(|p| p.to_array()).collect(),
            };
            if let (Err(e), Ok(mut slot)) = (write_png(&rgba, path), error.lock()) {
                *slot = Some(e);
            }
            closer.send_viewport_cmd(egui::ViewportCommand::Close);
        });
        ctx.request_repaint();
    }
}

fn write_png(image: &RgbaImage, path: PathBuf) -> Result<(), ScreenshotError> {
    let bytes = crate::plot::png_export::encode_png(image)?;
    crate::atomic_write::write_atomically(&path, &bytes)
        .map_err(|source| ScreenshotError::Write { path, source })
}
