//! The ship: the bundled ships and `ships/*.toml` to pick from, and any ship file
//! opened or saved through the file dialog.

use std::path::PathBuf;

use eframe::egui;

use crate::app::export;
use crate::app::session::{BUNDLED_SHIPS, Session};

#[derive(Default)]
pub struct ShipPanel;

/// A ship picked from the list or the dialog.
enum Choice {
    Bundled(&'static str),
    File(PathBuf),
}

impl ShipPanel {
    /// Returns the outcome of a file operation, or why a ship could not be loaded.
    pub fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) -> Option<String> {
        let mut message = None;
        let label = ui.strong("Ship");
        let mut chosen = None;
        egui::ComboBox::from_id_salt("ship")
            .width(230.0)
            .selected_text(session.edited.name.clone())
            .show_ui(ui, |ui| {
                for (name, _) in BUNDLED_SHIPS {
                    if ui
                        .selectable_label(session.ship_origin == name, name)
                        .clicked()
                    {
                        chosen = Some(Choice::Bundled(name));
                    }
                }
                for path in Session::bundled_ship_paths() {
                    let text = path.display().to_string();
                    if ui
                        .selectable_label(session.ship_origin == text, &text)
                        .clicked()
                    {
                        chosen = Some(Choice::File(path));
                    }
                }
            })
            .response
            .labelled_by(label.id);
        if session.file.estimated {
            ui.colored_label(
                egui::Color32::from_rgb(190, 100, 0),
                "estimated coefficients",
            );
        }
        ui.horizontal(|ui| {
            if ui.button("Open…").clicked()
                && let Some(path) = rfd::FileDialog::new()
                    .add_filter("Ship file", &["toml"])
                    .pick_file()
            {
                chosen = Some(Choice::File(path));
            }
            if ui.button("Save as…").clicked()
                && let Some(path) = rfd::FileDialog::new()
                    .add_filter("Ship file", &["toml"])
                    .set_file_name("ship.toml")
                    .save_file()
            {
                message = Some(match export::ship_toml(&session.edited, &path) {
                    Ok(()) => format!("saved {}", path.display()),
                    Err(e) => e.to_string(),
                });
            }
        });
        let loaded = match chosen {
            Some(Choice::File(path)) => session.open_ship(&path),
            Some(Choice::Bundled(name)) => {
                Session::bundled_ship(name).map(|file| session.replace_ship(file, name.into()))
            }
            None => Ok(()),
        };
        if let Err(e) = loaded {
            message = Some(e.to_string());
        }
        message
    }
}
