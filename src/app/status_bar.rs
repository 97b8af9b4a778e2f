//! The status bar: what the view in front shows (the simulated time of the side
//! panel's run, the Live session's time, ...), the frame time beside the time of the
//! UI pass alone, a spinner while simulating, any problem with the edited values, and
//! the last file operation's outcome.

use std::time::Instant;

use eframe::egui;

use super::session::Session;

#[derive(Default)]
pub struct StatusBar {
    /// The egui pass of the last frame (UI, figures, tessellation), in ms.
    ui_ms: f32,
    /// When the last frame began, and the mean time from one frame to the next while
    /// frames follow each other (during a drag, say): the frame time as the user sees
    /// it, painting and presenting included.
    last_frame_start: Option<Instant>,
    frame_interval_ms: Option<f32>,
}

impl StatusBar {
    /// Averages the time between frames that follow each other closely; a pause (the
    /// window idle, waiting for input) is not a frame time and is left out.
    pub fn frame_started(&mut self, now: Instant) {
        const CONTINUOUS_S: f32 = 0.25;
        if let Some(last) = self.last_frame_start.replace(now) {
            let interval_s = now.duration_since(last).as_secs_f32();
            if interval_s < CONTINUOUS_S {
                let ms = interval_s * 1e3;
                self.frame_interval_ms = Some(
                    self.frame_interval_ms
                        .map_or(ms, |mean| 0.9 * mean + 0.1 * ms),
                );
            }
        }
    }

    /// The frame's UI pass, begun at `started`, is done.
    pub fn ui_finished(&mut self, started: Instant) {
        self.ui_ms = started.elapsed().as_secs_f32() * 1e3;
    }

    /// `subject`: the view in front's own line ([`crate::app::views::AppView::status`]).
    pub fn ui(&self, ui: &mut egui::Ui, session: &Session, subject: &str, message: Option<&str>) {
        ui.horizontal(|ui| {
            ui.label(subject);
            ui.separator();
            match self.frame_interval_ms {
                Some(frame) => ui.label(format!("frame {frame:.1} ms (UI {:.1} ms)", self.ui_ms)),
                None => ui.label(format!("UI {:.1} ms", self.ui_ms)),
            };
            if session.is_busy() {
                ui.separator();
                ui.spinner();
                ui.label("simulating…");
            }
            if let Some(problem) = &session.problem {
                ui.separator();
                ui.colored_label(egui::Color32::DARK_RED, problem);
            }
            if let Some(message) = message {
                ui.separator();
                ui.label(message);
            }
        });
    }
}
