//! The run: the condition, the approach speed and the maneuver editor. A change
//! re-simulates both runs.

use std::ops::RangeInclusive;

use eframe::egui;

use crate::app::session::{ManeuverEditor, ManeuverKind, Session};
use crate::condition::Condition;
use crate::maneuver::{MAX_RUN_DURATION_S, OrderSchedule};

#[derive(Default)]
pub struct RunPanel;

fn angle(ui: &mut egui::Ui, value: &mut f64, range: RangeInclusive<f64>) {
    ui.add(
        egui::DragValue::new(value)
            .range(range)
            .speed(0.5)
            .suffix(" deg"),
    );
}

impl RunPanel {
    /// Returns why an orders file could not be loaded, if it could not.
    pub fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) -> Option<String> {
        let before = (
            session.condition,
            session.speed_kn,
            session.duration_s,
            session.editor.clone(),
        );
        let mut message = None;
        egui::Grid::new("run").num_columns(2).show(ui, |ui| {
            let condition_label = ui.label("Condition");
            egui::ComboBox::from_id_salt("condition")
                .selected_text(session.condition.name())
                .show_ui(ui, |ui| {
                    for c in Condition::ALL {
                        ui.selectable_value(&mut session.condition, c, c.name())
                            .on_hover_text(c.description());
                    }
                })
                .response
                .labelled_by(condition_label.id);
            ui.end_row();
            ui.label("Approach speed");
            ui.add(
                egui::DragValue::new(&mut session.speed_kn)
                    .range(0.0..=30.0)
                    .speed(0.1)
                    .suffix(" kn"),
            );
            ui.end_row();
            message = maneuver_rows(ui, &mut session.editor);
            duration_row(ui, &mut session.duration_s);
        });
        let after = (
            session.condition,
            session.speed_kn,
            session.duration_s,
            session.editor.clone(),
        );
        if after != before {
            session.resimulate_all();
        }
        message
    }
}

/// A fixed duration, or none (the maneuver ends where its characteristics are
/// complete). The field stops at the longest run the history holds.
fn duration_row(ui: &mut egui::Ui, duration_s: &mut Option<f64>) {
    ui.label("Duration");
    ui.horizontal(|ui| {
        let mut fixed = duration_s.is_some();
        if ui
            .checkbox(&mut fixed, "fixed")
            .on_hover_text(
                "Without a fixed duration the run ends where its characteristics are complete",
            )
            .changed()
        {
            *duration_s = fixed.then_some(600.0);
        }
        if let Some(value) = duration_s {
            ui.add(
                egui::DragValue::new(value)
                    .range(1.0..=MAX_RUN_DURATION_S)
                    .speed(10.0)
                    .suffix(" s"),
            )
            .on_hover_text(format!(
                "Up to {MAX_RUN_DURATION_S} s, the longest run Quadrant records"
            ));
        }
    });
    ui.end_row();
}

/// The maneuver's kind and its settings, as rows of the grid.
fn maneuver_rows(ui: &mut egui::Ui, editor: &mut ManeuverEditor) -> Option<String> {
    let maneuver_label = ui.label("Maneuver");
    egui::ComboBox::from_id_salt("maneuver")
        .selected_text(editor.kind.title())
        .show_ui(ui, |ui| {
            for kind in ManeuverKind::ALL {
                ui.selectable_value(&mut editor.kind, kind, kind.title());
            }
        })
        .response
        .labelled_by(maneuver_label.id);
    ui.end_row();
    let mut message = None;
    match editor.kind {
        ManeuverKind::Zigzag => {
            ui.label("Rudder delta_m");
            angle(ui, &mut editor.zigzag_rudder_deg, 1.0..=40.0);
            ui.end_row();
            ui.label("Heading psi_s");
            angle(ui, &mut editor.zigzag_heading_deg, 1.0..=90.0);
            ui.end_row();
            ui.label("First rudder");
            ui.checkbox(&mut editor.zigzag_port_first, "to port");
            ui.end_row();
        }
        ManeuverKind::Turning => {
            ui.label("Rudder (+ port)");
            angle(ui, &mut editor.turning_rudder_deg, -40.0..=40.0);
            ui.end_row();
        }
        ManeuverKind::Crashback => {
            ui.label("Rudder (+ port)");
            angle(ui, &mut editor.crashback_rudder_deg, -40.0..=40.0);
            ui.end_row();
        }
        ManeuverKind::Orders => {
            ui.label("Orders file");
            if ui.button("Open…").clicked()
                && let Some(path) = rfd::FileDialog::new()
                    .add_filter("Orders", &["toml"])
                    .pick_file()
            {
                match OrderSchedule::load(&path) {
                    Ok(schedule) => editor.orders = Some(schedule),
                    Err(e) => message = Some(e.to_string()),
                }
            }
            ui.end_row();
        }
        ManeuverKind::Trial => {
            ui.label("Given as");
            ui.label(editor.label());
            ui.end_row();
        }
    }
    message
}
