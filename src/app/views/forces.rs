//! The hull-forces view: Fig. 5 (drift), Fig. 6 (yaw) or Fig. 7 (cross flow),
//! switchable from the tab bar, from the edited coefficients with the file's curves in
//! grey behind them. Each figure keeps its own pan and zoom.

use std::collections::HashMap;
use std::sync::Arc;

use eframe::egui;

use super::figures::{CachedPlot, forces_figure};
use super::{AppView, ViewContext};
use crate::app::session::Session;
use crate::plot::figure::Figure;
use crate::plot::figures::FigureName;

/// Which of Figs. 5-7 the hull-forces view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum HullFigure {
    #[default]
    Drift,
    Yaw,
    CrossFlow,
}

impl HullFigure {
    pub const ALL: [HullFigure; 3] = [HullFigure::Drift, HullFigure::Yaw, HullFigure::CrossFlow];

    fn figure(self) -> FigureName {
        match self {
            HullFigure::Drift => FigureName::Fig5,
            HullFigure::Yaw => FigureName::Fig6,
            HullFigure::CrossFlow => FigureName::Fig7,
        }
    }

    fn title(self) -> &'static str {
        match self {
            HullFigure::Drift => "Fig. 5 drift",
            HullFigure::Yaw => "Fig. 6 yaw",
            HullFigure::CrossFlow => "Fig. 7 cross flow",
        }
    }
}

#[derive(Default)]
pub struct ForcesView {
    pub shown: HullFigure,
    plots: HashMap<HullFigure, CachedPlot>,
}

impl ForcesView {
    fn plot(&mut self) -> &mut CachedPlot {
        self.plots.entry(self.shown).or_default()
    }
}

impl AppView for ForcesView {
    fn title(&self) -> &'static str {
        "Hull forces"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let figures = self.figures(ctx.session);
        self.plot().show(ui, ctx, &figures);
    }

    fn toolbar(&mut self, ui: &mut egui::Ui) {
        for figure in HullFigure::ALL {
            ui.selectable_value(&mut self.shown, figure, figure.title());
        }
        ui.separator();
    }

    fn figures(&mut self, session: &Session) -> Arc<Vec<Figure>> {
        let name = self.shown.figure();
        self.plot()
            .figures(session, || vec![forces_figure(name, session)])
    }

    fn fit(&mut self) {
        self.plot().fit();
    }
}
