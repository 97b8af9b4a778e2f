//! The characteristics view: the maneuver's Table 4, Table 5 or crashback values of
//! the edited run beside the file's values, and, where the core says the paper's
//! tables apply ([`paper_reference`]), the paper's printed numbers.

use eframe::egui;

use super::{AppView, ViewContext};
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::characteristics::{Characteristics, Value};
use crate::validate::paper_reference;

#[derive(Default)]
pub struct CharacteristicsView;

/// The characteristics of the run of that identity, once it has finished.
fn columns(session: &Session, identity: RunIdentity) -> Option<Vec<Value>> {
    session
        .run(identity)
        .map(|run| Characteristics::of(run).values())
}

fn cell(value: Option<f64>) -> String {
    value.map_or("-".to_string(), |v| format!("{v:.3}"))
}

impl CharacteristicsView {
    fn table(ui: &mut egui::Ui, session: &Session) {
        let current = columns(session, RunIdentity::Edited);
        let ghost = columns(session, RunIdentity::FileValues);
        let paper = session.editor.maneuver().ok().and_then(|maneuver| {
            paper_reference(
                &session.file.name,
                session.speed_kn,
                session.condition,
                &maneuver,
            )
        });
        let Some(rows) = current.as_ref().or(ghost.as_ref()) else {
            ui.label("no run yet");
            return;
        };
        if rows.is_empty() {
            ui.label(
                "a schedule of orders has no standard characteristics; see the time histories",
            );
            return;
        }
        egui::Grid::new("characteristics")
            .striped(true)
            .num_columns(6)
            .show(ui, |ui| {
                for head in [
                    "characteristic",
                    RunIdentity::Edited.name(),
                    RunIdentity::FileValues.name(),
                    "difference",
                    "paper",
                    "edited − paper",
                ] {
                    ui.strong(head);
                }
                ui.end_row();
                for (i, (name, _)) in rows.iter().enumerate() {
                    let now = current.as_ref().and_then(|c| c.get(i)).and_then(|c| c.1);
                    let before = ghost.as_ref().and_then(|c| c.get(i)).and_then(|c| c.1);
                    let printed = paper.as_ref().and_then(|p| {
                        p.iter()
                            .find(|(column, _)| column == name.key())
                            .map(|(_, v)| *v)
                    });
                    ui.monospace(name.key());
                    ui.monospace(cell(now));
                    ui.monospace(cell(before));
                    ui.monospace(cell(now.zip(before).map(|(a, b)| a - b)));
                    ui.monospace(cell(printed));
                    ui.monospace(cell(now.zip(printed).map(|(a, b)| a - b)));
                    ui.end_row();
                }
            });
        if paper.is_none() {
            ui.add_space(8.0);
            ui.label("The paper's values appear for the tanker at 15 kn in the rows of its Tables 4 and 5 (CPRM, CSRS).");
        }
    }
}

impl AppView for CharacteristicsView {
    fn title(&self) -> &'static str {
        "Characteristics"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        egui::ScrollArea::vertical().show(ui, |ui| Self::table(ui, ctx.session));
    }

    fn has_plot(&self) -> bool {
        false
    }
}
