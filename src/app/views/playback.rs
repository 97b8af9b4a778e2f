//! The playback view: the edited run replayed with its time cursor (play, pause,
//! speed, single steps, scrubber; space, left and right), the ship with each
//! mechanism's force at its centre of action, the pivot point and the readout, the
//! file's run as a ghost ship at the same time. A click or drag in a time plot moves
//! the cursor. The picture is the plot engine's playback figures, so what is exported
//! is what is shown.

use std::sync::Arc;

use eframe::egui;

use super::figures::edited_ship;
use super::{AppView, ViewContext};
use crate::app::plot_view::PlotView;
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::app::time_cursor::{SPEEDS, TimeCursor};
use crate::playback::Mechanism;
use crate::plot::figure::Figure;
use crate::plot::figures::LabelledRun;
use crate::plot::figures::playback::{PlaybackOptions, figures};

/// Panels counted over both playback figures: 0 ship, 1 trajectory, 2 and 3 the time
/// plots (a click there moves the cursor).
const FIRST_TIME_PANEL: usize = 2;

/// What the figures were built for: session revision, time, shown mechanisms, units.
type BuildKey = (u64, u64, [bool; 6], bool);

pub struct PlaybackView {
    pub cursor: TimeCursor,
    plot: PlotView,
    pub shown: [bool; 6],
    pub nondimensional: bool,
    built: Option<(BuildKey, Arc<Vec<Figure>>)>,
    /// Counts the builds, as the plot's redraw revision.
    builds: u64,
}

impl Default for PlaybackView {
    fn default() -> Self {
        Self {
            cursor: TimeCursor::default(),
            plot: PlotView::scrubbing(),
            shown: [true; 6],
            nondimensional: false,
            built: None,
            builds: 0,
        }
    }
}

impl PlaybackView {
    /// Where data point `data` of panel `panel` (counted over both figures) was
    /// last shown (for tests that click the plot).
    pub fn to_screen(&self, panel: usize, data: [f64; 2]) -> Option<egui::Pos2> {
        self.plot.to_screen(panel, data)
    }

    /// The length of the edited run (0 before it has finished).
    fn duration_s(session: &Session) -> f64 {
        session
            .run(RunIdentity::Edited)
            .map_or(0.0, |run| run.history.duration_s())
    }

    fn options(&self) -> PlaybackOptions {
        PlaybackOptions {
            time_s: self.cursor.time_s,
            shown: Mechanism::ALL
                .into_iter()
                .filter(|m| self.shown[m.index()])
                .collect(),
            nondimensional: self.nondimensional,
        }
    }

    /// Space plays or pauses, left and right step (unless a text field has the keys).
    fn keys(&mut self, ui: &egui::Ui, duration_s: f64) {
        if ui.memory(|m| m.focused().is_some()) {
            return;
        }
        let (space, left, right) = ui.input(|i| {
            (
                i.key_pressed(egui::Key::Space),
                i.key_pressed(egui::Key::ArrowLeft),
                i.key_pressed(egui::Key::ArrowRight),
            )
        });
        if space {
            self.cursor.toggle(duration_s);
        }
        if left {
            self.cursor.step(-1.0, duration_s);
        }
        if right {
            self.cursor.step(1.0, duration_s);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, duration_s: f64) {
        ui.horizontal(|ui| {
            let play = if self.cursor.playing { "Pause" } else { "Play" };
            if ui.button(play).on_hover_text("space").clicked() {
                self.cursor.toggle(duration_s);
            }
            if ui
                .button("<")
                .on_hover_text("step back (left arrow)")
                .clicked()
            {
                self.cursor.step(-1.0, duration_s);
            }
            if ui
                .button(">")
                .on_hover_text("step on (right arrow)")
                .clicked()
            {
                self.cursor.step(1.0, duration_s);
            }
            egui::ComboBox::new("playback speed", "speed")
                .selected_text(format!("x{}", self.cursor.speed))
                .show_ui(ui, |ui| {
                    for speed in SPEEDS {
                        ui.selectable_value(&mut self.cursor.speed, speed, format!("x{speed}"));
                    }
                });
            ui.add(
                egui::Slider::new(&mut self.cursor.time_s, 0.0..=duration_s.max(0.0))
                    .text("t (s)")
                    .fixed_decimals(1),
            );
        });
        ui.horizontal(|ui| {
            for mechanism in Mechanism::ALL {
                ui.checkbox(&mut self.shown[mechanism.index()], mechanism.title());
            }
            ui.checkbox(&mut self.nondimensional, "coefficients")
                .on_hover_text("X', Y', N' on the approach speed instead of kN");
        });
    }
}

impl AppView for PlaybackView {
    fn title(&self) -> &'static str {
        "Playback"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let duration_s = Self::duration_s(ctx.session);
        self.keys(ui, duration_s);
        self.controls(ui, duration_s);
        if self.cursor.playing {
            let dt = f64::from(ui.input(|i| i.stable_dt));
            self.cursor.advance(dt, duration_s);
            ui.ctx().request_repaint();
        }
        self.cursor.clamp(duration_s);
        let shown = self.figures(ctx.session);
        if let Some((panel, [time_s, _])) =
            self.plot
                .show_indexed(ui, ctx.render_state, &shown, self.builds)
            && panel >= FIRST_TIME_PANEL
        {
            self.cursor.time_s = time_s;
            self.cursor.clamp(duration_s);
        }
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        let key = (
            session.revision,
            self.cursor.time_s.to_bits(),
            self.shown,
            self.nondimensional,
        );
        if let Some((built, figures)) = &self.built
            && *built == key
        {
            return Arc::clone(figures);
        }
        let figures = Arc::new(match session.run(RunIdentity::Edited) {
            Some(run) => {
                let ghost = session.run(RunIdentity::FileValues);
                let label = session.editor.label();
                let current = LabelledRun::new(label, run).with_style(RunIdentity::Edited.style());
                let ghost = ghost.map(|g| {
                    LabelledRun::new(RunIdentity::FileValues.name(), g)
                        .with_style(RunIdentity::FileValues.style())
                });
                figures(
                    &edited_ship(session),
                    &current,
                    ghost.as_ref(),
                    &self.options(),
                )
            }
            None => Vec::new(),
        });
        self.builds += 1;
        self.built = Some((key, Arc::clone(&figures)));
        figures
    }

    fn fit(&mut self) {
        self.plot.fit();
    }
}
