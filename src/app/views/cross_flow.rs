//! The cross-flow view (Fig. 8) from the edited coefficients, the file's curves in grey
//! behind it.

use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, forces_figure};
use super::{AppView, ViewContext};
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::FigureName;

#[derive(Default)]
pub struct CrossFlowView {
    plot: CachedPlot,
}

impl AppView for CrossFlowView {
    fn title(&self) -> &'static str {
        "Cross flow"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let figures = self.figures(ctx.session);
        self.plot.show(ui, ctx, &figures);
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        self.plot
            .figures(session, || vec![forces_figure(FigureName::Fig8, session)])
    }

    fn fit(&mut self) {
        self.plot.fit();
    }
}
