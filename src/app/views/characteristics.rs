//! The characteristics view: the maneuver's Table 4, Table 5 or crashback values of
//! the edited run beside the file's values, and, where the core says the paper's
//! tables apply ([`paper_reference`]), the paper's printed numbers. Each row is named
//! by the paper's symbol with its unit, differences are also given in %, the deviation
//! from the paper is coloured by its size, and "Copy as CSV" puts the table on the
//! clipboard.

use eframe::egui;

use super::{AppView, ViewContext};
use crate::app::run_identity::RunIdentity;
use crate::app::session::Session;
use crate::characteristics::{Characteristic, Characteristics, Value};
use crate::validate::paper_reference;

#[derive(Default)]
pub struct CharacteristicsView;

/// One row of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub characteristic: Characteristic,
    pub edited: Option<f64>,
    pub file_values: Option<f64>,
    pub paper: Option<f64>,
}

/// `value` against `base` in % of |base|; none where the base is 0.
fn percent(value: Option<f64>, base: Option<f64>) -> Option<f64> {
    let (value, base) = (value?, base?);
    (base != 0.0).then(|| 100.0 * (value - base) / base.abs())
}

impl Row {
    pub fn difference(&self) -> Option<f64> {
        Some(self.edited? - self.file_values?)
    }

    pub fn difference_percent(&self) -> Option<f64> {
        percent(self.edited, self.file_values)
    }

    pub fn from_paper(&self) -> Option<f64> {
        Some(self.edited? - self.paper?)
    }

    pub fn from_paper_percent(&self) -> Option<f64> {
        percent(self.edited, self.paper)
    }
}

/// How far a value lies from the paper's: the colours of the last column. The bounds
/// are the validation's targets (docs/validation.md): a median error within 1 %, and no cell
/// beyond 3 % in Table 5 (4 % in Table 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Deviation {
    /// Within 1 %.
    Close,
    /// Above 1 %, within 3 %.
    Moderate,
    /// Above 3 %.
    Large,
}

impl Deviation {
    pub const CLOSE_PERCENT: f64 = 1.0;
    pub const MODERATE_PERCENT: f64 = 3.0;

    pub fn of(percent: f64) -> Self {
        match percent.abs() {
            p if p <= Self::CLOSE_PERCENT => Deviation::Close,
            p if p <= Self::MODERATE_PERCENT => Deviation::Moderate,
            _ => Deviation::Large,
        }
    }

    fn color(self) -> egui::Color32 {
        match self {
            Deviation::Close => egui::Color32::from_rgb(20, 130, 40),
            Deviation::Moderate => egui::Color32::from_rgb(190, 110, 0),
            Deviation::Large => egui::Color32::from_rgb(200, 30, 30),
        }
    }
}

/// The characteristics of the run of that identity, once it has finished.
fn columns(session: &Session, identity: RunIdentity) -> Option<Vec<Value>> {
    session
        .run(identity)
        .map(|run| Characteristics::of(run).values())
}

/// The table's rows: none before a run has finished.
pub fn rows(session: &Session) -> Option<Vec<Row>> {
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
    let names = current.as_ref().or(ghost.as_ref())?;
    let value_of = |values: &Option<Vec<Value>>, c: Characteristic| {
        values
            .as_ref()
            .and_then(|v| v.iter().find(|(k, _)| *k == c))
            .and_then(|(_, value)| *value)
    };
    Some(
        names
            .iter()
            .map(|&(characteristic, _)| Row {
                characteristic,
                edited: value_of(&current, characteristic),
                file_values: value_of(&ghost, characteristic),
                paper: paper.as_ref().and_then(|p| {
                    p.iter()
                        .find(|(key, _)| key == characteristic.key())
                        .map(|(_, v)| *v)
                }),
            })
            .collect(),
    )
}

/// The rows as CSV: the characteristic's key and label, then every column; an empty
/// cell where a value is missing.
pub fn csv_text(rows: &[Row]) -> Result<String, csv::Error> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "key",
        "characteristic",
        "edited",
        "file_values",
        "difference",
        "difference_percent",
        "paper",
        "edited_minus_paper",
        "edited_minus_paper_percent",
    ])?;
    let number = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    for row in rows {
        writer.write_record([
            row.characteristic.key().to_string(),
            row.characteristic.short_label(),
            number(row.edited),
            number(row.file_values),
            number(row.difference()),
            number(row.difference_percent()),
            number(row.paper),
            number(row.from_paper()),
            number(row.from_paper_percent()),
        ])?;
    }
    let bytes = writer.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

fn cell(value: Option<f64>) -> String {
    value.map_or("-".to_string(), |v| format!("{v:.3}"))
}

fn percent_cell(value: Option<f64>) -> String {
    value.map_or("-".to_string(), |v| format!("{v:+.2} %"))
}

/// The width of a number's cell, in points: room for "-1234.567" and "+100.00 %".
const NUMBER_WIDTH: f32 = 84.0;

/// A number, right-aligned in a cell of [`NUMBER_WIDTH`].
fn number(ui: &mut egui::Ui, text: String, color: Option<egui::Color32>) {
    let size = egui::vec2(NUMBER_WIDTH, ui.spacing().interact_size.y);
    let layout = egui::Layout::right_to_left(egui::Align::Center);
    ui.allocate_ui_with_layout(size, layout, |ui| {
        let mut text = egui::RichText::new(text).monospace();
        if let Some(color) = color {
            text = text.color(color).strong();
        }
        ui.label(text);
    });
}

impl CharacteristicsView {
    fn table(ui: &mut egui::Ui, session: &Session) {
        let Some(rows) = rows(session) else {
            ui.label("no run yet");
            return;
        };
        if rows.is_empty() {
            ui.label(
                "a schedule of orders has no standard characteristics; see the time histories",
            );
            return;
        }
        let has_paper = rows.iter().any(|r| r.paper.is_some());
        if ui
            .button("Copy as CSV")
            .on_hover_text("The table as CSV, with the keys of `quadrant run --json`")
            .clicked()
        {
            match csv_text(&rows) {
                Ok(text) => ui.ctx().copy_text(text),
                Err(e) => {
                    ui.colored_label(egui::Color32::DARK_RED, format!("cannot copy: {e}"));
                }
            }
        }
        ui.add_space(6.0);
        egui::Grid::new("characteristics")
            .striped(true)
            .num_columns(8)
            .spacing([18.0, 4.0])
            .show(ui, |ui| {
                for head in [
                    "characteristic",
                    RunIdentity::Edited.name(),
                    RunIdentity::FileValues.name(),
                    "difference",
                    "difference %",
                    "paper",
                    "edited − paper",
                    "edited − paper %",
                ] {
                    ui.strong(head);
                }
                ui.end_row();
                for row in &rows {
                    ui.label(row.characteristic.short_label())
                        .on_hover_text(row.characteristic.title());
                    number(ui, cell(row.edited), None);
                    number(ui, cell(row.file_values), None);
                    number(ui, cell(row.difference()), None);
                    number(ui, percent_cell(row.difference_percent()), None);
                    number(ui, cell(row.paper), None);
                    number(ui, cell(row.from_paper()), None);
                    let deviation = row.from_paper_percent();
                    let color = deviation.map(|p| Deviation::of(p).color());
                    number(ui, percent_cell(deviation), color);
                    ui.end_row();
                }
            });
        ui.add_space(8.0);
        if has_paper {
            ui.horizontal(|ui| {
                ui.label("Deviation from the paper:");
                for (text, deviation) in [
                    ("within 1 %", Deviation::Close),
                    ("1 % to 3 %", Deviation::Moderate),
                    ("above 3 %", Deviation::Large),
                ] {
                    ui.colored_label(deviation.color(), text);
                }
            });
        } else {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviations_are_graded_at_1_and_3_percent() {
        assert_eq!(Deviation::of(0.0), Deviation::Close);
        assert_eq!(Deviation::of(-1.0), Deviation::Close);
        assert_eq!(Deviation::of(1.01), Deviation::Moderate);
        assert_eq!(Deviation::of(-3.0), Deviation::Moderate);
        assert_eq!(Deviation::of(3.2), Deviation::Large);
        assert_eq!(percent(Some(10.5), Some(10.0)), Some(5.0));
        assert_eq!(percent(Some(-10.5), Some(-10.0)), Some(-5.0));
        assert_eq!(percent(Some(1.0), Some(0.0)), None);
    }
}
