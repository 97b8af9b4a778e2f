//! The app driven headlessly with egui_kittest on the CPU renderer (lavapipe): live
//! re-simulation against the ghost, reset, export, and a snapshot of the main window.
//! `UPDATE_SNAPSHOTS=1 cargo test --test app` re-blesses the window's golden image.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use quadrant::app::views::View;
use quadrant::app::{ExportFormat, GuiOptions, QuadrantApp};
use quadrant::characteristics::Characteristics;
use quadrant::maneuver::Maneuver;

fn harness(maneuver: &str, view: View) -> Harness<'static, QuadrantApp> {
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

fn tactical_diameter(run: Option<&quadrant::maneuver::ManeuverRun>) -> f64 {
    let run = run.unwrap();
    match Characteristics::of(run) {
        Characteristics::Turning(t) => t.tactical_diameter_m.unwrap(),
        other => panic!("not a turning circle: {other:?}"),
    }
}

fn index_of(app: &QuadrantApp, key: &str) -> usize {
    app.session
        .coefficients
        .iter()
        .position(|c| c.key == key)
        .unwrap()
}

#[test]
fn a_coefficient_change_resimulates_while_the_ghost_stays() {
    let mut harness = harness("turning:-35", View::Trajectory);
    let app = harness.state_mut();
    let before = tactical_diameter(app.session.current.as_deref());
    let ghost = tactical_diameter(app.session.ghost.as_deref());
    assert!(
        (before - ghost).abs() < 1e-9,
        "unedited run equals the ghost"
    );
    let k_lr = index_of(app, "rudder.k_LR");
    let value = app.session.coefficients[k_lr].get(&app.session.edited);
    // Halve the rudder's lift gain in the slipstream (k_LR) through its slider, as a
    // screen reader would set it: the turn widens.
    harness
        .get_by_role_and_label(Role::Slider, "k_LR")
        .set_value_accesskit(0.5 * value);
    harness.run_steps(2);
    let app = harness.state_mut();
    app.session.wait();
    let edited = app.session.coefficients[k_lr].get(&app.session.edited);
    assert!((edited - 0.5 * value).abs() < 1e-9, "k_LR {edited}");
    let after = tactical_diameter(app.session.current.as_deref());
    assert!(
        after > 1.1 * before,
        "tactical diameter {before} -> {after}"
    );
    assert_eq!(tactical_diameter(app.session.ghost.as_deref()), ghost);
    harness.run();
    // Reset restores the file's value and the run.
    harness.get_by_label("Reset all").click();
    // The spinner repaints while the run is under way: step, wait, then settle.
    harness.run_steps(2);
    let app = harness.state_mut();
    app.session.wait();
    assert!(!app.session.is_modified());
    assert!((tactical_diameter(app.session.current.as_deref()) - before).abs() < 1e-9);
}

#[test]
fn exports_write_valid_files() {
    let mut harness = harness("zigzag:20/20", View::Time);
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("time.png");
    let svg = dir.path().join("time.svg");
    let app = harness.state_mut();
    app.export_view(&png, (800, 600), ExportFormat::Png)
        .unwrap();
    app.export_view(&svg, (800, 600), ExportFormat::Svg)
        .unwrap();
    let image = quadrant::plot::png_export::decode_png(&std::fs::read(&png).unwrap()).unwrap();
    assert_eq!((image.width, image.height), (800, 600));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(roxmltree::Document::parse(&text).is_ok());
    assert!(text.contains("file values"), "the ghost is in the legend");
    // A failed write says why and leaves nothing behind.
    let bad = dir.path().join("missing/dir/time.png");
    let message = app
        .export_view(&bad, (800, 600), ExportFormat::Png)
        .unwrap_err()
        .to_string();
    assert!(message.contains("missing/dir"), "{message}");
}

#[test]
fn main_window_snapshot() {
    let mut harness = harness("zigzag:20/20", View::Trajectory);
    harness.run();
    // The status bar's frame time changes from run to run: allow a few hundred pixels.
    let options = egui_kittest::SnapshotOptions::new().max_failed_pixels(1500);
    harness.snapshot_options("app_main_window", &options);
}

#[test]
fn a_sensitivity_sweep_ranks_k_lr_and_its_bar_selects_the_slider() {
    let mut harness = harness("turning:-35", View::Sensitivity);
    harness.get_by_label("Run sweep").click();
    harness.run_steps(2);
    harness.state_mut().wait_for_sweep();
    harness.run_steps(3);
    let sweep = harness.state().sensitivity().sweep.clone().unwrap();
    assert_eq!(sweep.characteristic.key(), "tactical_diameter_m");
    let rank = |key: &str| sweep.rows.iter().position(|r| r.key == key).unwrap();
    assert!(
        rank("rudder.k_LR") < rank("ideal_fluid.X_vv_bis"),
        "k_LR {} X_vv {}",
        rank("rudder.k_LR"),
        rank("ideal_fluid.X_vv_bis")
    );
    assert_eq!(harness.state_mut().current_figures().len(), 1);
    // A click on the top bar selects its coefficient in the panel.
    let top = sweep.rows[0].key.clone();
    let at = harness.state().sensitivity().bar_position(0).unwrap();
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
    assert_eq!(harness.state().selected_coefficient(), Some(top.as_str()));
}

#[test]
fn a_click_in_a_time_plot_moves_the_cursor_and_play_advances_it() {
    let mut harness = harness("zigzag:20/20", View::Playback);
    harness.run_steps(2);
    assert_eq!(harness.state().playback().cursor.time_s, 0.0);
    // Panel 2 is the side force against time: click at t = 200 s on its zero line.
    let at = harness
        .state()
        .playback()
        .to_screen(2, [200.0, 0.0])
        .unwrap();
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
    harness.run_steps(2);
    let t = harness.state().playback().cursor.time_s;
    // One point of the pointer is well under a second at this plot's scale.
    assert!((t - 200.0).abs() < 2.0, "cursor at {t} s");
    // Play at x10: every frame moves the cursor on by 10 simulated seconds per second.
    harness.get_by_label("Play").click();
    harness.run_steps(10);
    let cursor = harness.state().playback().cursor;
    assert!(cursor.playing);
    assert!(cursor.time_s > t + 0.5, "{} after {t}", cursor.time_s);
    // Space pauses; the right arrow steps one second.
    harness.key_press(eframe::egui::Key::Space);
    harness.run_steps(1);
    let paused = harness.state().playback().cursor;
    assert!(!paused.playing);
    harness.key_press(eframe::egui::Key::ArrowRight);
    harness.run_steps(1);
    let stepped = harness.state().playback().cursor.time_s;
    assert!((stepped - paused.time_s - 1.0).abs() < 1e-9, "{stepped}");
    // A coefficient change keeps the cursor where it was.
    let app = harness.state_mut();
    let k_lr = index_of(app, "rudder.k_LR");
    app.session.set_coefficient(k_lr, 2.0);
    app.session.wait();
    harness.run_steps(2);
    assert_eq!(harness.state().playback().cursor.time_s, stepped);
}
