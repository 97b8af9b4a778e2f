//! The app driven headlessly with egui_kittest on the CPU renderer (lavapipe): live
//! re-simulation against the ghost, reset, export, and a snapshot of the main window.
//! `UPDATE_SNAPSHOTS=1 cargo test --test app` re-blesses the window's golden image.
//! The Live view's tests are in `live.rs`, the study views' in `studies.rs`: one test
//! crate, so that the app is linked once.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

use eframe::egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use quadrant::app::views::View;
use quadrant::app::{ExportFormat, QuadrantApp};
use quadrant::characteristics::{Characteristic, Characteristics};

#[path = "../common/app_harness.rs"]
mod app_harness;
mod labels;
mod live;
mod studies;
use app_harness::{click_at, harness};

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
    // A click on the top bar of the tornado selects its coefficient in the panel.
    harness.get_by_label("Tornado").click();
    harness.run_steps(3);
    let top = sweep.rows[0].key.clone();
    let at = harness.state().sensitivity().bar_position(0).unwrap();
    click_at(&mut harness, at);
    assert_eq!(harness.state().selected_coefficient(), Some(top.as_str()));
}

#[test]
fn the_trials_view_judges_the_edited_ship_beside_the_file_values() {
    use quadrant::app::run_identity::RunIdentity;
    use quadrant::trials::Criterion;
    let mut harness = harness("zigzag:20/20", View::Trials);
    harness.run_steps(2);
    harness.state_mut().wait_for_trials();
    harness.run_steps(2);
    let td = |app: &QuadrantApp, identity| {
        let report = app.trials().report(identity).unwrap();
        let verdict = report.verdict(Criterion::TacticalDiameter).unwrap();
        (
            verdict.value.unwrap(),
            report.spiral.loop_width_rad.to_degrees(),
        )
    };
    let (file_td, file_loop) = td(harness.state(), RunIdentity::FileValues);
    assert!((file_td - 4.1059).abs() < 2e-3, "{file_td}");
    assert_eq!(file_loop, 0.0);
    assert_eq!(
        td(harness.state(), RunIdentity::Edited),
        (file_td, file_loop)
    );
    // The hull-lifting moment's sway term e to 0 through its slider: the edited tanker
    // turns tighter and becomes course-unstable; the file values' verdicts stay.
    harness
        .get_by_role_and_label(Role::Slider, "e")
        .set_value_accesskit(0.0);
    harness.run_steps(2);
    harness.state_mut().wait_for_trials();
    harness.run_steps(2);
    let (edited_td, edited_loop) = td(harness.state(), RunIdentity::Edited);
    assert!((edited_td - 3.13).abs() < 0.01, "{edited_td}");
    assert!((edited_loop - 1.80).abs() < 0.02, "{edited_loop}");
    assert_eq!(
        td(harness.state(), RunIdentity::FileValues),
        (file_td, file_loop)
    );
    // The table shows both columns' verdicts.
    assert!(harness.query_all_by_label("pass").count() >= 14);
    assert_eq!(harness.state_mut().current_figures().len(), 1);
}

#[test]
fn a_duration_beyond_the_history_is_refused_in_the_app() {
    let mut harness = harness("turning:-35", View::Trajectory);
    let app = harness.state_mut();
    app.session.duration_s = Some(1e9);
    app.session.resimulate_all();
    app.session.wait();
    let problem = app.session.problem.clone().unwrap_or_default();
    assert!(
        problem.contains("exceeds the longest run Quadrant records, 100000 s"),
        "{problem}"
    );
    assert!(app.session.current.is_none());
    // Within the limit the run ends at the duration given.
    app.session.duration_s = Some(300.0);
    app.session.resimulate_all();
    app.session.wait();
    assert_eq!(app.session.problem, None);
    let end = app.session.current.as_ref().unwrap().history.duration_s();
    assert!((end - 300.0).abs() < 1e-9, "{end}");
}

#[test]
fn the_export_menu_samples_the_csv_at_a_fixed_interval() {
    let mut harness = harness("zigzag:10/10", View::Time);
    let dir = tempfile::tempdir().unwrap();
    let steps = dir.path().join("steps.csv");
    let sampled = dir.path().join("sampled.csv");
    harness.state().export_history_csv(&steps).unwrap();
    // Switch the field on in the Export menu: rows 1 s apart, plus the events.
    harness.get_by_label("Export").click();
    harness.run();
    harness.get_by_label("CSV rows every").click();
    harness.run();
    harness.state().export_history_csv(&sampled).unwrap();
    let times = |path: &std::path::Path| -> Vec<f64> {
        csv::Reader::from_path(path)
            .unwrap()
            .records()
            .map(|r| r.unwrap()[0].parse().unwrap())
            .collect()
    };
    let (steps, sampled) = (times(&steps), times(&sampled));
    let end_s = *steps.last().unwrap();
    assert_eq!(sampled.last(), Some(&end_s));
    let whole: Vec<f64> = sampled
        .iter()
        .copied()
        .filter(|t| t.fract() == 0.0)
        .collect();
    assert_eq!(whole.len(), end_s.floor() as usize + 1);
    assert!(whole.iter().enumerate().all(|(k, &t)| t == k as f64));
    // The 8 events of Table 4's run: four helm reversals (the last is the end) and the
    // four checks.
    assert_eq!(sampled.len() - whole.len(), 8, "{sampled:?}");
}

#[test]
fn ships_from_the_folder_say_when_their_coefficients_are_estimated() {
    let mut harness = harness("zigzag:20/20", View::Trajectory);
    harness
        .get_by_role_and_label(Role::ComboBox, "Ship")
        .click();
    harness.run();
    // ships/container.toml says `estimated = true`; ships/tanker.toml does not.
    harness.get_by_label("ships/container.toml (estimated)");
    harness.get_by_label("ships/tanker.toml");
    assert!(
        harness
            .query_by_label("ships/tanker.toml (estimated)")
            .is_none()
    );
    harness
        .get_by_label("ships/container.toml (estimated)")
        .click();
    harness.run();
    let app = harness.state_mut();
    app.session.wait();
    assert!(app.session.file.estimated);
    assert_eq!(app.session.ship_origin, "ships/container.toml");
}

#[test]
fn the_pointer_readout_names_the_axes_and_the_time_on_the_track() {
    let mut harness = harness("turning:-35", View::Trajectory);
    // A point of the track: where the edited run is at t = 200 s.
    let run = harness.state().session.current.clone().unwrap();
    let sample = run
        .history
        .samples
        .iter()
        .find(|s| s.time_s >= 200.0)
        .copied()
        .unwrap();
    let data = [sample.state.y0_m, sample.state.x0_m];
    let at = harness.state().plot_position(0, data).unwrap();
    harness.hover_at(at);
    harness.run_steps(2);
    let readout = harness.get_by_label_contains("y0 (m) = ");
    let text = readout.value().unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    // Horizontal y0, vertical x0, each within a few metres of the point aimed at (a
    // pixel of this plot is about 5 m).
    let value = |line: &str, name: &str| -> f64 {
        line.strip_prefix(name).unwrap().trim().parse().unwrap()
    };
    assert!(
        (value(lines[0], "y0 (m) =") - data[0]).abs() < 15.0,
        "{text}"
    );
    assert!(
        (value(lines[1], "x0 (m) =") - data[1]).abs() < 15.0,
        "{text}"
    );
    // The nearest recorded point is the one aimed at, or one beside it (samples are
    // up to 4 s apart); the ghost's track coincides, so either label may win.
    let time = lines[2].strip_prefix("t = ").unwrap();
    let (seconds, on) = time.split_once(" s on ").unwrap();
    let seconds: f64 = seconds.parse().unwrap();
    assert!((seconds - sample.time_s).abs() <= 4.5, "{text}");
    assert!(["turning -35 deg", "file values"].contains(&on), "{text}");
}

#[test]
fn the_characteristics_table_names_symbols_and_copies_as_csv() {
    let mut harness = harness("zigzag:20/20", View::Characteristics);
    // The paper's symbols with units, not the JSON keys.
    for label in [
        "T_a (s)",
        "alpha_01 (deg)",
        "alpha_02 (deg)",
        "difference %",
    ] {
        harness.get_by_label(label);
    }
    assert!(harness.query_by_label("alpha_01_deg").is_none());
    harness.get_by_label("Copy as CSV").click();
    harness.step();
    let copied: Vec<String> = harness
        .output()
        .platform_output
        .commands
        .iter()
        .filter_map(|c| match c {
            eframe::egui::OutputCommand::CopyText(text) => Some(text.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(copied.len(), 1, "{copied:?}");
    let mut reader = csv::Reader::from_reader(copied[0].as_bytes());
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    let app = harness.state();
    let run = app.session.current.as_deref().unwrap();
    let values = Characteristics::of(run).values();
    assert_eq!(rows.len(), values.len());
    let paper = quadrant::validate::paper_reference(
        &app.session.file.name,
        app.session.speed_kn,
        app.session.condition,
        &run.setup.maneuver,
    )
    .unwrap();
    let overshoot = rows.iter().find(|r| &r[0] == "alpha_01_deg").unwrap();
    assert_eq!(&overshoot[1], "alpha_01 (deg)");
    let number = |text: &str| text.parse::<f64>().unwrap();
    let simulated = values
        .iter()
        .find(|(c, _)| c.key() == "alpha_01_deg")
        .and_then(|(_, v)| *v)
        .unwrap();
    let printed = paper.iter().find(|(k, _)| k == "alpha_01_deg").unwrap().1;
    assert_eq!(number(&overshoot[2]), simulated);
    // Unedited: the file's values are the same, the difference 0 and 0 %.
    assert_eq!(number(&overshoot[3]), simulated);
    assert_eq!(number(&overshoot[5]), 0.0);
    assert_eq!(number(&overshoot[6]), printed);
    let percent = 100.0 * (simulated - printed) / printed;
    assert!((number(&overshoot[8]) - percent).abs() < 1e-9);
    // Table 4's CSRS 20/20 first overshoot is within the validation's 4 %.
    assert!(percent.abs() < 4.0, "{percent}");
}

#[test]
fn exports_name_the_edited_coefficients() {
    let mut harness = harness("turning:-35", View::Trajectory);
    let app = harness.state_mut();
    let k_lr = index_of(app, "rudder.k_LR");
    let value = app.session.coefficients[k_lr].get(&app.session.file);
    app.session.set_coefficient(k_lr, 2.0 * value);
    app.session.wait();
    harness.run();
    let app = harness.state_mut();
    let figures = app.current_figures();
    let labels: Vec<&str> = figures[0].panels[0]
        .series
        .iter()
        .map(|s| s.label.as_str())
        .collect();
    assert!(
        labels.contains(&"turning -35 deg, k_LR 5.3 -> 10.6"),
        "{labels:?}"
    );
    assert!(labels.contains(&"file values"), "{labels:?}");
    assert_eq!(
        figures[0].caption,
        "Edited coefficients (file -> edited): k_LR 5.3 -> 10.6"
    );
    // The SVG export carries both, and so does every other view (here Fig. 5).
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("trajectory.svg");
    app.export_view(&svg, (1200, 800), ExportFormat::Svg)
        .unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("turning -35 deg, k_LR 5.3 -&gt; 10.6"),
        "legend"
    );
    assert!(text.contains("Edited coefficients (file -&gt; edited): k_LR 5.3 -&gt; 10.6"));
    for view in [View::Time, View::Forces, View::CrossFlow, View::Propulsion] {
        app.view = view;
        let figures = app.current_figures();
        assert!(
            figures
                .iter()
                .all(|f| f.caption.ends_with("k_LR 5.3 -> 10.6")),
            "{view:?}"
        );
    }
    // The CSV's first line is a comment naming the edit.
    let csv = dir.path().join("history.csv");
    app.export_history_csv(&csv).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(
        text.lines().next(),
        Some("# Edited coefficients (file -> edited): k_LR 5.3 -> 10.6")
    );
    assert!(text.lines().nth(1).unwrap().starts_with("t_s,x0_m,"));
    // Reset: no note, no caption.
    app.session.reset_all();
    app.session.wait();
    app.view = View::Trajectory;
    let figures = app.current_figures();
    assert_eq!(figures[0].caption, "");
    assert_eq!(figures[0].panels[0].series[0].label, "turning -35 deg");
}

#[test]
fn the_whole_run_switch_draws_a_turn_past_720_deg() {
    let mut harness = harness("turning:-35", View::Trajectory);
    let end_of_track = |app: &mut QuadrantApp| {
        let figures = app.current_figures();
        let track = &figures[0].panels[0].series_times_s[0];
        (figures[0].title.clone(), *track.last().unwrap())
    };
    let run_end = harness
        .state()
        .session
        .current
        .as_ref()
        .unwrap()
        .history
        .duration_s();
    let (title, drawn_to) = end_of_track(harness.state_mut());
    assert!(title.contains("every 90 deg of heading change"), "{title}");
    assert!(drawn_to < 0.8 * run_end, "{drawn_to} of {run_end}");
    harness.get_by_label("whole run").click();
    harness.run();
    let (title, drawn_to) = end_of_track(harness.state_mut());
    assert!(title.ends_with(" s and at the end)"), "{title}");
    assert_eq!(drawn_to, run_end);
}

#[test]
fn cancel_stops_a_running_sweep_and_another_characteristic_re_ranks_without_runs() {
    let mut harness = harness("turning:-35", View::Sensitivity);
    harness.get_by_label("Run sweep").click();
    harness.run_steps(1);
    // The Cancel button appears while the sweep runs; the sweep stops at the runs in
    // flight and says so.
    harness.get_by_label("Cancel").click();
    harness.run_steps(1);
    harness.state_mut().wait_for_sweep();
    harness.run_steps(2);
    let view = harness.state().sensitivity();
    assert!(view.sweep.is_none());
    assert_eq!(view.problem(), Some("the sweep was cancelled"));
    // A whole sweep, then the advance instead of the tactical diameter: re-ranked from
    // the same runs.
    harness.get_by_label("Run sweep").click();
    harness.run_steps(2);
    harness.state_mut().wait_for_sweep();
    harness.run_steps(2);
    let by_diameter = harness.state().sensitivity().sweep.clone().unwrap();
    harness
        .state_mut()
        .sensitivity_mut()
        .choose(Characteristic::Advance);
    harness.run_steps(2);
    let by_advance = harness.state().sensitivity().sweep.clone().unwrap();
    assert_eq!(by_advance.characteristic, Characteristic::Advance);
    assert!(!harness.state().sensitivity().is_running());
    // The same perturbed values, other characteristic values.
    let k_lr = |s: &quadrant::sensitivity::Sweep| {
        s.rows
            .iter()
            .find(|r| r.key == "rudder.k_LR")
            .unwrap()
            .clone()
    };
    assert_eq!(
        k_lr(&by_diameter).plus.coefficient_value,
        k_lr(&by_advance).plus.coefficient_value
    );
    assert_ne!(by_diameter.base, by_advance.base);
}

#[test]
fn a_click_in_a_time_plot_moves_the_cursor_and_play_advances_it() {
    let mut harness = harness("zigzag:20/20", View::Playback);
    harness.run_steps(2);
    assert_eq!(harness.state().cursor().time_s, 0.0);
    // Panel 2 is the side force against time: click at t = 200 s on its zero line.
    let at = harness
        .state()
        .playback()
        .to_screen(2, [200.0, 0.0])
        .unwrap();
    click_at(&mut harness, at);
    let t = harness.state().cursor().time_s;
    // One point of the pointer is well under a second at this plot's scale.
    assert!((t - 200.0).abs() < 2.0, "cursor at {t} s");
    // Play at x10: every frame moves the cursor on by 10 simulated seconds per second.
    harness.get_by_label("Play").click();
    harness.run_steps(10);
    let cursor = harness.state().cursor();
    assert!(cursor.playing);
    assert!(cursor.time_s > t + 0.5, "{} after {t}", cursor.time_s);
    // Space pauses; the right arrow steps one second.
    harness.key_press(eframe::egui::Key::Space);
    harness.run_steps(1);
    let paused = harness.state().cursor();
    assert!(!paused.playing);
    harness.key_press(eframe::egui::Key::ArrowRight);
    harness.run_steps(1);
    let stepped = harness.state().cursor().time_s;
    assert!((stepped - paused.time_s - 1.0).abs() < 1e-9, "{stepped}");
    // A coefficient change keeps the cursor where it was.
    let app = harness.state_mut();
    let k_lr = index_of(app, "rudder.k_LR");
    app.session.set_coefficient(k_lr, 2.0);
    app.session.wait();
    harness.run_steps(2);
    assert_eq!(harness.state().cursor().time_s, stepped);
}

#[test]
fn the_time_histories_and_trajectory_share_the_playback_cursor() {
    let mut harness = harness("zigzag:20/20", View::Time);
    harness.run_steps(2);
    // Panel 0 is the rudder angle against time: click at t = 150 s on its zero line.
    let at = harness.state().plot_position(0, [150.0, 0.0]).unwrap();
    click_at(&mut harness, at);
    let t = harness.state().cursor().time_s;
    assert!((t - 150.0).abs() < 2.0, "cursor at {t} s");
    // Every time plot has the cursor's line at t, the last series of each panel.
    let figures = harness.state_mut().current_figures();
    assert_eq!(figures[0].panels.len(), 6);
    for panel in &figures[0].panels {
        let line = panel.series.last().unwrap();
        assert_eq!(line.points.len(), 2);
        assert_eq!((line.points[0][0], line.points[1][0]), (t, t));
    }
    // The trajectory draws the hull where the ship is then, in the cursor's colour:
    // its outline spans one ship length around the position.
    harness.state_mut().view = View::Trajectory;
    harness.run_steps(2);
    let edited = quadrant::app::run_identity::RunIdentity::Edited;
    let run = harness.state().session.run(edited).unwrap().history.clone();
    let instant = quadrant::playback::instant_at(&run, t).unwrap();
    let figures = harness.state_mut().current_figures();
    let hull = figures[0].panels[0].shapes.last().unwrap();
    assert_eq!(hull.fill, quadrant::plot::figures::style::CURSOR);
    let (y0, x0) = (instant.state.y0_m, instant.state.x0_m);
    let farthest = hull
        .points
        .iter()
        .map(|p| (p[0] - y0).hypot(p[1] - x0))
        .fold(0.0, f64::max);
    // The tanker is 290 m long: its ends lie about half of it from midship.
    assert!((farthest - 145.0).abs() < 5.0, "{farthest} m");
    // The playback view opens at the same instant.
    harness.state_mut().view = View::Playback;
    harness.run_steps(2);
    assert_eq!(harness.state().cursor().time_s, t);
}

#[test]
fn the_time_histories_show_each_mechanisms_forces_and_follow_an_edit() {
    let mut harness = harness("zigzag:20/20", View::Time);
    harness
        .get_by_role_and_label(Role::CheckBox, "forces")
        .click();
    harness.run();
    let t = harness.state().cursor().time_s;
    let figures = harness.state_mut().current_figures();
    let titles: Vec<&str> = figures[0].panels.iter().map(|p| p.title.as_str()).collect();
    // Rows X, Y, N; a column for the edited run and one for the file values.
    assert_eq!(figures[0].columns, 2);
    assert_eq!(titles.len(), 6);
    for (title, prefix) in titles.iter().zip([
        "Surge force: zigzag",
        "Surge force: file values",
        "Sway force: zigzag",
        "Sway force: file values",
        "Yaw moment: zigzag",
        "Yaw moment: file values",
    ]) {
        assert!(title.starts_with(prefix), "{title}");
    }
    // Each panel has the six mechanisms, the total and the cursor's line at t.
    for panel in &figures[0].panels {
        assert_eq!(panel.series.len(), 8, "{}", panel.title);
        let line = panel.series.last().unwrap();
        assert_eq!((line.points[0][0], line.points[1][0]), (t, t));
    }
    // Doubling k_LR re-simulates: the edited run's rudder side force grows at its
    // peak, the file values' column stays as it was.
    let rudder_y_peak = |figures: &[quadrant::plot::figure::Figure], panel: usize| {
        let rudder = &figures[0].panels[panel].series[5];
        assert_eq!(
            rudder.label.as_str(),
            if panel == 0 { "Rudder" } else { "" }
        );
        rudder.points.iter().map(|p| p[1].abs()).fold(0.0, f64::max)
    };
    let (edited_before, file_before) = (rudder_y_peak(&figures, 2), rudder_y_peak(&figures, 3));
    let app = harness.state_mut();
    let k_lr = index_of(app, "rudder.k_LR");
    let value = app.session.coefficients[k_lr].get(&app.session.file);
    app.session.set_coefficient(k_lr, 2.0 * value);
    app.session.wait();
    harness.run();
    let figures = harness.state_mut().current_figures();
    let (edited_after, file_after) = (rudder_y_peak(&figures, 2), rudder_y_peak(&figures, 3));
    assert_eq!(file_after, file_before);
    assert!(
        edited_after > 1.2 * edited_before,
        "rudder Y peak {edited_before} -> {edited_after} MN"
    );
}
