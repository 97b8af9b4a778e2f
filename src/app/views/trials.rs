//! The trials view: the IMO MSC.137 verdict of the edited coefficients beside the file
//! values' (docs/trials.md), pass and fail coloured with their margins, the direct
//! spiral's passes (the file values' in grey behind), and the one-page report's export.
//! The trials re-run on a worker at every change of the ship, condition or speed while
//! the view is shown; a newer change makes a running one stale.

use std::sync::Arc;

use eframe::egui;

use super::{AppView, ViewContext};
use crate::app::background::{Background, WorkerFailed, repaint};
use crate::app::plot_view::PlotView;
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::condition::Condition;
use crate::model::ship::Ship;
use crate::plot::color::Color;
use crate::plot::figure::{Figure, LineStyle};
use crate::plot::figures::trials_report::{self, FAIL_COLOR, PASS_COLOR};
use crate::ship::file::ShipFile;
use crate::ship::validate::validate;
use crate::trials::{Side, TrialsError, TrialsReport, Verdict, run_trials};
use crate::units::knots_to_m_s;

type TrialsResult = Result<Arc<TrialsReport>, Arc<TrialsError>>;

/// What one identity's trials were last asked for.
type Request = (ShipFile, Condition, f64);

#[derive(Default)]
pub struct TrialsView {
    worker: Background<RunIdentity, TrialsResult>,
    requested: [Option<Request>; 2],
    reports: [Option<Arc<TrialsReport>>; 2],
    problems: [Option<String>; 2],
    /// Bumped when a report arrives, so the plot redraws.
    revision: u64,
    figures: Arc<Vec<Figure>>,
    plot: PlotView,
    export_requested: bool,
    message: Option<String>,
}

fn slot(identity: RunIdentity) -> usize {
    match identity {
        RunIdentity::Edited => 0,
        RunIdentity::FileValues => 1,
    }
}

fn color32(color: Color) -> egui::Color32 {
    egui::Color32::from_rgb(color.r, color.g, color.b)
}

fn shown(value: Option<f64>) -> String {
    value.map_or("-".into(), |v| format!("{v:.3}"))
}

fn verdict_label(ui: &mut egui::Ui, verdict: Option<&Verdict>) {
    match verdict {
        Some(v) => {
            let text = if v.pass { "pass" } else { "FAIL" };
            ui.colored_label(color32(if v.pass { PASS_COLOR } else { FAIL_COLOR }), text);
        }
        None => {
            ui.label("…");
        }
    }
}

impl TrialsView {
    /// Asks for new trials of every identity whose ship, condition or speed changed.
    pub fn refresh(&mut self, session: &Session, wake: Option<&egui::Context>) {
        for (identity, file) in [
            (RunIdentity::Edited, &session.edited),
            (RunIdentity::FileValues, &session.file),
        ] {
            let i = slot(identity);
            let request = (file.clone(), session.condition, session.speed_kn);
            if self.requested[i].as_ref() == Some(&request) {
                continue;
            }
            self.requested[i] = Some(request);
            if let Err(violations) = validate(file) {
                self.problems[i] = violations.first().map(|v| v.to_string());
                self.reports[i] = None;
                continue;
            }
            if let Some(ctx) = wake {
                self.worker.set_wake(repaint(ctx));
            }
            let ship = Ship::from_file(file);
            let (condition, speed_m_s) = (session.condition, knots_to_m_s(session.speed_kn));
            // The trials spread over rayon's pool.
            self.worker.request(identity, move |_| {
                run_trials(&ship, condition, speed_m_s)
                    .map(Arc::new)
                    .map_err(Arc::new)
            });
        }
    }

    /// Takes in finished trials; true if any arrived.
    pub fn poll(&mut self) -> bool {
        let done = self.worker.poll();
        self.accept(done)
    }

    /// Waits for the trials under way (tests).
    pub fn wait(&mut self) {
        let done = self.worker.wait(std::time::Duration::from_secs(120));
        self.accept(done);
    }

    fn accept(&mut self, done: Vec<(RunIdentity, Result<TrialsResult, WorkerFailed>)>) -> bool {
        let arrived = !done.is_empty();
        for (identity, result) in done {
            let i = slot(identity);
            match result {
                Ok(Ok(report)) => {
                    self.reports[i] = Some(report);
                    self.problems[i] = None;
                }
                Ok(Err(e)) => {
                    self.reports[i] = None;
                    self.problems[i] = Some(e.to_string());
                }
                Err(e) => {
                    self.reports[i] = None;
                    self.problems[i] = Some(e.to_string());
                }
            }
        }
        if arrived {
            self.revision += 1;
            self.figures = Arc::new(self.build_figures());
        }
        arrived
    }

    pub fn is_busy(&self) -> bool {
        self.worker.is_busy()
    }

    /// The report of that identity, once its trials have finished.
    pub fn report(&self, identity: RunIdentity) -> Option<&TrialsReport> {
        self.reports[slot(identity)].as_deref()
    }

    /// The spiral's passes, the file values' in grey behind the edited ones.
    fn build_figures(&self) -> Vec<Figure> {
        let Some(edited) = self.report(RunIdentity::Edited) else {
            return Vec::new();
        };
        let mut panel = trials_report::spiral_panel(edited);
        if let Some(ghost) = self.report(RunIdentity::FileValues) {
            let style = RunIdentity::FileValues.style().line(0);
            let mut behind: Vec<_> = trials_report::spiral_panel(ghost)
                .series
                .into_iter()
                .map(|mut s| {
                    s.style = LineStyle {
                        width: 3.0,
                        ..style
                    };
                    s.label = format!("{} ({})", s.label, RunIdentity::FileValues.name());
                    s
                })
                .collect();
            behind.append(&mut panel.series);
            panel.series = behind;
        }
        vec![Figure::new(
            format!("{}: direct spiral", edited.ship_name),
            1,
            vec![panel],
        )]
    }

    fn table(&self, ui: &mut egui::Ui) {
        let edited = self.report(RunIdentity::Edited);
        let ghost = self.report(RunIdentity::FileValues);
        let Some(rows) = edited.or(ghost) else {
            ui.label(if self.is_busy() {
                "running the trials…"
            } else {
                "no trials yet"
            });
            return;
        };
        ui.label(format!(
            "{}, {}, {:.1} kn, L/V = {:.1} s; crash stop in {}",
            rows.ship_name,
            rows.condition,
            rows.speed_m_s * 3600.0 / 1852.0,
            rows.l_over_v_s,
            rows.crash_stop_condition
        ));
        egui::Grid::new("trials")
            .striped(true)
            .num_columns(8)
            .show(ui, |ui| {
                for head in [
                    "criterion",
                    "edited",
                    "limit",
                    "margin",
                    "verdict",
                    "side",
                    "file values",
                    "verdict",
                ] {
                    ui.strong(head);
                }
                ui.end_row();
                for v in &rows.verdicts {
                    let now = edited.and_then(|r| r.verdict(v.criterion));
                    let before = ghost.and_then(|r| r.verdict(v.criterion));
                    ui.label(v.criterion.title()).on_hover_text(format!(
                        "{} ({})",
                        v.criterion.name(),
                        v.criterion.unit()
                    ));
                    ui.monospace(shown(now.and_then(|n| n.value)));
                    ui.monospace(format!("{:.3}", v.limit));
                    ui.monospace(shown(now.and_then(|n| n.margin)));
                    verdict_label(ui, now);
                    ui.label(now.and_then(|n| n.side).map_or("-", Side::name));
                    ui.monospace(shown(before.and_then(|b| b.value)));
                    verdict_label(ui, before);
                    ui.end_row();
                }
            });
        for (name, report) in [("edited", edited), ("file values", ghost)] {
            if let Some(r) = report {
                let s = &r.spiral;
                ui.label(format!(
                    "{name}: {}; spiral loop {:.2} deg wide, r' {:.3} high, neutral rudder {} deg",
                    if r.pass() { "PASS" } else { "FAIL" },
                    s.loop_width_rad.to_degrees(),
                    s.loop_height_nondim,
                    shown(s.neutral_rudder_angle_rad.map(f64::to_degrees)),
                ));
            }
        }
        for problem in self.problems.iter().flatten() {
            ui.colored_label(color32(FAIL_COLOR), problem);
        }
    }

    /// Writes the edited trials' report where the user picks (PNG or SVG).
    fn export_report(&mut self) {
        let Some(report) = self.report(RunIdentity::Edited) else {
            self.message = Some("no trials to report yet".into());
            return;
        };
        let Some(path) = rfd::FileDialog::new()
            .add_filter("PNG", &["png"])
            .add_filter("SVG", &["svg"])
            .set_file_name("trials_report.png")
            .save_file()
        else {
            return;
        };
        let figure = trials_report::figure(report);
        let svg = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        let (png_path, svg_path) = if svg {
            (None, Some(path.as_path()))
        } else {
            (Some(path.as_path()), None)
        };
        self.message = Some(
            match crate::plot::export::write_figures(&[figure], (2400, 1400), png_path, svg_path) {
                Ok(()) => format!("wrote {}", path.display()),
                Err(e) => format!("{}: {e}", path.display()),
            },
        );
    }
}

impl AppView for TrialsView {
    fn title(&self) -> &'static str {
        "Trials"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        self.refresh(ctx.session, Some(ui.ctx()));
        self.poll();
        if std::mem::take(&mut self.export_requested) {
            self.export_report();
        }
        let figures = Arc::clone(&self.figures);
        let revision = self.revision;
        // The table on top, the spiral below it in the space left.
        self.table(ui);
        if let Some(message) = &self.message {
            ui.label(message);
        }
        ui.add_space(4.0);
        self.plot.show(ui, ctx.render_state, &figures, revision);
    }

    fn toolbar(&mut self, ui: &mut egui::Ui) {
        if ui.button("Export report…").clicked() {
            self.export_requested = true;
        }
    }

    fn figures(&mut self, _session: &Session) -> Arc<Vec<Figure>> {
        Arc::clone(&self.figures)
    }

    fn fit(&mut self) {
        self.plot.fit();
    }

    fn is_busy(&self) -> bool {
        self.worker.is_busy()
    }
}
