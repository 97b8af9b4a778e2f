//! The propeller and rudder view (Figs. 9 and 10, side by side) from the edited
//! coefficients, the file's curves in grey behind them.

use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, forces_figure};
use super::{AppView, ViewContext};
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::FigureName;

#[derive(Default)]
pub struct PropulsionView {
    plot: CachedPlot,
}

impl AppView for PropulsionView {
    fn title(&self) -> &'static str {
        "Propeller and rudder"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let figures = self.figures(ctx.session);
        self.plot.show(ui, ctx, &figures);
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        self.plot.figures(session, || {
            vec![
                forces_figure(FigureName::Fig9, session),
                forces_figure(FigureName::Fig10, session),
            ]
        })
    }

    fn fit(&mut self) {
        self.plot.fit();
    }
}
