//! The views of the session's runs drawn as one figure each: the trajectory (the
//! edited run's track with the hull's outlines) and the time histories (rudder,
//! heading, yaw rate, speed, drift and shaft rate against time), the file's values as
//! a ghost behind the edited run.

use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, extent, runs_figure, whole_run_switch};
use super::{AppView, ViewContext};
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::FigureName;

pub struct RunsView {
    title: &'static str,
    figure: FigureName,
    plot: CachedPlot,
    /// Draw the whole run instead of up to 720 deg of heading change.
    pub whole_run: bool,
}

impl RunsView {
    fn new(title: &'static str, figure: FigureName) -> Self {
        Self {
            title,
            figure,
            plot: CachedPlot::default(),
            whole_run: false,
        }
    }

    pub fn trajectory() -> Self {
        Self::new("Trajectory", FigureName::Trajectory)
    }

    pub fn time() -> Self {
        Self::new("Time histories", FigureName::Timeseries)
    }
}

impl AppView for RunsView {
    fn title(&self) -> &'static str {
        self.title
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let figures = self.figures(ctx.session);
        self.plot.show(ui, ctx, &figures);
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        let (whole_run, figure) = (self.whole_run, self.figure);
        self.plot.figures_for(session, u64::from(whole_run), || {
            vec![runs_figure(figure, session, extent(whole_run))]
        })
    }

    fn toolbar(&mut self, ui: &mut egui::Ui) {
        whole_run_switch(ui, &mut self.whole_run);
    }

    fn fit(&mut self) {
        self.plot.fit();
    }

    fn to_screen(&self, panel: usize, data: [f64; 2]) -> Option<egui::Pos2> {
        self.plot.to_screen(panel, data)
    }
}
