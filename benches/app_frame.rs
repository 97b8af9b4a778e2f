//! Frame time of the app while a slider is dragged, at 1280x800 on the wgpu renderer
//! that egui_kittest creates (lavapipe on a machine without a GPU). The mouse button is
//! held down, as in a drag, and each frame moves the rudder's lift gain k_LR a little, runs the egui pass (figures
//! rebuilt, laid out, tessellated and drawn into the plot texture) and renders the
//! window. "with re-simulation" also waits for the new run of the 20/20 zigzag, so it
//! is the time until the frame shows the changed run.
//! Run: cargo bench --bench app_frame

use criterion::{Criterion, criterion_group, criterion_main};
use egui_kittest::Harness;
use quadrant::app::views::View;
use quadrant::app::{GuiOptions, QuadrantApp};
use quadrant::maneuver::Maneuver;

fn harness(view: View) -> Harness<'static, QuadrantApp> {
    let maneuver = Maneuver::parse("zigzag:20/20").unwrap_or_else(|e| panic!("{e}"));
    let options = GuiOptions {
        maneuver: Some(maneuver),
        view: Some(view),
        ..GuiOptions::default()
    };
    let app = QuadrantApp::from_options(&options).unwrap_or_else(|e| panic!("{e}"));
    let mut harness = Harness::builder()
        .with_size(eframe::egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| app.attach(cc));
    harness.state_mut().session.wait();
    harness.run_steps(3);
    // Hold the button down on an empty spot of the side panel, as during a slider drag.
    let at = eframe::egui::pos2(300.0, 790.0);
    harness
        .input_mut()
        .events
        .push(eframe::egui::Event::PointerMoved(at));
    harness
        .input_mut()
        .events
        .push(eframe::egui::Event::PointerButton {
            pos: at,
            button: eframe::egui::PointerButton::Primary,
            pressed: true,
            modifiers: eframe::egui::Modifiers::NONE,
        });
    harness.step();
    harness
}

/// Where the rudder's lift gain k_LR sits in the coefficient panel.
fn k_lr_index(harness: &Harness<'static, QuadrantApp>) -> usize {
    harness
        .state()
        .session
        .coefficients
        .iter()
        .position(|c| c.key == "rudder.k_LR")
        .unwrap_or(0)
}

fn drag_frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("app frame while dragging k_LR, 1280x800");
    group.sample_size(20);
    for (name, view, wait) in [
        ("trajectory", View::Trajectory, false),
        ("trajectory with re-simulation", View::Trajectory, true),
        ("time histories with re-simulation", View::Time, true),
        ("hull forces", View::Forces, false),
    ] {
        let mut harness = harness(view);
        let index = k_lr_index(&harness);
        let mut step = 0u32;
        group.bench_function(name, |b| {
            b.iter(|| {
                step += 1;
                let value = 5.3 * (1.0 + 0.2 * f64::from(step % 10) / 10.0);
                let app = harness.state_mut();
                app.session.set_coefficient(index, value);
                if wait {
                    app.session.wait();
                }
                harness.step();
                let _ = harness.render();
            })
        });
    }
    // The parts: the egui pass alone after a change (UI, figures, layout, tessellation,
    // plot texture submitted), and rendering plus reading back an unchanged window
    // (what kittest adds and a real window does not: the readback).
    let mut harness = harness(View::Trajectory);
    let index = k_lr_index(&harness);
    let mut step = 0u32;
    group.bench_function("trajectory, egui pass only", |b| {
        b.iter(|| {
            step += 1;
            let value = 5.3 * (1.0 + 0.2 * f64::from(step % 10) / 10.0);
            harness.state_mut().session.set_coefficient(index, value);
            harness.step();
        })
    });
    group.bench_function("unchanged window, render and readback only", |b| {
        b.iter(|| {
            let _ = harness.render();
        })
    });
    group.finish();
}

criterion_group!(app_frame, drag_frames);
criterion_main!(app_frame);
