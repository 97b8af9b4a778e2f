//! Figures on screen: the plot engine's kept picture ([`IncrementalTarget`]) on egui's
//! own wgpu device, which a paint callback copies into the window
//! ([`super::paint_callbacks`]). Every frame is drawn at the same quality, moving or
//! settled (4x MSAA, whatever egui's own multisampling is, and curves flattened as in
//! exports); a frame redraws only where its scene changed.

use eframe::egui;
use eframe::egui_wgpu::RenderState;

use super::paint_callbacks::{self, unique_key};
use crate::plot::incremental::IncrementalTarget;
use crate::plot::scene::Scene;

const SAMPLES: u32 = 4;

pub struct PlotTexture {
    target: IncrementalTarget,
    /// Names the texture to the paint callback that shows it.
    key: u64,
}

impl PlotTexture {
    pub fn new(render_state: &RenderState) -> Self {
        Self {
            target: IncrementalTarget::new(
                &render_state.device,
                SAMPLES,
                paint_callbacks::plot_texture_format(render_state.target_format),
            ),
            key: unique_key(),
        }
    }

    /// Shows the texture in `rect` (the size in pixels of the last scene drawn).
    pub fn paint(&self, painter: &egui::Painter, rect: egui::Rect) {
        if self.target.view().is_some() {
            paint_callbacks::paint_texture(painter, rect, self.key);
        }
    }

    /// Brings the texture up to `scene` (none when it is larger than the device allows).
    pub fn draw(&mut self, render_state: &RenderState, scene: &Scene) {
        let (device, queue) = (&render_state.device, &render_state.queue);
        if self.target.draw(device, queue, scene)
            && let Some(view) = self.target.view()
        {
            paint_callbacks::register_texture(render_state, self.key, view);
        }
    }
}
