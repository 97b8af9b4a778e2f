//! The views of force curves drawn from the edited coefficients, the file's curves in
//! grey behind them: cross flow (Fig. 8), and the propeller and rudder (Figs. 9 and
//! 10 side by side).

use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, forces_figure};
use super::{AppView, ViewContext};
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::FigureName;

pub struct CurvesView {
    title: &'static str,
    figures: &'static [FigureName],
    plot: CachedPlot,
}

impl CurvesView {
    fn new(title: &'static str, figures: &'static [FigureName]) -> Self {
        Self {
            title,
            figures,
            plot: CachedPlot::default(),
        }
    }

    pub fn cross_flow() -> Self {
        Self::new("Cross flow", &[FigureName::Fig8])
    }

    pub fn propulsion() -> Self {
        Self::new("Propeller, rudder", &[FigureName::Fig9, FigureName::Fig10])
    }
}

impl AppView for CurvesView {
    fn title(&self) -> &'static str {
        self.title
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let figures = self.figures(ctx.session);
        self.plot.show(ui, ctx, &figures);
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        let names = self.figures;
        self.plot.figures(session, || {
            names.iter().map(|n| forces_figure(*n, session)).collect()
        })
    }

    fn fit(&mut self) {
        self.plot.fit();
    }
}
