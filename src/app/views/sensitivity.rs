//! The app's sensitivity explorer: a sweep of every coefficient at -p % and +p %
//! ([`crate::sensitivity`]) for the current maneuver, run on the background worker
//! with a progress bar and a Cancel button. One sweep gives every characteristic: the
//! heat map shows the whole matrix of elasticities, and a click on a cell shows that
//! characteristic's tornado chart and selects the coefficient's slider; the tornado's
//! bars select theirs too.

use std::sync::Arc;

use eframe::egui;
use eframe::egui_wgpu::RenderState;

use super::study_controls::{session_subject, subject_switch};
use super::study_run::{Arrived, StudyRun};
use super::{AppView, ViewContext};
use crate::app::plot_view::HoverText;
use crate::app::session::Session;
use crate::characteristics::Characteristic;
use crate::maneuver::Maneuver;
use crate::plot::color::Color;
use crate::plot::figure::{Figure, LineStyle};
use crate::plot::figures::heat_map::{self, DEFAULT_ROWS};
use crate::plot::figures::tornado::{self, DEFAULT_BARS};
use crate::sensitivity::matrix::Matrix;
use crate::sensitivity::runs::{LeftOut, LeftOutReason};
use crate::sensitivity::{
    DEFAULT_PERCENT, SensitivityError, Sweep, SweepRuns, SweepSetup, run_sweep,
};
use crate::study::StudySubject;
use crate::trials::Criterion;

/// Which chart the view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Chart {
    /// Every characteristic's elasticities at once.
    HeatMap,
    /// The chosen characteristic's ranking.
    Tornado,
}

pub struct SensitivityView {
    pub characteristic: Option<Characteristic>,
    pub percent: f64,
    /// Whether the main dimensions are swept too (off: they change the ship, not its
    /// hydrodynamics).
    pub include_dimensions: bool,
    /// Sweep the MSC.137 trials' margins instead of the maneuver's characteristics.
    pub trials: bool,
    pub chart: Chart,
    run: StudyRun<SweepRuns, SensitivityError>,
    /// The runs of the last finished sweep, their matrix, and their ranking of the
    /// chosen characteristic.
    runs: Option<Arc<SweepRuns>>,
    pub matrix: Option<Arc<Matrix>>,
    pub sweep: Option<Arc<Sweep>>,
    /// The heat map's cell last clicked: (row of the matrix, column).
    selected_cell: Option<(usize, usize)>,
    /// What the tornado shows and how it ranks, above the plot.
    tornado_note: String,
    /// The ship, condition and maneuver the runs were made for, for titles, and the
    /// coefficients edited then, for the caption (those of the sweep started last are
    /// the run's).
    context: String,
    caption: String,
}

impl Default for SensitivityView {
    fn default() -> Self {
        Self {
            characteristic: None,
            percent: DEFAULT_PERCENT,
            include_dimensions: false,
            trials: false,
            chart: Chart::HeatMap,
            run: StudyRun::default(),
            runs: None,
            matrix: None,
            sweep: None,
            selected_cell: None,
            tornado_note: String::new(),
            context: String::new(),
            caption: String::new(),
        }
    }
}

/// The characteristic a sweep starts with: the one its sensitivity is usually quoted
/// for (the tactical diameter's margin for the trials).
fn default_characteristic(subject: &StudySubject) -> Option<Characteristic> {
    let maneuver = match subject {
        StudySubject::Trials => return Some(Criterion::TacticalDiameter.margin()),
        StudySubject::Maneuver(maneuver) => maneuver,
    };
    match maneuver {
        Maneuver::Zigzag(_) => Some(Characteristic::FirstOvershoot),
        Maneuver::Turning(_) => Some(Characteristic::TacticalDiameter),
        Maneuver::Crashback(_) => Some(Characteristic::HeadReach),
        Maneuver::InitialTurning(_) => Some(Characteristic::InitialTurningTrack),
        Maneuver::Spiral(_) => Some(Characteristic::SpiralLoopWidth),
        Maneuver::ReverseSpiral(_) => Some(Characteristic::ReverseSpiralNeutralRudderAngle),
        Maneuver::Pullout(_) => Some(Characteristic::PulloutStarboardResidualYawRate),
        Maneuver::Orders(_) => None,
    }
}

/// Names what the sweep did not move, and why: "not swept: at 0, with no relative
/// change: C_DR0(0°), ...; main dimensions (the switch sweeps them): L_pp, ...".
pub fn left_out_line(left_out: &[LeftOut]) -> Option<String> {
    let names = |reason: LeftOutReason| {
        left_out
            .iter()
            .filter(|l| l.reason == reason)
            .map(|l| l.symbol.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut parts = Vec::new();
    for (reason, what) in [
        (LeftOutReason::Zero, "at 0, with no relative change"),
        (
            LeftOutReason::Dimension,
            "main dimensions (\"main dimensions\" sweeps them)",
        ),
    ] {
        let names = names(reason);
        if !names.is_empty() {
            parts.push(format!("{what}: {names}"));
        }
    }
    (!parts.is_empty()).then(|| format!("Not swept: {}.", parts.join("; ")))
}

impl SensitivityView {
    /// Where on screen the tornado's bar of the row ranked `rank` (0 the largest
    /// effect) was drawn: the middle of its -p % bar, or of its +p % bar where that one
    /// is missing.
    pub fn bar_position(&self, rank: usize) -> Option<egui::Pos2> {
        if self.chart != Chart::Tornado {
            return None;
        }
        let point = tornado::bar_point(self.sweep.as_ref()?, DEFAULT_BARS, rank)?;
        self.run.plot.to_screen(0, point)
    }

    /// Where on screen the heat map's cell of matrix row `row` and column `column`
    /// was drawn.
    pub fn cell_position(&self, row: usize, column: usize) -> Option<egui::Pos2> {
        if self.chart != Chart::HeatMap {
            return None;
        }
        let matrix = self.matrix.as_ref()?;
        let point = heat_map::cell_point(matrix, DEFAULT_ROWS, row, column);
        self.run.plot.to_screen(0, point)
    }

    pub fn is_running(&self) -> bool {
        self.run.is_running()
    }

    /// Why the last sweep could not start, finish or rank, if it could not.
    pub fn problem(&self) -> Option<&str> {
        self.run.problem.as_deref()
    }

    /// Starts a sweep of the session's edited ship, condition, approach speed and
    /// maneuver; `ctx`, if given, is woken as it progresses.
    pub fn start(&mut self, session: &Session, ctx: Option<&egui::Context>) {
        let subject = match session_subject(session, self.trials) {
            Ok(subject) => subject,
            Err(e) => {
                self.run.problem = Some(e);
                return;
            }
        };
        let Some(characteristic) = self
            .characteristic
            .filter(|c| subject.characteristics().contains(c))
            .or_else(|| default_characteristic(&subject))
        else {
            self.run.problem =
                Some("a schedule of orders has no characteristics to sweep".to_owned());
            return;
        };
        self.characteristic = Some(characteristic);
        let mut file = session.edited.clone();
        file.approach_speed_kn = session.speed_kn;
        let setup = SweepSetup {
            percent: self.percent,
            include_dimensions: self.include_dimensions,
            ..SweepSetup::new(session.condition, subject)
        };
        self.run.start(session, self.trials, ctx, move |job| {
            let report = |done: usize, total: usize| job.report(done, total);
            run_sweep(&file, &setup, &report, job.cancel_flag())
        });
    }

    /// Takes a finished sweep's result; true when one arrived. The charts' titles name
    /// the ship, condition and maneuver of the sweep's start.
    pub fn poll(&mut self) -> bool {
        let done = self.run.poll();
        self.accept(done)
    }

    fn accept(&mut self, done: Arrived<SweepRuns>) -> bool {
        let runs = match done {
            Arrived::Nothing => return false,
            Arrived::Failed => return true,
            Arrived::Study(runs) => runs,
        };
        self.context = self.run.context.clone();
        self.caption = self.run.caption.clone();
        let matrix = Arc::new(runs.matrix());
        let runs = Arc::new(runs);
        self.matrix = Some(matrix);
        self.runs = Some(runs);
        self.selected_cell = None;
        self.rank();
        true
    }

    /// Ranks the last sweep's runs by the chosen characteristic and redraws the charts.
    fn rank(&mut self) {
        let (Some(runs), Some(characteristic)) = (&self.runs, self.characteristic) else {
            return;
        };
        match runs.ranking(characteristic) {
            Ok(sweep) => {
                self.sweep = Some(Arc::new(sweep));
                self.run.problem = None;
            }
            Err(e) => {
                self.sweep = None;
                self.run.problem = Some(e.to_string());
            }
        }
        self.redraw();
    }

    /// Builds the chart shown: the heat map with the clicked cell outlined, or the
    /// chosen characteristic's tornado.
    fn redraw(&mut self) {
        // The heat map's cells name themselves under the pointer; the tornado's bars
        // keep the axes' readout.
        self.run.plot.hover = match (self.chart, &self.matrix, &self.runs) {
            (Chart::HeatMap, Some(matrix), Some(runs)) => {
                Some(cell_hover(Arc::clone(matrix), Arc::clone(runs)))
            }
            _ => None,
        };
        let figure = match self.chart {
            Chart::HeatMap => self.matrix.as_ref().map(|matrix| {
                let mut figure = heat_map::figure(matrix, &self.context, DEFAULT_ROWS);
                // The scale and what was left out are in the window's own text, above
                // the plot (`color_key`): the figure's long caption would shrink to fit.
                if let Some(panel) = figure.panels.first_mut() {
                    panel.title = format!(
                        "the {} of {} coefficients with the largest |E|, largest first",
                        DEFAULT_ROWS.min(matrix.rows.len()),
                        matrix.rows.len()
                    );
                }
                if let Some((row, column)) = self.selected_cell {
                    outline_cell(&mut figure, matrix, row, column);
                }
                figure
            }),
            Chart::Tornado => self.sweep.as_ref().map(|sweep| {
                let mut figure = tornado::figure(sweep, &self.context, DEFAULT_BARS);
                // Its long caption (base value, ranking, what is not shown) goes to
                // the window's own text, which wraps instead of shrinking.
                if let Some(panel) = figure.panels.first_mut() {
                    self.tornado_note = std::mem::take(&mut panel.title);
                }
                figure
            }),
        };
        let caption = self.caption.clone();
        self.run.set_figures(
            figure
                .map(|mut figure| {
                    figure.caption = caption;
                    figure
                })
                .into_iter()
                .collect(),
        );
    }

    /// Chooses the characteristic to rank by; a finished sweep is re-ranked at once,
    /// without new runs.
    pub fn choose(&mut self, characteristic: Characteristic) {
        self.characteristic = Some(characteristic);
        self.rank();
    }

    /// Shows the heat map or the tornado.
    pub fn show_chart(&mut self, chart: Chart) {
        if self.chart != chart {
            self.chart = chart;
            self.redraw();
        }
    }

    /// A click on the heat map's cell (row, column): that characteristic's tornado,
    /// and the row's coefficient key, for the panel to select.
    fn open_cell(&mut self, row: usize, column: usize) -> Option<String> {
        let matrix = Arc::clone(self.matrix.as_ref()?);
        let characteristic = *matrix.characteristics.get(column)?;
        let key = matrix.rows.get(row)?.key.clone();
        self.selected_cell = Some((row, column));
        self.chart = Chart::Tornado;
        self.choose(characteristic);
        Some(key)
    }

    /// Asks the running sweep to stop; it finishes the runs in flight and reports
    /// "cancelled".
    pub fn cancel(&self) {
        self.run.cancel();
    }

    /// Blocks until a running sweep has finished (for tests and screenshots).
    pub fn wait(&mut self) {
        let done = self.run.wait();
        self.accept(done);
    }

    /// The characteristic picker: the maneuver's own characteristics, whatever they
    /// are; a new choice re-ranks the finished sweep and shows its tornado.
    fn characteristic_picker(&mut self, ui: &mut egui::Ui, subject: Option<&StudySubject>) {
        let label = ui.label("Tornado of");
        // The finished sweep's columns, or the subject's characteristics before one.
        let names = match &self.runs {
            Some(runs) => runs.characteristics.clone(),
            None => subject
                .map(StudySubject::characteristics)
                .unwrap_or_default(),
        };
        let selected = self
            .characteristic
            .filter(|c| names.contains(c))
            .or_else(|| subject.and_then(default_characteristic));
        let before = self.characteristic;
        egui::ComboBox::from_id_salt("sensitivity characteristic")
            .selected_text(selected.map_or_else(String::new, Characteristic::label))
            .show_ui(ui, |ui| {
                for name in names {
                    ui.selectable_value(&mut self.characteristic, Some(name), name.label());
                }
            })
            .response
            .labelled_by(label.id);
        if self.characteristic.is_none() {
            self.characteristic = selected;
        }
        if self.characteristic != before && before.is_some() {
            self.chart = Chart::Tornado;
            self.rank();
        }
    }

    /// The controls, the progress and the chart. Returns the key of the coefficient
    /// whose cell or bar was clicked.
    fn show(
        &mut self,
        ui: &mut egui::Ui,
        session: &Session,
        render_state: Option<&RenderState>,
    ) -> Option<String> {
        let subject = session_subject(session, self.trials).ok();
        ui.horizontal(|ui| {
            subject_switch(ui, &mut self.trials);
            ui.label("±");
            ui.add(
                egui::DragValue::new(&mut self.percent)
                    .range(0.5..=50.0)
                    .speed(0.5)
                    .suffix(" %"),
            );
            ui.checkbox(&mut self.include_dimensions, "main dimensions")
                .on_hover_text("also sweep L_pp, B, C_B, the drafts, LCB and k_zz");
            let hover = "re-simulate with each coefficient at -p % and +p %";
            if self.run.run_button(ui, ("Run sweep", hover)) {
                self.start(session, Some(ui.ctx()));
            }
            self.run.cancel_and_progress(ui);
        });
        ui.horizontal(|ui| {
            let mut chart = self.chart;
            ui.selectable_value(&mut chart, Chart::HeatMap, "Heat map")
                .on_hover_text("every characteristic at once; click a cell for its tornado");
            ui.selectable_value(&mut chart, Chart::Tornado, "Tornado")
                .on_hover_text("one characteristic's ranking; click a bar to select its slider");
            self.show_chart(chart);
            ui.separator();
            self.characteristic_picker(ui, subject.as_ref());
        });
        if let Some(problem) = &self.run.problem {
            ui.colored_label(egui::Color32::DARK_RED, problem);
        }
        if let Some(line) = self.runs.as_ref().and_then(|r| left_out_line(&r.left_out)) {
            ui.label(line);
        }
        match (self.chart, &self.matrix) {
            (Chart::HeatMap, Some(matrix)) => color_key(ui, matrix),
            (Chart::Tornado, _) if self.sweep.is_some() => {
                ui.label(self.tornado_note.as_str());
            }
            _ => {}
        }
        if !self.run.has_figures() {
            ui.add_space(12.0);
            ui.label(
                "Run a sweep to see which coefficients move which characteristic: each is set \
                 to -p % and +p % of its value in turn and the maneuver re-simulated. The heat \
                 map shows every characteristic at once; click a cell for that \
                 characteristic's tornado and the coefficient's slider.",
            );
            return None;
        }
        let point = self.run.show_plot(ui, render_state)?;
        match self.chart {
            Chart::HeatMap => {
                let (row, column) = heat_map::cell_at(self.matrix.as_ref()?, DEFAULT_ROWS, point)?;
                self.open_cell(row, column)
            }
            Chart::Tornado => tornado::row_at(self.sweep.as_ref()?, DEFAULT_BARS, point)
                .map(|row| row.key.clone()),
        }
    }
}

/// The heat map's hover: the cell's coefficient x characteristic, E, and each side's
/// change and run.
fn cell_hover(matrix: Arc<Matrix>, runs: Arc<SweepRuns>) -> HoverText {
    Box::new(move |panel, point| {
        (panel == 0)
            .then(|| heat_map::cell_hover(&matrix, &runs, DEFAULT_ROWS, point))
            .flatten()
    })
}

/// The heat map's colour key: what E is, swatches from -limit to +limit, and where
/// the limit comes from.
fn color_key(ui: &mut egui::Ui, matrix: &Matrix) {
    let limit = heat_map::scale_limit(matrix, DEFAULT_ROWS);
    ui.horizontal_wrapped(|ui| {
        ui.label(format!(
            "E = (dy/y)/(dc/c) from the ±{} % runs:",
            matrix.percent
        ));
        for fraction in [-1.0, -0.5, 0.0, 0.5, 1.0] {
            let e = fraction * limit;
            let color = heat_map::color_of(e, limit);
            let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, 14.0), egui::Sense::hover());
            ui.painter().rect_filled(
                rect,
                0.0,
                egui::Color32::from_rgb(color.r, color.g, color.b),
            );
            ui.label(if e == 0.0 {
                "0".to_owned()
            } else {
                format!("{e:+}")
            });
        }
        ui.label(format!(
            "({}; grey: not computed)",
            heat_map::scale_text(limit, heat_map::shown_largest(matrix, DEFAULT_ROWS))
        ));
    });
}

/// Outlines the heat map's cell (row, column), as [`heat_map::figure`] drew it.
fn outline_cell(figure: &mut Figure, matrix: &Matrix, row: usize, column: usize) {
    let index = row * matrix.characteristics.len() + column;
    if let Some(shape) = figure
        .panels
        .first_mut()
        .and_then(|p| p.shapes.get_mut(index))
    {
        shape.outline = Some(LineStyle {
            width: 3.0,
            ..LineStyle::solid(Color::BLACK)
        });
    }
}

impl AppView for SensitivityView {
    fn title(&self) -> &'static str {
        "Sensitivity"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        if let Some(key) = self.show(ui, ctx.session, ctx.render_state) {
            ctx.select_coefficient = Some(key);
        }
    }

    fn figures(&mut self, _session: &Session) -> Arc<Vec<Figure>> {
        self.run.figures()
    }

    fn fit(&mut self) {
        self.run.plot.fit();
    }

    fn is_busy(&self) -> bool {
        self.is_running()
    }

    fn start_for_screenshot(&mut self, session: &Session, ctx: &egui::Context) {
        if self.run.wants_start(self.matrix.is_some()) {
            self.start(session, Some(ctx));
        }
    }
}
