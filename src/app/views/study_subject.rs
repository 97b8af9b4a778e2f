//! What the study views (sensitivity, Monte Carlo) run on each ship they make: the
//! session's maneuver, or the MSC.137 trials, whose characteristics are the criteria's
//! margins ([`crate::study`]).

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
