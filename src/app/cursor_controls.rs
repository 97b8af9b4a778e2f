//! The time cursor's controls, shared by every view that shows it (playback, time
//! histories, trajectory): play and pause, single steps, the speed, the scrubber, the
//! keys (space, left and right), and moving it on by the frame's time while it plays.

use eframe::egui;

use super::run_identity::RunIdentity;
use super::session::Session;
use super::time_cursor::{SPEEDS, TimeCursor};

/// The length of the edited run (0 before it has finished).
pub fn run_duration_s(session: &Session) -> f64 {
    session
        .run(RunIdentity::Edited)
        .map_or(0.0, |run| run.history.duration_s())
}

/// Moves a playing cursor on by this frame's time, asks for the next frame, and keeps
/// the cursor within the run (which may have changed).
pub fn tick(ui: &egui::Ui, cursor: &mut TimeCursor, duration_s: f64) {
    if cursor.playing {
        let dt = f64::from(ui.input(|i| i.stable_dt));
        cursor.advance(dt, duration_s);
        ui.ctx().request_repaint();
    }
    cursor.clamp(duration_s);
}

/// Space plays or pauses, left and right step (unless a text field has the keys).
pub fn keys(ui: &egui::Ui, cursor: &mut TimeCursor, duration_s: f64) {
    if ui.memory(|m| m.focused().is_some()) {
        return;
    }
    let (space, left, right) = ui.input(|i| {
        (
            i.key_pressed(egui::Key::Space),
            i.key_pressed(egui::Key::ArrowLeft),
            i.key_pressed(egui::Key::ArrowRight),
        )
    });
    if space {
        cursor.toggle(duration_s);
    }
    if left {
        cursor.step(-1.0, duration_s);
    }
    if right {
        cursor.step(1.0, duration_s);
    }
}

/// Play or pause, step back and on, the speed and the scrubber, in one row.
pub fn transport(ui: &mut egui::Ui, cursor: &mut TimeCursor, duration_s: f64) {
    ui.horizontal(|ui| {
        let play = if cursor.playing { "Pause" } else { "Play" };
        if ui.button(play).on_hover_text("space").clicked() {
            cursor.toggle(duration_s);
        }
        if ui
            .button("<")
            .on_hover_text("step back (left arrow)")
            .clicked()
        {
            cursor.step(-1.0, duration_s);
        }
        if ui
            .button(">")
            .on_hover_text("step on (right arrow)")
            .clicked()
        {
            cursor.step(1.0, duration_s);
        }
        // Each label before its own control, the groups apart: egui's label after a
        // combo box reads as the scrubber's.
        ui.separator();
        let speed = ui.label("speed").id;
        egui::ComboBox::from_id_salt("playback speed")
            .selected_text(format!("x{}", cursor.speed))
            .show_ui(ui, |ui| {
                for speed in SPEEDS {
                    ui.selectable_value(&mut cursor.speed, speed, format!("x{speed}"));
                }
            })
            .response
            .labelled_by(speed);
        ui.separator();
        let time = ui.label("t (s)").id;
        ui.add(egui::Slider::new(&mut cursor.time_s, 0.0..=duration_s.max(0.0)).fixed_decimals(1))
            .labelled_by(time);
    });
}
