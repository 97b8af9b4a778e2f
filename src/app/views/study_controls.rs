//! What the study views (sensitivity, Monte Carlo) share: the subject they run on each
//! ship they make (the session's maneuver, or the MSC.137 trials, whose characteristics
//! are the criteria's margins, [`crate::study`]), and the row that runs, cancels and
//! shows the progress of a study.

use eframe::egui;

use crate::app::session::Session;
use crate::study::StudySubject;

/// The subject the switch chooses: the trials, or the session's maneuver (an error
/// where its controls do not make one).
pub fn session_subject(session: &Session, trials: bool) -> Result<StudySubject, String> {
    if trials {
        return Ok(StudySubject::Trials);
    }
    session
        .editor
        .maneuver()
        .map(StudySubject::from)
        .map_err(|e| e.to_string())
}

/// Names the ship, condition and subject of a study, for its chart's title.
pub fn study_context(session: &Session, trials: bool) -> String {
    let subject = if trials {
        format!("MSC.137 trials at {} kn", session.speed_kn)
    } else {
        session.editor.label()
    };
    format!(
        "{}, {}, {subject}",
        session.file.name,
        session.condition.name()
    )
}

/// The switch between the maneuver and the trials.
pub fn subject_switch(ui: &mut egui::Ui, trials: &mut bool) {
    ui.checkbox(trials, "MSC.137 trials").on_hover_text(
        "study the criteria's margins (limit - value, positive passes) of the standard trials at the approach speed instead of the maneuver's characteristics",
    );
}

/// The run row's button, enabled while no study runs; true when clicked.
pub fn run_button(ui: &mut egui::Ui, (label, hover): (&str, &str), running: bool) -> bool {
    ui.add_enabled(!running, egui::Button::new(label))
        .on_hover_text(hover)
        .clicked()
}

/// While a study runs: its Cancel button (true when clicked) and the progress of
/// `done` of `total` runs.
pub fn cancel_and_progress(
    ui: &mut egui::Ui,
    running: bool,
    progress: Option<(usize, usize)>,
) -> bool {
    let cancel = running && ui.button("Cancel").clicked();
    if let Some((done, total)) = progress {
        ui.add(
            egui::ProgressBar::new(done as f32 / total.max(1) as f32)
                .desired_width(210.0)
                .text(format!("{done} of {total} runs")),
        );
    }
    cancel
}
