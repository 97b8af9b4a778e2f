//! What the plot views share: the figures built from the session (runs labelled and
//! styled by their identity, the file's curves in grey behind the edited ones), and a
//! plot that rebuilds its figures only when the session's revision changes.

use std::sync::Arc;

use eframe::egui;

use super::ViewContext;
use crate::app::plot_view::PlotView;
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::model::ship::Ship;
use crate::plot::figure::{Dash, Figure};
use crate::plot::figures::{FigureName, LabelledRun, build};
use crate::ship::validate::validate;

/// The ship the figures show: the edited one where its values are valid, else the
/// file's.
pub(super) fn edited_ship(session: &Session) -> Ship {
    if validate(&session.edited).is_ok() {
        Ship::from_file(&session.edited)
    } else {
        Ship::from_file(&session.file)
    }
}

/// A figure of the session's runs (trajectory, time histories), each run labelled and
/// drawn as its identity says: the edited run under the maneuver's name, the file's
/// values as a grey ghost.
pub fn runs_figure(name: FigureName, session: &Session) -> Figure {
    let maneuver = session.editor.label();
    let runs: Vec<LabelledRun> = session
        .runs()
        .map(|(identity, run)| {
            let label = match identity {
                RunIdentity::Edited => maneuver.clone(),
                RunIdentity::FileValues => identity.name().to_owned(),
            };
            LabelledRun::new(label, run).with_style(identity.style())
        })
        .collect();
    build(name, &edited_ship(session), &runs)
}

/// A figure of the ship's forces (Figs. 5-10) from the edited coefficients, with the
/// file's solid curves (totals and characteristics) in grey behind them, so a
/// coefficient change shows against where it started.
pub fn forces_figure(name: FigureName, session: &Session) -> Figure {
    let mut edited = build(name, &edited_ship(session), &[]);
    let file = build(name, &Ship::from_file(&session.file), &[]);
    let identity = RunIdentity::FileValues;
    let ghost = identity.style().line(0);
    for (panel, base) in edited.panels.iter_mut().zip(file.panels) {
        let mut ghosts: Vec<_> = base
            .series
            .into_iter()
            .filter(|s| s.style.dash == Dash::Solid && !s.label.is_empty())
            .map(|mut s| {
                s.style.color = ghost.color;
                s.style.dash = ghost.dash;
                s.label = format!("{} ({})", s.label, identity.name());
                s
            })
            .collect();
        // Behind the edited curves; identical curves then simply hide the ghost.
        ghosts.append(&mut panel.series);
        panel.series = ghosts;
    }
    edited
}

/// A plot and the figures it last showed with the session revision they were built
/// at (shared, not copied, frame to frame).
#[derive(Default)]
pub struct CachedPlot {
    plot: PlotView,
    built: Option<(u64, Arc<Vec<Figure>>)>,
}

impl CachedPlot {
    /// The figures for `session`, from `build` only when the session has changed.
    pub fn figures(
        &mut self,
        session: &Session,
        build: impl FnOnce() -> Vec<Figure>,
    ) -> Arc<Vec<Figure>> {
        if let Some((revision, figures)) = &self.built
            && *revision == session.revision
        {
            return Arc::clone(figures);
        }
        let figures = Arc::new(build());
        self.built = Some((session.revision, Arc::clone(&figures)));
        figures
    }

    /// Draws `figures` (from [`Self::figures`]) in all the space `ui` has.
    pub fn show(&mut self, ui: &mut egui::Ui, ctx: &ViewContext<'_>, figures: &[Figure]) {
        self.plot
            .show(ui, ctx.render_state, figures, ctx.session.revision);
    }

    pub fn fit(&mut self) {
        self.plot.fit();
    }
}
