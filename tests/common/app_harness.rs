//! The app in an egui_kittest harness on the CPU renderer, for the app's tests.
#![allow(dead_code)]

use egui_kittest::Harness;
use quadrant::app::views::View;
use quadrant::app::{GuiOptions, QuadrantApp};
use quadrant::maneuver::Maneuver;

/// The app with `maneuver` in `view`, its first runs finished.
pub fn harness(maneuver: &str, view: View) -> Harness<'static, QuadrantApp> {
    let options = GuiOptions {
        maneuver: Some(Maneuver::parse(maneuver).unwrap()),
        view: Some(view),
        ..GuiOptions::default()
    };
    let app = QuadrantApp::from_options(&options).unwrap();
    let mut harness = Harness::builder()
        .with_size(eframe::egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| {
            app.with_window_samples(1)
                .with_painted_backdrop()
                .attach(cc)
        });
    harness.state_mut().session.wait();
    harness.run();
    harness
}

/// A click at `at` as a mouse makes it: hover, press, release.
pub fn click_at(harness: &mut Harness<'static, QuadrantApp>, at: eframe::egui::Pos2) {
    harness.hover_at(at);
    harness.run_steps(1);
    harness.drag_at(at);
    harness.run_steps(1);
    harness.event(eframe::egui::Event::PointerButton {
        pos: at,
        button: eframe::egui::PointerButton::Primary,
        pressed: false,
        modifiers: eframe::egui::Modifiers::NONE,
    });
    harness.run_steps(3);
}
