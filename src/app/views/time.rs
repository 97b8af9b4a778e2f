//! The time-history view: rudder, heading, yaw rate, speed, drift and shaft rate of
//! the edited run against time, the file's values as a ghost behind it.

use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, extent, runs_figure, whole_run_switch};
use super::{AppView, ViewContext};
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::FigureName;

#[derive(Default)]
pub struct TimeView {
    plot: CachedPlot,
    /// Draw the whole run instead of up to 720 deg of heading change.
    pub whole_run: bool,
}

impl AppView for TimeView {
    fn title(&self) -> &'static str {
        "Time histories"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let figures = self.figures(ctx.session);
        self.plot.show(ui, ctx, &figures);
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        let whole_run = self.whole_run;
        self.plot.figures_for(session, u64::from(whole_run), || {
            vec![runs_figure(
                FigureName::Timeseries,
                session,
                extent(whole_run),
            )]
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
