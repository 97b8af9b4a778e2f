//! One plot on screen: its figures laid out at the widget's pixel size and drawn by the
//! GPU into the window, with pan (drag), zoom (scroll), fit (double click) and a
//! readout of the data under the pointer.

use std::collections::HashMap;

use eframe::egui;
use eframe::egui_wgpu::RenderState;

use super::plot_texture::PlotTexture;
use crate::plot::figure::{Figure, Panel};
use crate::plot::layout::{Layout, PanelLayout, layout_row_scaled, layout_scaled};

/// Panned or zoomed ranges of one panel.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ranges {
    x: [f64; 2],
    y: [f64; 2],
}

/// A view's own hover text for the data point under the pointer in panel `index`
/// (a heat map's cell, say); None falls back to the axes' readout.
pub type HoverText = Box<dyn Fn(usize, [f64; 2]) -> Option<String>>;

#[derive(Default)]
pub struct PlotView {
    /// Replaces the readout of the data under the pointer where it gives a text.
    pub hover: Option<HoverText>,
    texture: Option<PlotTexture>,
    overrides: HashMap<usize, Ranges>,
    placed: Option<Layout>,
    /// What the texture shows: (revision, size, zoom state); redraw only when it changes.
    drawn: Option<(u64, [u32; 2], u64)>,
    zoom_revision: u64,
    /// Where the plot was last shown, in points, and the pixels per point then.
    shown_at: Option<(egui::Rect, f64)>,
    /// A drag moves a time cursor instead of panning (the right button pans then):
    /// [`Self::show_indexed`] reports the pointer while it is dragged as well as when
    /// it clicks.
    pub scrubbing: bool,
    /// The figures change every frame (a playback playing, a live session running):
    /// the plot asks for the next frame. It is drawn as a settled one is (the kept
    /// picture redraws only what changed, at the same quality).
    pub moving: bool,
}

impl PlotView {
    /// A plot whose drags move a time cursor instead of panning.
    pub fn scrubbing() -> Self {
        Self {
            scrubbing: true,
            ..Self::default()
        }
    }

    /// Back to the data's own ranges.
    pub fn fit(&mut self) {
        self.overrides.clear();
        self.zoom_revision += 1;
    }

    /// The figures with the user's ranges applied.
    fn zoomed(&self, figures: &[Figure]) -> Vec<Figure> {
        let mut index = 0;
        figures
            .iter()
            .map(|figure| {
                let mut figure = figure.clone();
                for panel in &mut figure.panels {
                    if let Some(r) = self.overrides.get(&index) {
                        panel.x.range = Some(r.x);
                        panel.y.range = Some(r.y);
                    }
                    index += 1;
                }
                figure
            })
            .collect()
    }

    /// Where data point `data` of panel `panel` was last shown on screen.
    pub fn to_screen(&self, panel: usize, data: [f64; 2]) -> Option<egui::Pos2> {
        let (rect, scale) = self.shown_at?;
        let [x, y] = self.placed.as_ref()?.panels.get(panel)?.to_px(data);
        Some(rect.min + egui::vec2((x / scale) as f32, (y / scale) as f32))
    }

    fn panel_at(&self, pointer_px: [f64; 2]) -> Option<(usize, PanelLayout)> {
        let placed = self.placed.as_ref()?;
        placed.panels.iter().copied().enumerate().find(|(_, p)| {
            let r = p.rect;
            pointer_px[0] >= r.left
                && pointer_px[0] <= r.right
                && pointer_px[1] >= r.top
                && pointer_px[1] <= r.bottom
        })
    }

    /// Shows the figures in all the space `ui` has. `revision` changes when the figures
    /// do. Without a GPU (`render_state` none) it says so instead. Returns the data
    /// point of a click, in the axes of the panel clicked.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&RenderState>,
        figures: &[Figure],
        revision: u64,
    ) -> Option<[f64; 2]> {
        self.show_indexed(ui, render_state, figures, revision)
            .map(|(_, point)| point)
    }

    /// [`Self::show`], also saying which panel (counted over all figures) was hit.
    pub fn show_indexed(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&RenderState>,
        figures: &[Figure],
        revision: u64,
    ) -> Option<(usize, [f64; 2])> {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let scale = f64::from(ui.ctx().pixels_per_point());
        self.shown_at = Some((rect, scale));
        let size = [
            (f64::from(rect.width()) * scale).round().max(1.0) as u32,
            (f64::from(rect.height()) * scale).round().max(1.0) as u32,
        ];
        let to_px = |p: egui::Pos2| {
            [
                f64::from(p.x - rect.min.x) * scale,
                f64::from(p.y - rect.min.y) * scale,
            ]
        };
        self.handle_input(ui, &response, to_px);

        let key = (revision, size, self.zoom_revision);
        let changed = self.drawn != Some(key) || self.placed.is_none();
        if self.moving {
            ui.ctx().request_repaint();
        }
        if let Some(render_state) = render_state
            && changed
        {
            let zoomed = self.zoomed(figures);
            // Text and lines at the display's scale, however small the panel.
            let placed = match zoomed.as_slice() {
                [one] => layout_scaled(one, size[0], size[1], Some(scale)),
                many => layout_row_scaled(many, size[0], size[1], Some(scale)),
            };
            self.texture
                .get_or_insert_with(|| PlotTexture::new(render_state))
                .draw(render_state, &placed.scene);
            self.placed = Some(placed);
            self.drawn = Some(key);
        }
        match &self.texture {
            Some(texture) if render_state.is_some() => texture.paint(ui.painter(), rect),
            _ => {
                ui.painter().text(
                    rect.center(),
                    egui::Align2::CENTER_CENTER,
                    "no GPU renderer: plots need wgpu",
                    egui::FontId::proportional(16.0),
                    egui::Color32::DARK_RED,
                );
            }
        }
        if let Some(pointer) = response.hover_pos()
            && let Some((index, layout)) = self.panel_at(to_px(pointer))
            && let Some(panel) = figures.iter().flat_map(|f| &f.panels).nth(index)
        {
            let own = self
                .hover
                .as_ref()
                .and_then(|hover| hover(index, layout.to_data(to_px(pointer))));
            let text = own.unwrap_or_else(|| readout_text(panel, &layout, to_px(pointer), scale));
            egui::Area::new(response.id.with("readout"))
                .order(egui::Order::Tooltip)
                .fixed_pos(pointer + egui::vec2(14.0, 10.0))
                .interactable(false)
                .show(ui.ctx(), |ui| {
                    egui::Frame::popup(ui.style()).show(ui, |ui| {
                        ui.label(egui::RichText::new(text).monospace().size(12.0));
                    });
                });
        }
        let hit = response.clicked()
            || (self.scrubbing && response.dragged_by(egui::PointerButton::Primary));
        let pointer = response.interact_pointer_pos().filter(|_| hit)?;
        let (index, panel) = self.panel_at(to_px(pointer))?;
        Some((index, panel.to_data(to_px(pointer))))
    }

    fn handle_input(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        to_px: impl Fn(egui::Pos2) -> [f64; 2],
    ) {
        if response.double_clicked() {
            self.fit();
            return;
        }
        let Some(pointer) = response.hover_pos() else {
            return;
        };
        let Some((index, panel)) = self.panel_at(to_px(pointer)) else {
            return;
        };
        let current = self.overrides.get(&index).copied().unwrap_or(Ranges {
            x: panel.x_range,
            y: panel.y_range,
        });
        let mut next = current;
        // Where a drag moves the time cursor, the right button pans.
        let panning = if self.scrubbing {
            response.dragged_by(egui::PointerButton::Secondary)
        } else {
            response.dragged()
        };
        if panning {
            let delta = response.drag_delta();
            let here = panel.to_data(to_px(pointer));
            let before = panel.to_data(to_px(pointer - delta));
            let shift = [before[0] - here[0], before[1] - here[1]];
            next.x = [current.x[0] + shift[0], current.x[1] + shift[0]];
            next.y = [current.y[0] + shift[1], current.y[1] + shift[1]];
        }
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            let factor = (-f64::from(scroll) * 0.002).exp();
            let at = panel.to_data(to_px(pointer));
            let zoom = |r: [f64; 2], c: f64| [c + (r[0] - c) * factor, c + (r[1] - c) * factor];
            next.x = zoom(next.x, at[0]);
            next.y = zoom(next.y, at[1]);
        }
        if next != current {
            self.overrides.insert(index, next);
            self.zoom_revision += 1;
        }
    }
}

/// How near the pointer a track point must be, in points, for its time to show.
const NEAREST_POINT_PT: f64 = 40.0;

/// The data under the pointer, named as the panel's axes name it (each with its
/// unit), and the run's time at the nearest point of a track.
fn readout_text(panel: &Panel, layout: &PanelLayout, pointer_px: [f64; 2], scale: f64) -> String {
    let [x, y] = layout.to_data(pointer_px);
    let mut text = format!(
        "{} = {}\n{} = {}",
        panel.x.label,
        readout(x),
        panel.y.label,
        readout(y)
    );
    let distance = |point: [f64; 2]| {
        let [px, py] = layout.to_px(point);
        (px - pointer_px[0]).hypot(py - pointer_px[1])
    };
    if let Some((time_s, label)) = panel.nearest_time(distance, NEAREST_POINT_PT * scale) {
        text.push_str(&format!("\nt = {time_s:.1} s on {label}"));
    }
    text
}

fn readout(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude != 0.0 && !(1e-3..1e5).contains(&magnitude) {
        format!("{value:.4e}")
    } else {
        format!("{value:.4}")
    }
}
