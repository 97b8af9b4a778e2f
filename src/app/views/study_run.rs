//! What a study view (sensitivity, Monte Carlo) keeps of its study's run: the
//! background worker with its run row (Run, Cancel, progress), the problem to show,
//! the chart's context and caption, and the figures with their plot.

use std::fmt::Display;
use std::sync::Arc;
use std::time::Duration;

use eframe::egui;
use eframe::egui_wgpu::RenderState;

use super::figures::edited_caption;
use super::study_controls::{cancel_and_progress, run_button, study_context};
use crate::app::background::{Background, Job, WorkerFailed, repaint};
use crate::app::plot_view::PlotView;
use crate::app::session::Session;
use crate::plot::figure::Figure;

/// The longest a test or screenshot waits for a study.
const WAIT: Duration = Duration::from_secs(600);

/// What the worker hands back: each finished job of the one key, with its result.
type Finished<T, E> = Vec<((), Result<Result<T, E>, WorkerFailed>)>;

/// What a poll of the worker found.
pub enum Arrived<T> {
    Nothing,
    /// The study failed; [`StudyRun::problem`] says why.
    Failed,
    Study(T),
}

pub struct StudyRun<T, E> {
    worker: Background<(), Result<T, E>>,
    /// The ship, condition and subject of the study last started, for titles.
    pub context: String,
    /// The coefficients edited when it started, for the figures' caption.
    pub caption: String,
    figures: Arc<Vec<Figure>>,
    revision: u64,
    pub problem: Option<String>,
    pub plot: PlotView,
}

impl<T, E> Default for StudyRun<T, E> {
    fn default() -> Self {
        Self {
            worker: Background::default(),
            context: String::new(),
            caption: String::new(),
            figures: Arc::new(Vec::new()),
            revision: 0,
            problem: None,
            plot: PlotView::default(),
        }
    }
}

impl<T, E> StudyRun<T, E>
where
    T: Send + 'static,
    E: Display + Send + 'static,
{
    pub fn is_running(&self) -> bool {
        self.worker.is_running(())
    }

    /// Starts `work` on the worker (an earlier study is cancelled); `ctx`, if given, is
    /// woken as it progresses. The context and caption name the session's ship and
    /// edits as they are now.
    pub fn start(
        &mut self,
        session: &Session,
        trials: bool,
        ctx: Option<&egui::Context>,
        work: impl FnOnce(&Job) -> Result<T, E> + Send + 'static,
    ) {
        if let Some(ctx) = ctx {
            self.worker.set_wake(repaint(ctx));
        }
        self.worker.request((), work);
        self.context = study_context(session, trials);
        self.caption = edited_caption(session);
        self.problem = None;
    }

    /// Asks the running study to stop; no run starts after it, and it reports
    /// "cancelled".
    pub fn cancel(&self) {
        self.worker.cancel(());
    }

    /// A finished study, if one arrived; a failure goes to the problem.
    pub fn poll(&mut self) -> Arrived<T> {
        let done = self.worker.poll();
        self.accept(done)
    }

    /// Blocks until a running study has finished (tests and screenshots).
    pub fn wait(&mut self) -> Arrived<T> {
        let done = self.worker.wait(WAIT);
        self.accept(done)
    }

    fn accept(&mut self, done: Finished<T, E>) -> Arrived<T> {
        let Some(((), outcome)) = done.into_iter().last() else {
            return Arrived::Nothing;
        };
        match outcome {
            Err(e) => self.problem = Some(e.to_string()),
            Ok(Err(e)) => self.problem = Some(e.to_string()),
            Ok(Ok(study)) => return Arrived::Study(study),
        }
        Arrived::Failed
    }

    /// The run row's button (`label` and its `hover`), enabled while no study runs;
    /// true when clicked. Call [`Self::cancel_and_progress`] after starting the study,
    /// so that its Cancel shows in the same frame.
    pub fn run_button(&self, ui: &mut egui::Ui, button: (&str, &str)) -> bool {
        run_button(ui, button, self.is_running())
    }

    /// While a study runs: its Cancel button (which cancels it) and its progress.
    pub fn cancel_and_progress(&self, ui: &mut egui::Ui) {
        if cancel_and_progress(ui, self.is_running(), self.worker.progress(())) {
            self.cancel();
        }
    }

    /// Shows `figures` from now on.
    pub fn set_figures(&mut self, figures: Vec<Figure>) {
        self.figures = Arc::new(figures);
        self.revision += 1;
    }

    pub fn figures(&self) -> Arc<Vec<Figure>> {
        Arc::clone(&self.figures)
    }

    pub fn has_figures(&self) -> bool {
        !self.figures.is_empty()
    }

    /// Draws the figures in the space `ui` offers; the data point clicked, if any.
    pub fn show_plot(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&RenderState>,
    ) -> Option<[f64; 2]> {
        self.plot
            .show(ui, render_state, &self.figures, self.revision)
    }

    /// Whether a screenshot should start a study: none shown, none running, no
    /// problem.
    pub fn wants_start(&self, shown: bool) -> bool {
        !shown && !self.is_running() && self.problem.is_none()
    }
}
