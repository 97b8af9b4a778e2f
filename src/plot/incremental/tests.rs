//! The kept picture against a whole redraw: a moving figure's frame, drawn
//! piecewise after many frames, against the same instant drawn afresh (as a paused
//! or just opened view draws it), glyph by glyph on every label.

use super::*;
use crate::condition::Condition;
use crate::live::LiveRun;
use crate::maneuver::{Maneuver, RunSetup, simulate};
use crate::plot::color::Color;
use crate::plot::figure::{Dash, Figure};
use crate::plot::figures::LabelledRun;
use crate::plot::figures::live::{LiveChartOptions, live_figure, session_scale};
use crate::plot::figures::playback::{PlaybackOptions, figures};
use crate::plot::figures::test_support::{tanker, tanker_file};
use crate::plot::font::{PathOp, font};
use crate::plot::layout::{layout_row_scaled, layout_scaled};
use crate::plot::offscreen::{OffscreenRenderer, RgbaImage, read_texture};
use crate::plot::scene::{Anchor, Item};
use crate::ship::convert::telegraph;

/// The plot area of the app's window at 1280x800 (the side panel and the view's
/// controls take the rest).
const PLOT_PX: [u32; 2] = [960, 700];

fn image(renderer: &OffscreenRenderer, target: &IncrementalTarget) -> RgbaImage {
    let (device, queue) = renderer.device_and_queue();
    let texture = target.texture().unwrap_or_else(|| panic!("nothing drawn"));
    read_texture(device, queue, texture).unwrap_or_else(|e| panic!("{e}"))
}

/// `scene` drawn whole on a target of its own: the paused frame.
fn whole(renderer: &OffscreenRenderer, scene: &Scene, samples: u32) -> RgbaImage {
    let (device, queue) = renderer.device_and_queue();
    let mut target = IncrementalTarget::new(device, samples, FORMAT);
    target.draw(device, queue, scene);
    assert!(target.last_redraw().full);
    image(renderer, &target)
}

/// The box in pixels of each visible glyph of a text item, with its character.
fn glyph_boxes(item: &Item) -> Vec<(char, [f64; 4])> {
    let Item::Text {
        text,
        position,
        size_px,
        anchor,
        rotation_deg,
        ..
    } = item
    else {
        return Vec::new();
    };
    let Some(font) = font() else {
        return Vec::new();
    };
    let placement = font.place(text, *size_px, *position, *anchor, *rotation_deg);
    let mut boxes = Vec::new();
    for (c, &(glyph, origin)) in text.chars().zip(&placement.glyphs) {
        let mut b = [f64::MAX, f64::MAX, f64::MIN, f64::MIN];
        font.glyph_outline(glyph, *size_px, &mut |op| {
            let points = match op {
                PathOp::MoveTo(p) | PathOp::LineTo(p) => vec![p],
                PathOp::QuadTo(c, p) => vec![c, p],
                PathOp::CubicTo(c1, c2, p) => vec![c1, c2, p],
                PathOp::Close => Vec::new(),
            };
            for p in points {
                let [x, y] = placement.map(origin, p);
                b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
            }
        });
        if b[0] <= b[2] {
            boxes.push((c, b));
        }
    }
    boxes
}

/// How a moving frame's text compares with the paused frame's.
#[derive(Debug)]
struct TextComparison {
    glyphs: usize,
    /// Glyphs with under 90 % of the paused frame's ink (a lost stroke), named.
    faint: Vec<String>,
    /// The largest difference of a channel over all glyph boxes, of 255.
    max_difference: u8,
}

/// Every glyph of every label of `scene`: its ink (the darkening against the
/// background, summed over its box) in `moving` against `paused`.
fn compare_text(scene: &Scene, moving: &RgbaImage, paused: &RgbaImage) -> TextComparison {
    let background = scene.background;
    let ink = |image: &RgbaImage, x: u32, y: u32| -> f64 {
        image.pixel(x, y).map_or(0.0, |p| {
            let bg = [background.r, background.g, background.b];
            (0..3).map(|i| f64::from(bg[i].abs_diff(p[i]))).sum()
        })
    };
    let mut comparison = TextComparison {
        glyphs: 0,
        faint: Vec::new(),
        max_difference: 0,
    };
    for item in &scene.items {
        let Item::Text { text, .. } = item else {
            continue;
        };
        for (c, b) in glyph_boxes(item) {
            let (x0, y0) = (b[0].floor().max(0.0) as u32, b[1].floor().max(0.0) as u32);
            let (x1, y1) = (b[2].ceil() as u32, b[3].ceil() as u32);
            let (mut theirs, mut ours) = (0.0, 0.0);
            for y in y0..=y1.min(scene.height_px - 1) {
                for x in x0..=x1.min(scene.width_px - 1) {
                    theirs += ink(paused, x, y);
                    ours += ink(moving, x, y);
                    if let (Some(a), Some(p)) = (moving.pixel(x, y), paused.pixel(x, y)) {
                        let d = (0..4).map(|i| a[i].abs_diff(p[i])).max().unwrap_or(0);
                        comparison.max_difference = comparison.max_difference.max(d);
                    }
                }
            }
            comparison.glyphs += 1;
            if ours < 0.9 * theirs || theirs == 0.0 {
                comparison
                    .faint
                    .push(format!("{c:?} of {text:?}: {ours} against {theirs}"));
            }
        }
    }
    comparison
}

/// Draws each scene in turn on one kept target, then compares the last frame's text
/// with the same scene drawn whole; returns the share of the canvas redrawn, on
/// average over the frames after the first.
fn moving_against_paused(scenes: &[Scene]) -> f64 {
    let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    let samples = renderer.sample_count();
    let (device, queue) = renderer.device_and_queue();
    let mut target = IncrementalTarget::new(device, samples, FORMAT);
    let mut redrawn = 0.0;
    for (frame, scene) in scenes.iter().enumerate() {
        target.draw(device, queue, scene);
        let canvas = f64::from(scene.width_px) * f64::from(scene.height_px);
        if frame > 0 {
            redrawn += target.last_redraw().area_px as f64 / canvas;
        }
    }
    let Some(last) = scenes.last() else {
        panic!("no frames");
    };
    let moving = image(&renderer, &target);
    let paused = whole(&renderer, last, samples);
    let comparison = compare_text(last, &moving, &paused);
    assert!(comparison.glyphs > 300, "{comparison:?}");
    assert!(comparison.faint.is_empty(), "{:#?}", comparison.faint);
    assert!(comparison.max_difference <= 2, "{comparison:?}");
    // The whole picture too, not just its text.
    let differing = (moving
        .pixels
        .chunks_exact(4)
        .zip(paused.pixels.chunks_exact(4)))
    .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| x.abs_diff(*y) > 2))
    .count();
    if differing > 0 {
        let w = moving.width as usize;
        let mut shown = 0;
        for (i, (a, b)) in moving
            .pixels
            .chunks_exact(4)
            .zip(paused.pixels.chunks_exact(4))
            .enumerate()
        {
            if a.iter().zip(b).any(|(x, y)| x.abs_diff(*y) > 2) && shown < 40 {
                shown += 1;
                println!("DIFF at {} {}: {:?} vs {:?}", i % w, i / w, a, b);
            }
        }
        println!("DIFF last redraw {:?}", target.last_redraw());
    }
    assert_eq!(differing, 0, "pixels that differ by more than 2 of 255");

    // The comparison sees glyphs that are not drawn: the same instant with every other
    // label left out.
    let mut labels = 0;
    let mut sparse = last.clone();
    sparse.items.retain(|item| {
        labels += usize::from(matches!(item, Item::Text { .. }));
        !matches!(item, Item::Text { .. }) || labels % 2 == 0
    });
    let lacking = whole(&renderer, &sparse, samples);
    let missing = compare_text(last, &lacking, &paused);
    assert!(
        missing.max_difference > 100 && missing.faint.len() > comparison.glyphs / 4,
        "{missing:?}"
    );
    redrawn / (scenes.len() - 1) as f64
}

fn playback_scenes(step_s: f64, frames: usize) -> Vec<Scene> {
    let ship = tanker();
    let setup = RunSetup::new(
        &ship,
        Condition::Csrs,
        Maneuver::parse("zigzag:20/20").unwrap_or_else(|e| panic!("{e}")),
    );
    let run = simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"));
    let labelled = LabelledRun::new("tanker", &run);
    (0..frames)
        .map(|frame| {
            let options = PlaybackOptions::at(300.0 + step_s * frame as f64);
            let shown: Vec<Figure> = figures(&ship, &labelled, None, &options);
            layout_row_scaled(&shown, PLOT_PX[0], PLOT_PX[1], Some(1.0)).scene
        })
        .collect()
}

#[test]
fn a_playing_playback_draws_the_text_of_the_paused_frame() {
    // x10 and x60 at 60 frames a second.
    for step_s in [10.0 / 60.0, 1.0] {
        let redrawn = moving_against_paused(&playback_scenes(step_s, 12));
        println!("playback at {step_s:.3} s a frame: {redrawn:.2} of the canvas redrawn");
        assert!(redrawn < 0.6, "{redrawn}");
    }
}

#[test]
fn a_running_live_session_draws_the_text_of_the_paused_frame() {
    let ship = tanker();
    let speed = ship.approach_speed_m_s;
    let mut live = LiveRun::start(
        ship,
        crate::model::environment::Environment::CALM_DEEP,
        Condition::Csrs,
        speed,
        telegraph(&tanker_file()),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    live.order_helm_deg(-35.0);
    live.paused = false;
    for warp in [1.0, 60.0] {
        live.warp = warp;
        let mut scenes = Vec::new();
        for _ in 0..10 {
            live.advance_wall(1.0 / 60.0)
                .unwrap_or_else(|e| panic!("{e}"));
            let prediction = live.prediction(180.0).unwrap_or_default();
            let scale = session_scale(&live, &prediction);
            let figure = live_figure(
                &live,
                &prediction,
                180.0,
                &scale,
                &LiveChartOptions::default(),
            );
            scenes.push(layout_scaled(&figure, PLOT_PX[0], PLOT_PX[1], Some(1.0)).scene);
        }
        let redrawn = moving_against_paused(&scenes);
        println!("live at x{warp}: {redrawn:.2} of the canvas redrawn");
    }
}

fn line(x: f64, color: Color) -> Item {
    Item::Stroke {
        points: vec![[x, 10.0], [x + 30.0, 90.0]],
        closed: false,
        color,
        width_px: 1.5,
        dash: Dash::Solid,
    }
}

#[test]
fn a_line_moving_under_a_translucent_label_redraws_only_its_tiles() {
    let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    let (device, queue) = renderer.device_and_queue();
    let mut target = IncrementalTarget::new(device, renderer.sample_count(), FORMAT);
    let label = Item::Text {
        text: "predicted 13.0 kn".into(),
        position: [20.0, 60.0],
        size_px: 13.0,
        anchor: Anchor::Start,
        rotation_deg: 0.0,
        color: Color::BLACK.with_alpha(200),
    };
    let scene = |x: f64| Scene {
        width_px: 320,
        height_px: 100,
        background: Color::WHITE,
        items: vec![
            line(x, Color::series(0)),
            label.clone(),
            line(250.0, Color::GRID),
        ],
    };
    for x in [10.0, 30.0, 50.0, 70.0] {
        target.draw(device, queue, &scene(x));
    }
    let redraw = target.last_redraw();
    assert!(!redraw.full && redraw.rects >= 1, "{redraw:?}");
    assert!(redraw.area_px < 320 * 100 / 2, "{redraw:?}");
    assert_eq!(
        image(&renderer, &target),
        whole(&renderer, &scene(70.0), renderer.sample_count())
    );
    // The same scene again redraws nothing.
    target.draw(device, queue, &scene(70.0));
    assert_eq!(target.last_redraw().rects, 0);
}

#[test]
fn the_kept_picture_resolves_its_samples_as_an_export_does() {
    // The shown picture is resolved by a shader, rectangle by rectangle, and drawn
    // with opaque items unblended; an export's is resolved by its render pass and
    // blends every item. The pixels are the same.
    let mut renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    let samples = renderer.sample_count();
    let scenes = playback_scenes(1.0, 1);
    let scene = &scenes[0];
    let kept = whole(&renderer, scene, samples);
    let export = renderer
        .render(&crate::plot::tessellate::tessellate(scene))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((kept.width, kept.height), (export.width, export.height));
    let differing = (kept.pixels.iter().zip(&export.pixels))
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "channels that differ from the export's");
}
