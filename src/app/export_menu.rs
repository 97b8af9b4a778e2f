//! The Export menu: the current view as PNG (at a chosen size) or SVG, the time history
//! as CSV, the playback as an animated GIF and the edited ship as TOML, each through a
//! save dialog.

use std::path::{Path, PathBuf};
use std::sync::mpsc;

use eframe::egui;

use super::export::{self, ExportError, ExportFormat, PNG_SIZES};
use super::session::Session;
use super::views::AppView;
use crate::coefficients::edits::{caption, edits};
use crate::model::ship::Ship;
use crate::simulation::resample::MIN_INTERVAL_S;

pub struct ExportMenu {
    png_size: (u32, u32),
    /// The CSV's row interval; None writes the integrator's own samples.
    pub csv_sample_s: Option<f64>,
    /// A GIF being filmed on its own thread; its outcome arrives here.
    film: Option<mpsc::Receiver<String>>,
}

impl Default for ExportMenu {
    fn default() -> Self {
        Self {
            png_size: PNG_SIZES[0],
            csv_sample_s: None,
            film: None,
        }
    }
}

/// The interval the CSV field starts at when it is switched on.
const DEFAULT_CSV_SAMPLE_S: f64 = 1.0;

/// Writes the edited run's history as CSV (what the menu does after its dialog).
pub fn export_history_csv(
    session: &Session,
    sample_s: Option<f64>,
    path: &Path,
) -> Result<(), ExportError> {
    let run = session.current.as_ref().ok_or(ExportError::NoRun)?;
    let ship = Ship::from_file(&session.edited);
    let comment = caption(&edits(&session.file, &session.edited));
    export::history_csv(run, &ship, sample_s, comment.as_deref(), path)
}

/// Writes the figures `view` shows (what the menu does after its dialog).
pub fn export_view(
    view: &mut dyn AppView,
    session: &Session,
    path: &Path,
    size: (u32, u32),
    format: ExportFormat,
) -> Result<(), ExportError> {
    let figures = view.figures(session);
    if figures.is_empty() {
        return Err(ExportError::NoPlot { view: view.title() });
    }
    export::figures(&figures, size, path, format)
}

fn save_dialog(what: &str, extension: &str, stem: &str) -> Option<PathBuf> {
    rfd::FileDialog::new()
        .add_filter(what, &[extension])
        .set_file_name(format!("{stem}.{extension}"))
        .save_file()
}

/// The message an export leaves in the status bar.
fn report(result: Result<(), ExportError>, path: &Path) -> String {
    match result {
        Ok(()) => format!("wrote {}", path.display()),
        Err(e) => format!("export failed: {e}"),
    }
}

impl ExportMenu {
    /// The CSV's rows: the integrator's samples, or a fixed interval (from 0.01 s)
    /// plus the events, like `quadrant run --sample-s`.
    fn csv_sampling(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let mut fixed = self.csv_sample_s.is_some();
            if ui
                .checkbox(&mut fixed, "CSV rows every")
                .on_hover_text(
                    "Rows this far apart on the run's interpolant, plus the events (helm orders, the rudder reaching its angle, the end); otherwise the integrator's own, uneven steps",
                )
                .changed()
            {
                self.csv_sample_s = fixed.then_some(DEFAULT_CSV_SAMPLE_S);
            }
            if let Some(interval_s) = &mut self.csv_sample_s {
                ui.add(
                    egui::DragValue::new(interval_s)
                        .range(MIN_INTERVAL_S..=600.0)
                        .speed(0.05)
                        .suffix(" s"),
                );
            }
        });
    }

    /// The outcome of a GIF filmed in the background, once it is written.
    pub fn poll(&mut self) -> Option<String> {
        let message = self.film.as_ref()?.try_recv().ok()?;
        self.film = None;
        Some(message)
    }

    /// Films the edited run's playback on a thread (about as long as
    /// `quadrant animate` at its defaults takes); [`Self::poll`] reports it.
    fn film(&mut self, session: &Session, path: PathBuf, ctx: &egui::Context) -> Option<String> {
        let run = session.current.clone()?;
        let ghost = session.ghost.clone();
        let ship = crate::model::ship::Ship::from_file(&session.edited);
        let label = session.editor.label();
        let (send, receive) = mpsc::channel();
        let ctx = ctx.clone();
        self.film = Some(receive);
        std::thread::spawn(move || {
            let result = export::playback_gif(&ship, &run, ghost.as_deref(), label, &path);
            // The window may have closed meanwhile: then nobody waits for the message.
            if send.send(report(result, &path)).is_ok() {
                ctx.request_repaint();
            }
        });
        Some("filming the playback as GIF…".to_string())
    }

    /// The menu's entries for `view` (named `stem` in file names); returns the outcome
    /// of an export.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        view: &mut dyn AppView,
        stem: &str,
        session: &Session,
    ) -> Option<String> {
        egui::ComboBox::from_label("PNG size")
            .selected_text(format!("{}x{}", self.png_size.0, self.png_size.1))
            .show_ui(ui, |ui| {
                for size in PNG_SIZES {
                    ui.selectable_value(&mut self.png_size, size, format!("{}x{}", size.0, size.1));
                }
            });
        let mut message = None;
        let has_plot = view.has_plot();
        for (format, text, what, extension) in [
            (ExportFormat::Png, "View as PNG…", "PNG image", "png"),
            (ExportFormat::Svg, "View as SVG…", "SVG image", "svg"),
        ] {
            if ui.add_enabled(has_plot, egui::Button::new(text)).clicked()
                && let Some(path) = save_dialog(what, extension, stem)
            {
                let result = export_view(view, session, &path, self.png_size, format);
                message = Some(report(result, &path));
            }
        }
        self.csv_sampling(ui);
        if ui
            .add_enabled(
                session.current.is_some(),
                egui::Button::new("Time history as CSV…"),
            )
            .clicked()
            && let Some(path) = save_dialog("CSV", "csv", "history")
        {
            let result = export_history_csv(session, self.csv_sample_s, &path);
            message = Some(report(result, &path));
        }
        if ui
            .add_enabled(
                session.current.is_some() && self.film.is_none(),
                egui::Button::new("Playback as GIF…"),
            )
            .on_hover_text("960x540, 10 frames per second, 30 simulated seconds per second")
            .clicked()
            && let Some(path) = save_dialog("GIF animation", "gif", "playback")
        {
            message = self.film(session, path, ui.ctx());
        }
        if ui.button("Edited ship as TOML…").clicked()
            && let Some(path) = save_dialog("Ship file", "toml", "ship")
        {
            message = Some(report(export::ship_toml(&session.edited, &path), &path));
        }
        message
    }
}
