//! The app's sensitivity explorer: a sweep of every coefficient at -p % and +p %
//! ([`crate::sensitivity`]) for the current maneuver, run on a worker thread with a
//! progress bar and a Cancel button. One sweep gives every characteristic: a tornado
//! chart of the chosen one (its bars select their coefficient), re-ranked without new
//! runs when another characteristic is chosen.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::thread;

use eframe::egui;
use eframe::egui_wgpu::RenderState;

use super::figures::edited_caption;
use super::{AppView, ViewContext};
use crate::app::plot_view::PlotView;
use crate::app::session::Session;
use crate::characteristics::{Characteristic, characteristics_of};
use crate::maneuver::Maneuver;
use crate::plot::figure::Figure;
use crate::plot::figures::tornado::{self, DEFAULT_BARS};
use crate::sensitivity::{
    DEFAULT_PERCENT, SensitivityError, Sweep, SweepRuns, SweepSetup, run_sweep,
};

/// What a sweep reports while it runs, shared with its worker thread.
#[derive(Default)]
struct Progress {
    done: AtomicUsize,
    total: AtomicUsize,
    /// Set by Cancel; the sweep starts no run after it.
    cancel: AtomicBool,
    outcome: Mutex<Option<Result<SweepRuns, SensitivityError>>>,
}

pub struct SensitivityView {
    pub characteristic: Option<Characteristic>,
    pub percent: f64,
    /// Whether the main dimensions are swept too (off: they change the ship, not its
    /// hydrodynamics).
    pub include_dimensions: bool,
    running: Option<Arc<Progress>>,
    /// The runs of the last finished sweep, and its ranking of the chosen
    /// characteristic.
    runs: Option<Arc<SweepRuns>>,
    pub sweep: Option<Arc<Sweep>>,
    /// The ship, condition and maneuver the runs were made for, for titles, and the
    /// coefficients edited then, for the caption.
    context: String,
    caption: String,
    figures: Arc<Vec<Figure>>,
    revision: u64,
    pub problem: Option<String>,
    plot: PlotView,
}

impl Default for SensitivityView {
    fn default() -> Self {
        Self {
            characteristic: None,
            percent: DEFAULT_PERCENT,
            include_dimensions: false,
            running: None,
            runs: None,
            sweep: None,
            context: String::new(),
            caption: String::new(),
            figures: Arc::new(Vec::new()),
            revision: 0,
            problem: None,
            plot: PlotView::default(),
        }
    }
}

/// The characteristic a maneuver's sweep starts with: the one its sensitivity is
/// usually quoted for.
fn default_characteristic(maneuver: &Maneuver) -> Option<Characteristic> {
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

impl SensitivityView {
    /// Where on screen the bar of the row ranked `rank` (0 the largest effect) was
    /// drawn: the middle of its -p % bar, or of its +p % bar where that one is missing.
    pub fn bar_position(&self, rank: usize) -> Option<egui::Pos2> {
        let point = tornado::bar_point(self.sweep.as_ref()?, DEFAULT_BARS, rank)?;
        self.plot.to_screen(0, point)
    }

    pub fn is_running(&self) -> bool {
        self.running.is_some()
    }

    /// Starts a sweep of the session's edited ship, condition, approach speed and
    /// maneuver; `ctx`, if given, is woken as it progresses.
    pub fn start(&mut self, session: &Session, ctx: Option<&egui::Context>) {
        let maneuver = match session.editor.maneuver() {
            Ok(maneuver) => maneuver,
            Err(e) => {
                self.problem = Some(e.to_string());
                return;
            }
        };
        let Some(characteristic) = self
            .characteristic
            .filter(|c| characteristics_of(&maneuver).contains(c))
            .or_else(|| default_characteristic(&maneuver))
        else {
            self.problem = Some("a schedule of orders has no characteristics to sweep".to_owned());
            return;
        };
        self.characteristic = Some(characteristic);
        let mut file = session.edited.clone();
        file.approach_speed_kn = session.speed_kn;
        let setup = SweepSetup {
            percent: self.percent,
            include_dimensions: self.include_dimensions,
            ..SweepSetup::new(session.condition, maneuver)
        };
        let progress = Arc::new(Progress::default());
        let shared = Arc::clone(&progress);
        let wake = ctx.cloned();
        thread::spawn(move || {
            let report = |done: usize, total: usize| {
                shared.total.store(total, Ordering::Relaxed);
                shared.done.store(done, Ordering::Relaxed);
                if let Some(ctx) = &wake {
                    ctx.request_repaint();
                }
            };
            let outcome = run_sweep(&file, &setup, &report, &shared.cancel);
            if let Ok(mut slot) = shared.outcome.lock() {
                *slot = Some(outcome);
            }
            if let Some(ctx) = &wake {
                ctx.request_repaint();
            }
        });
        self.problem = None;
        self.running = Some(progress);
    }

    /// Takes a finished sweep's result; true when one arrived. The chart's title names
    /// the session's ship, condition and maneuver.
    pub fn poll(&mut self, session: &Session) -> bool {
        let Some(progress) = &self.running else {
            return false;
        };
        // A poisoned slot means the sweep's thread panicked.
        let outcome = match progress.outcome.lock().ok().map(|mut slot| slot.take()) {
            Some(Some(outcome)) => Some(outcome),
            Some(None) => return false,
            None => None,
        };
        self.running = None;
        match outcome {
            None => self.problem = Some("the sweep's worker failed".to_owned()),
            Some(Err(e)) => self.problem = Some(e.to_string()),
            Some(Ok(runs)) => {
                self.context = sweep_context(session);
                self.caption = edited_caption(session);
                self.runs = Some(Arc::new(runs));
                self.rank();
            }
        }
        true
    }

    /// Ranks the last sweep's runs by the chosen characteristic and redraws the chart.
    fn rank(&mut self) {
        let (Some(runs), Some(characteristic)) = (&self.runs, self.characteristic) else {
            return;
        };
        match runs.ranking(characteristic) {
            Ok(sweep) => {
                let mut figure = tornado::figure(&sweep, &self.context, DEFAULT_BARS);
                figure.caption = self.caption.clone();
                self.figures = Arc::new(vec![figure]);
                self.sweep = Some(Arc::new(sweep));
                self.problem = None;
            }
            Err(e) => {
                self.figures = Arc::new(Vec::new());
                self.sweep = None;
                self.problem = Some(e.to_string());
            }
        }
        self.revision += 1;
    }

    /// Chooses the characteristic to rank by; a finished sweep is re-ranked at once,
    /// without new runs.
    pub fn choose(&mut self, characteristic: Characteristic) {
        self.characteristic = Some(characteristic);
        self.rank();
    }

    /// Asks the running sweep to stop; it finishes the runs in flight and reports
    /// "cancelled".
    pub fn cancel(&self) {
        if let Some(progress) = &self.running {
            progress.cancel.store(true, Ordering::Relaxed);
        }
    }

    /// Blocks until a running sweep has finished (for tests and screenshots).
    pub fn wait(&mut self, session: &Session) {
        while self.running.is_some() && !self.poll(session) {
            thread::sleep(std::time::Duration::from_millis(5));
        }
    }

    /// The controls, the progress and the chart. Returns the key of the coefficient
    /// whose bar was clicked.
    fn show(
        &mut self,
        ui: &mut egui::Ui,
        session: &Session,
        render_state: Option<&RenderState>,
    ) -> Option<String> {
        let maneuver = session.editor.maneuver().ok();
        ui.horizontal(|ui| {
            let label = ui.label("Characteristic");
            let names = maneuver
                .as_ref()
                .map(characteristics_of)
                .unwrap_or_default();
            let selected = self
                .characteristic
                .filter(|c| names.contains(c))
                .or_else(|| maneuver.as_ref().and_then(default_characteristic));
            let title = |c: Characteristic| c.label();
            let before = self.characteristic;
            egui::ComboBox::from_id_salt("sensitivity characteristic")
                .selected_text(selected.map_or_else(String::new, title))
                .show_ui(ui, |ui| {
                    for name in names {
                        ui.selectable_value(&mut self.characteristic, Some(name), title(name));
                    }
                })
                .response
                .labelled_by(label.id);
            if self.characteristic.is_none() {
                self.characteristic = selected;
            }
            if self.characteristic != before && before.is_some() {
                self.rank();
            }
            ui.label("±");
            ui.add(
                egui::DragValue::new(&mut self.percent)
                    .range(0.5..=50.0)
                    .speed(0.5)
                    .suffix(" %"),
            );
            ui.checkbox(&mut self.include_dimensions, "main dimensions")
                .on_hover_text("also sweep L_pp, B, C_B, the drafts, LCB and k_zz");
            let run = ui
                .add_enabled(!self.is_running(), egui::Button::new("Run sweep"))
                .on_hover_text("re-simulate with each coefficient at -p % and +p %");
            if run.clicked() {
                self.start(session, Some(ui.ctx()));
            }
            if self.is_running() && ui.button("Cancel").clicked() {
                self.cancel();
            }
            if let Some(progress) = &self.running {
                let total = progress.total.load(Ordering::Relaxed).max(1);
                let done = progress.done.load(Ordering::Relaxed);
                ui.add(
                    egui::ProgressBar::new(done as f32 / total as f32)
                        .desired_width(220.0)
                        .text(format!("{done} of {total} runs")),
                );
            }
        });
        if let Some(problem) = &self.problem {
            ui.colored_label(egui::Color32::DARK_RED, problem);
        }
        let Some(sweep) = self.sweep.clone() else {
            ui.add_space(12.0);
            ui.label(
                "Run a sweep to see which coefficients move the chosen characteristic most: \
                 each is set to -p % and +p % of its value in turn and the maneuver re-simulated. \
                 Click a bar to select its slider.",
            );
            return None;
        };
        let clicked = self
            .plot
            .show(ui, render_state, &self.figures, self.revision);
        clicked
            .and_then(|point| tornado::row_at(&sweep, DEFAULT_BARS, point))
            .map(|row| row.key.clone())
    }
}

/// Names the ship, condition and maneuver of a sweep, for its chart's title.
fn sweep_context(session: &Session) -> String {
    format!(
        "{}, {}, {}",
        session.file.name,
        session.condition.name(),
        session.editor.label()
    )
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
        Arc::clone(&self.figures)
    }

    fn fit(&mut self) {
        self.plot.fit();
    }
}
