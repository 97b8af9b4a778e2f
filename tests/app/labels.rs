//! What the views' texts say and whether they fit, at 1280x800: the playback's readout
//! whole inside its panel and every figure text inside the plot, each control's label
//! attached to its own control, the Live indicators one field to a line and the status
//! bar of the view in front, the trials view's units and its pull-out and reverse
//! spiral rows.

use eframe::egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use quadrant::app::views::View;
use quadrant::plot::font::font;
use quadrant::plot::layout::layout_row_scaled;
use quadrant::plot::scene::{Anchor, Item};

use super::app_harness::harness;

/// A text item's box on the canvas: [left, top, right, bottom] (horizontal texts).
fn text_box(item: &Item) -> Option<(&str, [f64; 4])> {
    let Item::Text {
        text,
        position,
        size_px,
        anchor,
        rotation_deg,
        ..
    } = item
    else {
        return None;
    };
    if *rotation_deg != 0.0 {
        return None;
    }
    let width = font().map_or(0.55 * size_px * text.chars().count() as f64, |f| {
        f.text_width(text, *size_px)
    });
    let left = match anchor {
        Anchor::Start => position[0],
        Anchor::Middle => position[0] - 0.5 * width,
        Anchor::End => position[0] - width,
    };
    Some((
        text.as_str(),
        [
            left,
            position[1] - size_px,
            left + width,
            position[1] + 0.3 * size_px,
        ],
    ))
}

#[test]
fn every_readout_field_of_the_playback_shows_at_1280x800() {
    let mut harness = harness("zigzag:20/20", View::Playback);
    harness.state_mut().cursor_mut().time_s = 120.0;
    harness.run_steps(3);
    let app = harness.state_mut();
    let figures = app.current_figures();
    let (rect, ppp) = app.playback().plot_shown_at().unwrap();
    let scale = f64::from(ppp);
    let size = [
        (f64::from(rect.width()) * scale).round() as u32,
        (f64::from(rect.height()) * scale).round() as u32,
    ];
    let layout = layout_row_scaled(&figures, size[0], size[1], Some(scale));
    // This is the layout on screen: a point of the trajectory panel lands where the
    // view shows it.
    let trajectory = layout.panels[1];
    let probe = [
        0.5 * (trajectory.x_range[0] + trajectory.x_range[1]),
        trajectory.y_range[0],
    ];
    let px = trajectory.to_px(probe);
    let shown = app.playback().to_screen(1, probe).unwrap();
    assert!(
        (f64::from(shown.x - rect.min.x) * scale - px[0]).abs() < 0.5
            && (f64::from(shown.y - rect.min.y) * scale - px[1]).abs() < 0.5,
        "{shown:?} against {px:?}"
    );
    let boxes: Vec<(&str, [f64; 4])> = layout.scene.items.iter().filter_map(text_box).collect();
    let r = trajectory.rect;
    for field in ["t", "u", "v", "r", "U", "beta", "delta", "n", "x_p"] {
        let prefix = format!("{field} = ");
        // The ship panel's title reads "t = ..." too: the field is the one in the panel.
        let fields: Vec<_> = boxes
            .iter()
            .filter(|(t, _)| t.starts_with(&prefix))
            .collect();
        assert!(!fields.is_empty(), "no readout field {field}");
        let inside = fields.iter().any(|(_, [left, top, right, bottom])| {
            *left >= r.left && *right <= r.right && *top >= r.top && *bottom <= r.bottom
        });
        assert!(inside, "{fields:?} not inside the trajectory panel {r:?}");
    }
    // No text of the picture is cut by the plot's edge.
    let (w, h) = (f64::from(size[0]), f64::from(size[1]));
    for (text, [left, top, right, bottom]) in &boxes {
        assert!(
            *left >= 0.0 && *right <= w && *top >= 0.0 && *bottom <= h,
            "{text} cut at the edge of a {w}x{h} plot"
        );
    }
    // The transport's labels name their own controls.
    harness.get_by_role_and_label(Role::Slider, "t (s)");
    harness.get_by_role_and_label(Role::ComboBox, "speed");
}

/// The Live view, a few frames in (it repaints while it runs, so no `run()`).
fn live_harness() -> egui_kittest::Harness<'static, quadrant::app::QuadrantApp> {
    let options = quadrant::app::GuiOptions {
        maneuver: Some(quadrant::maneuver::Maneuver::parse("zigzag:20/20").unwrap()),
        view: Some(View::Live),
        ..quadrant::app::GuiOptions::default()
    };
    let app = quadrant::app::QuadrantApp::from_options(&options).unwrap();
    let mut harness = egui_kittest::Harness::builder()
        .with_size(eframe::egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| {
            app.with_window_samples(1)
                .with_painted_backdrop()
                .attach(cc)
        });
    harness.state_mut().session.wait();
    harness.run_steps(2);
    harness
}

#[test]
fn the_live_view_labels_its_controls_and_its_status_is_the_sessions() {
    let mut harness = live_harness();
    // The side panel's zigzag is some 600 s long; the session runs on its own clock.
    harness.state_mut().live_mut().run.as_mut().unwrap().paused = true;
    harness.run_steps(2);
    let t = harness.state().live().run.as_ref().unwrap().time_s();
    harness.get_by_label(&format!("live session t = {t:.0} s, paused"));
    assert!(harness.query_by_label_contains("simulated").is_none());
    harness.get_by_role_and_label(Role::Slider, "prediction (s)");
    harness.get_by_role_and_label(Role::ComboBox, "warp");
    harness.get_by_role_and_label(Role::ComboBox, "range");
    // Each indicator on one line: the rate of turn with its unit and side together.
    let rate = harness.get_by_label_contains("rate of turn");
    let t_text = format!("t {t:.0} s");
    let t_field = harness.get_by_label(&t_text);
    assert!(
        rate.rect().height() <= 1.2 * t_field.rect().height(),
        "{:?} against {:?}",
        rate.rect(),
        t_field.rect()
    );
}

#[test]
fn the_trials_view_has_units_and_the_pullout_and_reverse_spiral() {
    use quadrant::app::run_identity::RunIdentity;
    let mut harness = harness("zigzag:20/20", View::Trials);
    harness.run_steps(2);
    harness.state_mut().wait_for_trials();
    harness.run_steps(2);
    // A unit column: three criteria in degrees, four in ship lengths, under the
    // criteria's "unit" header (the pull-out's has one of its own).
    assert_eq!(harness.query_all_by_label("unit").count(), 2);
    let column = harness.get_all_by_label("unit").next().unwrap().rect();
    let in_column = |label: &str| {
        harness
            .query_all_by_label(label)
            .filter(|n| {
                (n.rect().min.x - column.min.x).abs() < 1.0 && n.rect().min.y > column.max.y
            })
            .count()
    };
    assert_eq!(in_column("deg"), 3);
    assert_eq!(in_column("L"), 4);
    assert_eq!(harness.query_all_by_label("deg/s").count(), 2);
    // The pull-out, both sides: the tanker settles on 0.046 deg/s after either turn
    // (docs/trials.md), the file values the same.
    harness.get_by_label("turn to starboard");
    harness.get_by_label("turn to port");
    assert_eq!(harness.query_all_by_label("0.046").count(), 4);
    let outcome = harness
        .state()
        .trials()
        .outcome(RunIdentity::Edited)
        .unwrap();
    let reverse = &outcome.reverse_spiral;
    assert_eq!(reverse.points.len(), 13);
    assert!(reverse.points.iter().all(|p| p.held));
    // Its neutral angle lies near the direct spiral's 0.40 deg to port (0.333 deg: the
    // controller holds r' = 0 itself, the direct spiral interpolates between steps).
    let neutral = reverse.neutral_rudder_angle_rad.unwrap().to_degrees();
    assert!((neutral - 0.333).abs() < 5e-4, "{neutral}");
    assert_eq!(
        harness
            .query_all_by_label_contains(
                "reverse spiral (r' ±0.5): neutral rudder 0.333 deg, 13/13 held"
            )
            .count(),
        2
    );
    // The plot draws the reverse spiral and both residual rates over the spiral.
    let figures = harness.state_mut().current_figures();
    let labels: Vec<&str> = figures[0].panels[0]
        .series
        .iter()
        .map(|s| s.label.as_str())
        .collect();
    for wanted in [
        "reverse spiral, r' held to ±0.5",
        "pull-out residual r' after the starboard turn",
        "pull-out residual r' after the port turn",
    ] {
        assert!(labels.contains(&wanted), "{wanted} not in {labels:?}");
    }
}
