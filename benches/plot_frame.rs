//! The parts of a moving figure's frame without the app around it, at the app's plot
//! size for a 1280x800 window (960x700): building the Live figure (the run advanced
//! by a frame at x60, the 180 s prediction, the figure), laying it out, and drawing it
//! into the kept picture ([`IncrementalTarget`]) until the device has finished; the
//! same for the playback of the 20/20 zigzag at x10. On lavapipe where there is no GPU.
//! Run: cargo bench --bench plot_frame
//! On a loaded machine, `QUADRANT_CPU_FRAMES=120 cargo bench --bench plot_frame -- none`
//! prints the CPU time a kept-picture frame takes (every thread), which the load
//! stretches far less than the wall time.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::condition::Condition;
use quadrant::live::LiveRun;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::model::ship::Ship;
use quadrant::plot::figure::Figure;
use quadrant::plot::figures::LabelledRun;
use quadrant::plot::figures::live::{LiveChartOptions, live_figure, session_scale};
use quadrant::plot::figures::playback::{PlaybackOptions, figures};
use quadrant::plot::incremental::IncrementalTarget;
use quadrant::plot::layout::{layout_row_scaled, layout_scaled};
use quadrant::plot::offscreen::OffscreenRenderer;
use quadrant::plot::scene::Scene;
use quadrant::ship::convert::telegraph;
use quadrant::ship::io::bundled_tanker;

const PLOT_PX: [u32; 2] = [960, 700];
/// The plot textures' format in the app's window on lavapipe under X11
/// (`app::paint_callbacks::plot_texture_format` of its `Bgra8Unorm`).
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Bgra8Unorm;

/// A Live session hard to starboard at x60, 200 s in.
fn live_session() -> LiveRun {
    let file = bundled_tanker().unwrap_or_else(|e| panic!("{e}"));
    let ship = Ship::from_file(&file);
    let speed = ship.approach_speed_m_s;
    let mut live = LiveRun::start(
        ship,
        quadrant::model::environment::Environment::CALM_DEEP,
        Condition::Csrs,
        speed,
        telegraph(&file),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    live.order_helm_deg(-35.0);
    live.paused = false;
    live.warp = 60.0;
    live.advance_wall(200.0 / 60.0)
        .unwrap_or_else(|e| panic!("{e}"));
    live
}

/// The next Live frame's figure (the run a 60th of a second further at x60).
fn live_frame(live: &mut LiveRun) -> Figure {
    if live.time_s() > 1800.0 {
        *live = live_session();
    }
    live.advance_wall(1.0 / 60.0)
        .unwrap_or_else(|e| panic!("{e}"));
    let prediction = live.prediction(180.0).unwrap_or_default();
    let scale = session_scale(live, &prediction);
    live_figure(
        live,
        &prediction,
        180.0,
        &scale,
        &LiveChartOptions::default(),
    )
}

fn plot_frames(c: &mut Criterion) {
    let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    let (device, queue) = renderer.device_and_queue();
    let samples = renderer.sample_count();
    let finish = || {
        if let Err(e) = device.poll(wgpu::PollType::wait_indefinitely()) {
            panic!("the frame did not finish: {e}");
        }
    };
    let mut group = c.benchmark_group("plot frame, 960x700");
    group.sample_size(20);

    let mut live = live_session();
    group.bench_function("live, figure built", |b| {
        b.iter(|| black_box(live_frame(&mut live)))
    });
    let figure = live_frame(&mut live);
    group.bench_function("live, figure laid out", |b| {
        b.iter(|| black_box(layout_scaled(&figure, PLOT_PX[0], PLOT_PX[1], Some(1.0))))
    });
    let mut target = IncrementalTarget::new(device, samples, FORMAT);
    let scenes: Vec<Scene> = (0..60)
        .map(|_| layout_scaled(&live_frame(&mut live), PLOT_PX[0], PLOT_PX[1], Some(1.0)).scene)
        .collect();
    let mut frame = 0;
    group.bench_function("live, drawn into the kept picture", |b| {
        b.iter(|| {
            // Back to the first scene after the last: one full redraw in 60 frames.
            target.draw(device, queue, &scenes[frame % scenes.len()]);
            frame += 1;
            finish();
        })
    });

    let file = bundled_tanker().unwrap_or_else(|e| panic!("{e}"));
    let ship = Ship::from_file(&file);
    let maneuver = Maneuver::parse("zigzag:20/20").unwrap_or_else(|e| panic!("{e}"));
    let run = simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, maneuver))
        .unwrap_or_else(|e| panic!("{e}"));
    let labelled = LabelledRun::new("tanker", &run);
    let mut time_s = 300.0;
    let mut playback = || {
        time_s = if time_s > 600.0 {
            0.0
        } else {
            time_s + 10.0 / 60.0
        };
        figures(&ship, &labelled, None, &PlaybackOptions::at(time_s))
    };
    group.bench_function("playback, figures built", |b| {
        b.iter(|| black_box(playback()))
    });
    let shown = playback();
    group.bench_function("playback, figures laid out", |b| {
        b.iter(|| black_box(layout_row_scaled(&shown, PLOT_PX[0], PLOT_PX[1], Some(1.0))))
    });
    let scenes: Vec<Scene> = (0..60)
        .map(|_| layout_row_scaled(&playback(), PLOT_PX[0], PLOT_PX[1], Some(1.0)).scene)
        .collect();
    let mut target = IncrementalTarget::new(device, samples, FORMAT);
    let mut frame = 0;
    group.bench_function("playback, drawn into the kept picture", |b| {
        b.iter(|| {
            target.draw(device, queue, &scenes[frame % scenes.len()]);
            frame += 1;
            finish();
        })
    });
    group.finish();
}

/// Seconds of CPU time this process (every thread: lavapipe rasterizes on threads of
/// its own) and its calling thread have used, from /proc (Linux; zero elsewhere).
fn cpu_s() -> (f64, f64) {
    let read = |path: &str| {
        let stat = std::fs::read_to_string(path).unwrap_or_default();
        // Fields after the command's closing parenthesis; utime and stime are the
        // 14th and 15th of the line, in ticks of 1/100 s.
        let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
        let fields: Vec<f64> = rest
            .split_whitespace()
            .map(|f| f.parse().unwrap_or(0.0))
            .collect();
        (fields.get(11).unwrap_or(&0.0) + fields.get(12).unwrap_or(&0.0)) / 100.0
    };
    (read("/proc/self/stat"), read("/proc/thread-self/stat"))
}

/// With QUADRANT_CPU_FRAMES=N: N kept-picture frames of each figure, and the CPU time
/// they took, all threads and the drawing thread. On a machine other processes load,
/// wall times stretch with the load; CPU time a frame stays near its quiet value.
fn cpu_per_frame(c: &mut Criterion) {
    let Some(frames) = std::env::var("QUADRANT_CPU_FRAMES")
        .ok()
        .and_then(|n| n.parse::<usize>().ok())
    else {
        return;
    };
    let _ = c;
    let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    let (device, queue) = renderer.device_and_queue();
    let mut live = live_session();
    let live_scenes: Vec<Scene> = (0..frames)
        .map(|_| layout_scaled(&live_frame(&mut live), PLOT_PX[0], PLOT_PX[1], Some(1.0)).scene)
        .collect();
    let file = bundled_tanker().unwrap_or_else(|e| panic!("{e}"));
    let ship = Ship::from_file(&file);
    let maneuver = Maneuver::parse("zigzag:20/20").unwrap_or_else(|e| panic!("{e}"));
    let run = simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, maneuver))
        .unwrap_or_else(|e| panic!("{e}"));
    let labelled = LabelledRun::new("tanker", &run);
    let playback_scenes: Vec<Scene> = (0..frames)
        .map(|i| {
            let options = PlaybackOptions::at(300.0 + 10.0 / 60.0 * i as f64);
            let shown = figures(&ship, &labelled, None, &options);
            layout_row_scaled(&shown, PLOT_PX[0], PLOT_PX[1], Some(1.0)).scene
        })
        .collect();
    for (name, scenes) in [("live", live_scenes), ("playback", playback_scenes)] {
        let mut target = IncrementalTarget::new(device, renderer.sample_count(), FORMAT);
        let finish = || {
            if let Err(e) = device.poll(wgpu::PollType::wait_indefinitely()) {
                panic!("the frame did not finish: {e}");
            }
        };
        target.draw(device, queue, &scenes[0]);
        finish();
        let (wall, (all0, own0)) = (std::time::Instant::now(), cpu_s());
        for scene in &scenes[1..] {
            target.draw(device, queue, scene);
            finish();
        }
        let ((all1, own1), n) = (cpu_s(), (scenes.len() - 1) as f64);
        println!(
            "{name}: CPU {:.2} ms a frame (drawing thread {:.2} ms), wall {:.2} ms, last {:?}",
            (all1 - all0) / n * 1e3,
            (own1 - own0) / n * 1e3,
            wall.elapsed().as_secs_f64() / n * 1e3,
            target.last_redraw()
        );
    }
}

criterion_group!(benches, cpu_per_frame, plot_frames);
criterion_main!(benches);
