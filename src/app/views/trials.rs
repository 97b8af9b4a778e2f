//! The trials view: the IMO MSC.137 verdict of the edited coefficients beside the file
//! values' (docs/trials.md), pass and fail coloured with their margins and each
//! criterion's unit; the pull-out's steady and residual yaw rates on both sides and
//! the reverse spiral's neutral angle; the direct spiral's passes with the reverse
//! spiral and the pull-out's residual rates drawn over them (the file values' in grey
//! behind), and the one-page report's export. The trials (and the reverse spiral beside
//! them) re-run on a worker at every change of the ship, condition or speed while the
//! view is shown; a newer change makes a running one stale.

use std::sync::Arc;

use eframe::egui;

use super::{AppView, ViewContext};
use crate::app::background::{Background, WorkerFailed, repaint};
use crate::app::plot_view::PlotView;
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::characteristics::Characteristics;
use crate::characteristics::pullout::PulloutSide;
use crate::characteristics::reverse_spiral::ReverseSpiralResult;
use crate::condition::Condition;
use crate::maneuver::reverse_spiral::ReverseSpiral;
use crate::maneuver::{Maneuver, RunSetup, simulate};
use crate::model::ship::Ship;
use crate::plot::color::Color;
use crate::plot::figure::{Dash, Figure, LegendPosition, LineStyle, Series};
use crate::plot::figures::trials_report::{self, FAIL_COLOR, PASS_COLOR};
use crate::ship::file::ShipFile;
use crate::ship::validate::validate;
use crate::trials::{PULLOUT_RUDDER_DEG, Side, TrialsError, TrialsReport, Verdict, run_trials};
use crate::units::knots_to_m_s;

/// The reverse spiral's largest commanded r': within what the tanker's 25 deg direct
/// spiral reaches, and held by the controller on the stable and the unstable tanker
/// (tests/trials.rs).
pub const REVERSE_SPIRAL_MAX_NONDIM: f64 = 0.5;

/// The trials and the reverse spiral run beside them.
pub struct TrialsOutcome {
    pub report: TrialsReport,
    pub reverse_spiral: ReverseSpiralResult,
}

type TrialsResult = Result<Arc<TrialsOutcome>, Arc<TrialsError>>;

/// The trials and, in parallel, the reverse spiral at the trials' condition and speed.
fn run_with_reverse_spiral(
    ship: &Ship,
    condition: Condition,
    speed_m_s: f64,
) -> Result<TrialsOutcome, TrialsError> {
    let reverse = || {
        let maneuver = Maneuver::ReverseSpiral(ReverseSpiral {
            max_yaw_rate_nondim: REVERSE_SPIRAL_MAX_NONDIM,
        });
        let mut setup = RunSetup::new(ship, condition, maneuver);
        setup.approach_speed_m_s = speed_m_s;
        let run = simulate(ship, &setup).map_err(|source| TrialsError::Run {
            trial: "reverse spiral",
            source,
        })?;
        Ok(match Characteristics::of(&run) {
            Characteristics::ReverseSpiral(result) => result,
            _ => ReverseSpiralResult::default(),
        })
    };
    let (report, reverse_spiral) = rayon::join(|| run_trials(ship, condition, speed_m_s), reverse);
    Ok(TrialsOutcome {
        report: report?,
        reverse_spiral: reverse_spiral?,
    })
}

/// What one identity's trials were last asked for.
type Request = (ShipFile, Condition, f64);

#[derive(Default)]
pub struct TrialsView {
    worker: Background<RunIdentity, TrialsResult>,
    requested: [Option<Request>; 2],
    reports: [Option<Arc<TrialsOutcome>>; 2],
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

/// A criterion's unit in words.
fn unit_words(unit: &str) -> &'static str {
    match unit {
        "L" => "ship lengths",
        _ => "degrees",
    }
}

/// A pull-out side's steady and residual yaw rates (deg/s), "-" where it has none;
/// "(unsteady)" where a phase did not settle within the cap.
fn pullout_rates(side: Option<PulloutSide>) -> (String, String) {
    match side {
        Some(s) => {
            let mark = if s.steady { "" } else { " (unsteady)" };
            (
                format!("{:.3}", s.steady_yaw_rate_rad_s.to_degrees()),
                format!("{:.3}{mark}", s.residual_yaw_rate_rad_s.to_degrees()),
            )
        }
        None => ("-".into(), "-".into()),
    }
}

/// The reverse spiral's points: mean rudder angle against mean r'.
fn reverse_spiral_series(result: &ReverseSpiralResult) -> Series {
    Series {
        label: format!("reverse spiral, r' held to ±{REVERSE_SPIRAL_MAX_NONDIM}"),
        points: result
            .points
            .iter()
            .map(|p| [p.mean_rudder_angle_rad.to_degrees(), p.yaw_rate_nondim])
            .collect(),
        style: LineStyle {
            width: 2.5,
            ..LineStyle::dashed(Color::series(2), Dash::Dotted)
        },
    }
}

/// The pull-out's residual r' after each turn, as a short mark across midships (the
/// port one shorter, so that equal residuals both show).
fn pullout_series(report: &TrialsReport) -> Vec<Series> {
    let p = &report.pullout;
    [("starboard", p.starboard, 3, 2.0), ("port", p.port, 4, 1.0)]
        .into_iter()
        .filter_map(|(name, side, colour, half_deg)| {
            let r = side?.residual_yaw_rate_nondim;
            Some(Series {
                label: format!("pull-out residual r' after the {name} turn"),
                points: vec![[-half_deg, r], [half_deg, r]],
                style: LineStyle {
                    width: 4.0,
                    ..LineStyle::solid(Color::series(colour))
                },
            })
        })
        .collect()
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
                run_with_reverse_spiral(&ship, condition, speed_m_s)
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
        self.outcome(identity).map(|o| &o.report)
    }

    /// The trials and reverse spiral of that identity, once finished.
    pub fn outcome(&self, identity: RunIdentity) -> Option<&TrialsOutcome> {
        self.reports[slot(identity)].as_deref()
    }

    /// The spiral's passes, the file values' in grey behind the edited ones, with the
    /// edited ship's reverse spiral and its pull-out's residual rates at midships.
    fn build_figures(&self) -> Vec<Figure> {
        let Some(edited) = self.outcome(RunIdentity::Edited) else {
            return Vec::new();
        };
        let mut panel = trials_report::spiral_panel(&edited.report);
        if let Some(ghost) = self.report(RunIdentity::FileValues) {
            let style = RunIdentity::FileValues.style().line(0);
            // One legend line for both grey passes: the legend stays in the corner
            // the curves leave free.
            let mut behind: Vec<_> = trials_report::spiral_panel(ghost)
                .series
                .into_iter()
                .enumerate()
                .map(|(i, mut s)| {
                    s.style = LineStyle {
                        width: 3.0,
                        ..style
                    };
                    s.label = if i == 0 {
                        format!("both passes ({})", RunIdentity::FileValues.name())
                    } else {
                        String::new()
                    };
                    s
                })
                .collect();
            behind.append(&mut panel.series);
            panel.series = behind;
        }
        panel
            .series
            .push(reverse_spiral_series(&edited.reverse_spiral));
        panel.series.extend(pullout_series(&edited.report));
        // A spiral runs from port rudder and port turn (top left) to starboard rudder
        // and starboard turn (bottom right): the bottom left is free.
        panel.legend = LegendPosition::BottomLeft;
        vec![Figure::new(
            format!(
                "{}: direct and reverse spiral, pull-out",
                edited.report.ship_name
            ),
            1,
            vec![panel],
        )]
    }

    /// The criteria, each with its unit, edited beside the file values.
    fn criteria(ui: &mut egui::Ui, edited: Option<&TrialsReport>, ghost: Option<&TrialsReport>) {
        let Some(rows) = edited.or(ghost) else {
            return;
        };
        egui::Grid::new("trials")
            .striped(true)
            .num_columns(9)
            .show(ui, |ui| {
                for head in [
                    "criterion",
                    "unit",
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
                        unit_words(v.criterion.unit())
                    ));
                    ui.label(v.criterion.unit())
                        .on_hover_text(unit_words(v.criterion.unit()));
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
    }

    /// The pull-out's turns and what is left of them, both sides, edited beside the
    /// file values.
    fn pullout(ui: &mut egui::Ui, edited: Option<&TrialsReport>, ghost: Option<&TrialsReport>) {
        egui::Grid::new("pull-out")
            .striped(true)
            .num_columns(6)
            .show(ui, |ui| {
                for head in [
                    format!("pull-out, {PULLOUT_RUDDER_DEG:.0} deg rudder"),
                    "unit".to_owned(),
                    "edited: steady r".to_owned(),
                    "residual r".to_owned(),
                    "file values: steady r".to_owned(),
                    "residual r".to_owned(),
                ] {
                    ui.strong(head);
                }
                ui.end_row();
                let side = |r: Option<&TrialsReport>, port: bool| {
                    r.and_then(|r| {
                        if port {
                            r.pullout.port
                        } else {
                            r.pullout.starboard
                        }
                    })
                };
                for (name, port) in [("turn to starboard", false), ("turn to port", true)] {
                    ui.label(name);
                    ui.label("deg/s").on_hover_text(
                        "yaw rate, + to starboard; the residual with the rudder amidships",
                    );
                    for report in [edited, ghost] {
                        let (steady, residual) = pullout_rates(side(report, port));
                        ui.monospace(steady);
                        ui.monospace(residual);
                    }
                    ui.end_row();
                }
            });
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
        Self::criteria(ui, edited, ghost);
        ui.add_space(4.0);
        Self::pullout(ui, edited, ghost);
        ui.add_space(4.0);
        for identity in [RunIdentity::Edited, RunIdentity::FileValues] {
            if let Some(o) = self.outcome(identity) {
                let (r, reverse) = (&o.report, &o.reverse_spiral);
                let s = &r.spiral;
                let held = reverse.points.iter().filter(|p| p.held).count();
                ui.label(format!(
                    "{}: {}; spiral loop {:.2} deg wide, r' {:.3} high, neutral rudder {} deg; reverse spiral (r' ±{REVERSE_SPIRAL_MAX_NONDIM}): neutral rudder {} deg, {held}/{} held",
                    identity.name(),
                    if r.pass() { "PASS" } else { "FAIL" },
                    s.loop_width_rad.to_degrees(),
                    s.loop_height_nondim,
                    shown(s.neutral_rudder_angle_rad.map(f64::to_degrees)),
                    shown(reverse.neutral_rudder_angle_rad.map(f64::to_degrees)),
                    reverse.points.len(),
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

    /// The trials' own state, not the side panel's run.
    fn status(&self, _session: &Session) -> String {
        if self.is_busy() {
            return "running the trials and the reverse spiral…".to_owned();
        }
        match self.report(RunIdentity::Edited) {
            Some(r) => format!(
                "trials of {} at {:.1} kn: {}",
                r.ship_name,
                r.speed_m_s * 3600.0 / 1852.0,
                if r.pass() { "pass" } else { "FAIL" }
            ),
            None => "no trials yet".to_owned(),
        }
    }
}
