//! The views of the session's runs drawn as one figure each: the trajectory (the
//! edited run's track with the hull's outlines) and the time histories (rudder,
//! heading, yaw rate, speed, drift and shaft rate against time, or with "forces" the
//! X, Y and N of each mechanism and their total), the file's values as a ghost behind
//! the edited run (a column of its own for the forces). Both show the run's time cursor, shared with the
//! playback view: a line in every time plot, the hull in red on the track; a click or drag in
//! a time plot moves it (a right-button drag pans there).

use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, edited_ship, extent, runs_figure, whole_run_switch};
use super::{AppView, ViewContext};
use crate::app::cursor_controls::{keys, run_duration_s, tick, transport};
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::cursor::{mark_time_histories, mark_trajectory};
use crate::plot::figures::{FigureName, HullOutline};

pub struct RunsView {
    title: &'static str,
    figure: FigureName,
    plot: CachedPlot,
    /// Draw the whole run instead of up to 720 deg of heading change.
    pub whole_run: bool,
    /// Show the time cursor and its controls.
    pub show_cursor: bool,
    /// The time histories of the forces (X, Y, N by mechanism) instead of the motion.
    pub forces: bool,
    /// The cursor's time when the view was last shown (what it exports).
    time_s: f64,
}

impl RunsView {
    fn new(title: &'static str, figure: FigureName) -> Self {
        Self {
            title,
            figure,
            plot: CachedPlot::default(),
            whole_run: false,
            show_cursor: true,
            forces: false,
            time_s: 0.0,
        }
    }

    pub fn trajectory() -> Self {
        Self::new("Trajectory", FigureName::Trajectory)
    }

    pub fn time() -> Self {
        Self::new("Time histories", FigureName::Timeseries)
    }

    /// The runs' figure with the cursor drawn at `time_s` where it is shown.
    fn figure(name: FigureName, whole_run: bool, session: &Session, time_s: Option<f64>) -> Figure {
        let mut figure = runs_figure(name, session, extent(whole_run));
        match (time_s, name) {
            (Some(t), FigureName::Timeseries | FigureName::ForceHistory) => {
                mark_time_histories(&mut figure, t);
            }
            (Some(t), _) => {
                if let Some(run) = session.run(RunIdentity::Edited) {
                    let outline = HullOutline::of_ship(&edited_ship(session));
                    mark_trajectory(&mut figure, &outline, &run.history, t);
                }
            }
            (None, _) => {}
        }
        figure
    }

    /// The figure shown: the view's own, or the forces' in place of the motion's.
    fn shown(&self) -> FigureName {
        match self.figure {
            FigureName::Timeseries if self.forces => FigureName::ForceHistory,
            name => name,
        }
    }
}

impl AppView for RunsView {
    fn title(&self) -> &'static str {
        self.title
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let duration_s = run_duration_s(ctx.session);
        if self.show_cursor {
            keys(ui, ctx.cursor, duration_s);
            transport(ui, ctx.cursor, duration_s);
            tick(ui, ctx.cursor, duration_s);
        }
        self.time_s = ctx.cursor.time_s;
        let scrubbing = self.show_cursor && self.figure == FigureName::Timeseries;
        self.plot
            .set_cursor_mode(scrubbing, self.show_cursor && ctx.cursor.playing);
        let figures = self.figures(ctx.session);
        if let Some((_, [time_s, _])) = self.plot.show(ui, ctx, &figures)
            && scrubbing
        {
            ctx.cursor.time_s = time_s;
            ctx.cursor.clamp(duration_s);
        }
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        let time_s = self.show_cursor.then_some(self.time_s);
        let (name, whole_run) = (self.shown(), self.whole_run);
        let setting = (whole_run, time_s.map(f64::to_bits), name);
        self.plot.figures_for(session, setting, || {
            vec![Self::figure(name, whole_run, session, time_s)]
        })
    }

    fn toolbar(&mut self, ui: &mut egui::Ui) {
        whole_run_switch(ui, &mut self.whole_run);
        if self.figure == FigureName::Timeseries {
            ui.checkbox(&mut self.forces, "forces").on_hover_text(
                "X, Y and N of each mechanism and their total against time, for the edited run and the file values",
            );
        }
        ui.checkbox(&mut self.show_cursor, "cursor")
            .on_hover_text("The time cursor, shared with the playback view: space plays, the arrows step; click or drag in a time plot to move it");
    }

    fn fit(&mut self) {
        self.plot.fit();
    }

    fn to_screen(&self, panel: usize, data: [f64; 2]) -> Option<egui::Pos2> {
        self.plot.to_screen(panel, data)
    }
}
