//! Frame time of the app while a slider is dragged, at 1280x800 on the wgpu device
//! that egui_kittest creates (lavapipe on a machine without a GPU), with egui's renderer
//! set up as the real window sets it up (`quadrant::app::renderer_options`, and the
//! format lavapipe gives an X11 window, `Bgra8Unorm`).
//!
//! The mouse button is held down, as in a drag, and each frame moves the rudder's lift
//! gain k_LR a little, runs the egui pass (figures rebuilt, laid out, tessellated and
//! drawn into the plot texture) and paints the window as eframe does: egui's shapes
//! tessellated, its buffers updated, one render pass into a 1280x800 target cleared to
//! the app's clear colour (with the app's paint callback for the plot), and a wait
//! until the device has finished. Only presenting to the screen is left out.
//! "with re-simulation" also waits for the new run of the 20/20 zigzag first, so it is
//! the time until the frame shows the changed run.
//! "while playing" is the playback view with its cursor running instead of a drag.
//! "live" is the Live view conning the tanker at x60 in a hard turn: each frame
//! advances the run by the frame's time, recomputes the 180 s prediction from the
//! present and redraws the figure.
//! Run: cargo bench --bench app_frame

use std::iter::once;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use eframe::egui;
use eframe::egui::mutex::RwLock;
use eframe::egui_wgpu::{RenderState, Renderer, ScreenDescriptor};
use eframe::wgpu;
use egui_kittest::Harness;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use quadrant::app::views::View;
use quadrant::app::{GuiOptions, QuadrantApp, renderer_options};
use quadrant::maneuver::Maneuver;

const SIZE_PX: [u32; 2] = [1280, 800];

fn harness(view: View) -> Harness<'static, QuadrantApp> {
    let maneuver = Maneuver::parse("zigzag:20/20").unwrap_or_else(|e| panic!("{e}"));
    let options = GuiOptions {
        maneuver: Some(maneuver),
        view: Some(view),
        ..GuiOptions::default()
    };
    let app = QuadrantApp::from_options(&options).unwrap_or_else(|e| panic!("{e}"));
    let mut harness = Harness::builder()
        .with_size(egui::vec2(SIZE_PX[0] as f32, SIZE_PX[1] as f32))
        .renderer(WgpuTestRenderer::from_render_state(window_render_state()))
        .build_eframe(move |cc| app.attach(cc));
    harness.state_mut().session.wait();
    harness.run_steps(3);
    // Hold the button down on an empty spot of the side panel, as during a slider drag.
    let at = egui::pos2(300.0, 790.0);
    harness
        .input_mut()
        .events
        .push(egui::Event::PointerMoved(at));
    harness.input_mut().events.push(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    harness.step();
    harness
}

/// egui_kittest's device with egui's renderer set up for the format of the window
/// the app gets from lavapipe under X11, `Bgra8Unorm` (a headless render state would
/// be `Rgba8Unorm`, which lavapipe draws by other, slower paths).
fn window_render_state() -> RenderState {
    let mut render_state = create_render_state(default_wgpu_setup(), renderer_options());
    render_state.target_format = wgpu::TextureFormat::Bgra8Unorm;
    render_state.renderer = Arc::new(RwLock::new(Renderer::new(
        &render_state.device,
        render_state.target_format,
        renderer_options(),
    )));
    render_state
}

/// The window's surface (a render target of its size and format) and, as eframe
/// makes it for a multisampled window, the multisampled target resolved into it.
struct Window {
    render_state: RenderState,
    surface: wgpu::TextureView,
    multisampled: Option<wgpu::TextureView>,
}

fn target(render_state: &RenderState, samples: u32) -> wgpu::TextureView {
    render_state
        .device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("window"),
            size: wgpu::Extent3d {
                width: SIZE_PX[0],
                height: SIZE_PX[1],
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: samples,
            dimension: wgpu::TextureDimension::D2,
            format: render_state.target_format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default())
}

impl Window {
    fn new(harness: &Harness<'static, QuadrantApp>) -> Self {
        let render_state = harness
            .state()
            .render_state()
            .cloned()
            .unwrap_or_else(|| panic!("the app has no wgpu render state"));
        Self {
            surface: target(&render_state, 1),
            multisampled: (renderer_options().msaa_samples > 1)
                .then(|| target(&render_state, renderer_options().msaa_samples)),
            render_state,
        }
    }

    /// Paints the harness's last output as eframe paints a frame, and waits for it.
    fn paint(&self, harness: &Harness<'static, QuadrantApp>) {
        let (device, queue) = (&self.render_state.device, &self.render_state.queue);
        let pixels_per_point = harness.ctx.pixels_per_point();
        let primitives = harness
            .ctx
            .tessellate(harness.output().shapes.clone(), pixels_per_point);
        let screen = ScreenDescriptor {
            size_in_pixels: SIZE_PX,
            pixels_per_point,
        };
        let [r, g, b, a] =
            eframe::App::clear_color(harness.state(), &harness.ctx.global_style().visuals)
                .map(f64::from);
        let clear = wgpu::Color { r, g, b, a };
        let mut renderer = self.render_state.renderer.write();
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("window"),
        });
        let user = renderer.update_buffers(device, queue, &mut encoder, &primitives, &screen);
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("window"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: self.multisampled.as_ref().unwrap_or(&self.surface),
                        depth_slice: None,
                        resolve_target: self.multisampled.as_ref().map(|_| &self.surface),
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(clear),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            renderer.render(&mut pass, &primitives, &screen);
        }
        queue.submit(user.into_iter().chain(once(encoder.finish())));
        if let Err(e) = device.poll(wgpu::PollType::wait_indefinitely()) {
            panic!("the frame did not finish: {e}");
        }
    }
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

/// One drag step: k_LR moves within +-10 % of the tanker's 5.3.
fn drag(harness: &mut Harness<'static, QuadrantApp>, index: usize, step: &mut u32, wait: bool) {
    *step += 1;
    let value = 5.3 * (1.0 + 0.2 * f64::from(*step % 10) / 10.0);
    let app = harness.state_mut();
    app.session.set_coefficient(index, value);
    if wait {
        app.session.wait();
    }
    harness.step();
}

fn drag_frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("app frame while dragging k_LR, 1280x800");
    group.sample_size(20);
    for (name, view, wait) in [
        ("trajectory", View::Trajectory, false),
        ("trajectory with re-simulation", View::Trajectory, true),
        ("time histories with re-simulation", View::Time, true),
        ("hull forces", View::Forces, false),
        ("characteristics", View::Characteristics, false),
    ] {
        let mut harness = harness(view);
        let window = Window::new(&harness);
        let index = k_lr_index(&harness);
        let mut step = 0u32;
        group.bench_function(name, |b| {
            b.iter(|| {
                drag(&mut harness, index, &mut step, wait);
                window.paint(&harness);
            })
        });
    }
    // The parts: the egui pass alone, and painting an unchanged window.
    let mut harness = harness(View::Trajectory);
    let window = Window::new(&harness);
    let index = k_lr_index(&harness);
    let mut step = 0u32;
    group.bench_function("trajectory with re-simulation, egui pass only", |b| {
        b.iter(|| drag(&mut harness, index, &mut step, true))
    });
    group.bench_function("unchanged window, painting only", |b| {
        b.iter(|| window.paint(&harness))
    });
    group.finish();
}

/// A playback frame while playing the 20/20 zigzag at x10 (target 16 ms): the cursor
/// moves on, the playback figures are rebuilt and laid out, the items that changed
/// tessellated and the rectangles they touch redrawn at full quality (4x MSAA, as when
/// paused), and the window painted. From the end it starts again.
fn playback_frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("app frame while playing, 1280x800");
    group.sample_size(20);
    let mut harness = harness(View::Playback);
    // Let go of the button the harness holds: playback draws without a drag.
    harness.input_mut().events.push(egui::Event::PointerButton {
        pos: egui::pos2(300.0, 790.0),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    harness.step();
    let window = Window::new(&harness);
    group.bench_function("playback, zigzag 20/20 at x10", |b| {
        b.iter(|| {
            let cursor = harness.state_mut().cursor_mut();
            if !cursor.playing {
                cursor.time_s = 0.0;
                cursor.playing = true;
            }
            harness.step();
            window.paint(&harness);
        })
    });
    // Paused at 300 s: the frame egui runs while the picture holds still.
    group.bench_function("playback, paused at 300 s", |b| {
        b.iter(|| {
            let cursor = harness.state_mut().cursor_mut();
            cursor.playing = false;
            cursor.time_s = 300.0;
            harness.step();
            window.paint(&harness);
        })
    });
    group.finish();
}

/// A Live frame at x60 (target 16 ms): the run advances, the prediction is run afresh
/// over its 180 s horizon, the chart and hull figure rebuilt and drawn, the window
/// painted. After 30 simulated minutes the session starts again, so that the wake
/// stays the length of a lesson's exercise.
fn live_frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("app frame while conning, 1280x800");
    group.sample_size(20);
    let mut harness = harness(View::Live);
    harness.input_mut().events.push(egui::Event::PointerButton {
        pos: egui::pos2(300.0, 790.0),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    harness.step();
    let window = Window::new(&harness);
    let frame = |harness: &mut Harness<'static, QuadrantApp>| {
        let app = harness.state_mut();
        let stale = app.live().run.as_ref().is_none_or(|r| r.time_s() > 1800.0);
        if stale {
            app.restart_live();
        }
        if let Some(run) = app.live_mut().run.as_mut() {
            run.warp = 60.0;
            run.paused = false;
            run.order_helm_deg(-35.0);
        }
        harness.step();
    };
    group.bench_function("live, tanker hard to starboard at x60", |b| {
        b.iter(|| {
            frame(&mut harness);
            window.paint(&harness);
        })
    });
    group.bench_function("live, paused", |b| {
        b.iter(|| {
            if let Some(run) = harness.state_mut().live_mut().run.as_mut() {
                run.paused = true;
            }
            harness.step();
            window.paint(&harness);
        })
    });
    // The parts: the egui pass alone (run, prediction, figure drawn into the plot
    // texture), and the 180 s prediction alone.
    group.bench_function("live, egui pass only", |b| b.iter(|| frame(&mut harness)));
    group.bench_function("live, the 180 s prediction only", |b| {
        b.iter(|| {
            let run = harness.state().live().run.as_ref();
            run.map(|r| r.prediction(180.0).map(|h| h.samples.len()).unwrap_or(0))
        })
    });
    group.finish();
}

criterion_group!(app_frame, drag_frames, playback_frames, live_frames);
criterion_main!(app_frame);
