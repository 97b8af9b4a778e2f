//! Offscreen snapshot tests: every figure rendered by the GPU (lavapipe or llvmpipe on
//! the CPU) and compared with its golden PNG under tests/snapshots.
//!
//! The comparison absorbs rasterizer differences (anti-aliased edges) but catches a
//! missing curve, a wrong colour or a shifted axis: both images are averaged over 2x2
//! blocks and the test fails if more than 0.2 % of the blocks differ by more than 40
//! in any channel. On failure the actual image and a difference image are written to
//! target/snapshots/. `QUADRANT_BLESS=1 cargo test --test snapshots` rewrites the goldens.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

mod common;

use std::path::{Path, PathBuf};

use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, ManeuverRun, RunSetup, simulate};
use quadrant::plot::figure::Figure;
use quadrant::plot::figures::playback::{PlaybackOptions, figures as playback_figures};
use quadrant::plot::figures::{FigureName, LabelledRun, build};
use quadrant::plot::layout::{layout, layout_row};
use quadrant::plot::offscreen::{OffscreenRenderer, RgbaImage};
use quadrant::plot::png_export::{decode_png, encode_png};
use quadrant::plot::tessellate::tessellate;

const SIZE: (u32, u32) = (900, 600);
const CHANNEL_TOLERANCE: i32 = 40;
const MAX_DIFFERENT_FRACTION: f64 = 0.002;

fn runs(specs: &[&str]) -> Vec<(String, ManeuverRun)> {
    let ship = common::tanker();
    specs
        .iter()
        .map(|spec| {
            let maneuver = Maneuver::parse(spec).unwrap();
            let run = simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, maneuver)).unwrap();
            (spec.to_string(), run)
        })
        .collect()
}

fn figure(name: FigureName, runs: &[(String, ManeuverRun)]) -> Figure {
    let labelled: Vec<LabelledRun> = runs
        .iter()
        .map(|(label, run)| LabelledRun::new(label.clone(), run))
        .collect();
    build(name, &common::tanker(), &labelled)
}

/// The mean of each 2x2 block.
fn downsample(image: &RgbaImage) -> Vec<[i32; 4]> {
    let (w, h) = (image.width / 2, image.height / 2);
    let mut out = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let mut sum = [0i32; 4];
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let i = (((2 * y + dy) * image.width + 2 * x + dx) * 4) as usize;
                for (total, value) in sum.iter_mut().zip(&image.pixels[i..i + 4]) {
                    *total += i32::from(*value);
                }
            }
            out.push(sum.map(|s| s / 4));
        }
    }
    out
}

fn snapshot_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots")
}

fn check(name: &str, figure: &Figure) {
    check_figures(name, std::slice::from_ref(figure), SIZE);
}

/// Figures side by side (one alone as [`check`] lays it out) at `size`.
fn check_figures(name: &str, figures: &[Figure], size: (u32, u32)) {
    let mut renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    let placed = match figures {
        [one] => layout(one, size.0, size.1),
        many => layout_row(many, size.0, size.1),
    };
    let mesh = tessellate(&placed.scene);
    let actual = renderer.render(&mesh).unwrap_or_else(|e| panic!("{e}"));
    let golden_path = snapshot_dir().join(format!("{name}.png"));
    if std::env::var_os("QUADRANT_BLESS").is_some() {
        std::fs::write(&golden_path, encode_png(&actual).unwrap()).unwrap();
        return;
    }
    let golden_bytes = std::fs::read(&golden_path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; run with QUADRANT_BLESS=1 to create it",
            golden_path.display()
        )
    });
    let golden = decode_png(&golden_bytes).unwrap();
    assert_eq!(
        (golden.width, golden.height),
        (actual.width, actual.height),
        "{name}: size"
    );
    let (a, g) = (downsample(&actual), downsample(&golden));
    let different: Vec<bool> = a
        .iter()
        .zip(&g)
        .map(|(p, q)| (0..4).any(|c| (p[c] - q[c]).abs() > CHANNEL_TOLERANCE))
        .collect();
    let fraction = different.iter().filter(|d| **d).count() as f64 / different.len() as f64;
    if fraction > MAX_DIFFERENT_FRACTION {
        let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/snapshots");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(
            out.join(format!("{name}.actual.png")),
            encode_png(&actual).unwrap(),
        )
        .unwrap();
        // Difference image: red where blocks differ, the golden faded elsewhere.
        let (w, h) = (actual.width / 2, actual.height / 2);
        let pixels = g
            .iter()
            .zip(&different)
            .flat_map(|(q, d)| {
                if *d {
                    [255, 0, 0, 255]
                } else {
                    [
                        q[0] as u8 / 3 + 170,
                        q[1] as u8 / 3 + 170,
                        q[2] as u8 / 3 + 170,
                        255,
                    ]
                }
            })
            .collect();
        let diff = RgbaImage {
            width: w,
            height: h,
            pixels,
        };
        std::fs::write(
            out.join(format!("{name}.diff.png")),
            encode_png(&diff).unwrap(),
        )
        .unwrap();
        panic!(
            "{name}: {:.3} % of the image differs from {} (limit {:.1} %); see {}",
            100.0 * fraction,
            golden_path.display(),
            100.0 * MAX_DIFFERENT_FRACTION,
            out.display()
        );
    }
}

#[test]
fn hull_force_figures() {
    for (name, figure_name) in [
        ("fig5", FigureName::Fig5),
        ("fig6", FigureName::Fig6),
        ("fig7", FigureName::Fig7),
    ] {
        check(name, &figure(figure_name, &[]));
    }
}

#[test]
fn cross_flow_and_propulsion_figures() {
    for (name, figure_name) in [
        ("fig8", FigureName::Fig8),
        ("fig9", FigureName::Fig9),
        ("fig10", FigureName::Fig10),
    ] {
        check(name, &figure(figure_name, &[]));
    }
}

#[test]
fn trajectory_of_crashbacks_and_turn() {
    let runs = runs(&["crashback:0", "crashback:-35", "turning:-35"]);
    check("trajectory", &figure(FigureName::Trajectory, &runs));
}

#[test]
fn time_histories_of_two_zigzags() {
    let runs = runs(&["zigzag:20/20", "zigzag:10/10"]);
    check("timeseries", &figure(FigureName::Timeseries, &runs));
}

#[test]
fn force_history_of_the_zigzag() {
    let runs = runs(&["zigzag:20/20"]);
    check("force_history", &figure(FigureName::ForceHistory, &runs));
}

#[test]
fn playback_of_the_zigzag_at_120_s() {
    let runs = runs(&["zigzag:20/20"]);
    let run = LabelledRun::new(runs[0].0.clone(), &runs[0].1);
    let figures = playback_figures(&common::tanker(), &run, None, &PlaybackOptions::at(120.0));
    assert_eq!(figures.len(), 2);
    check_figures("playback_zigzag_120s", &figures, (1280, 800));
}

#[test]
fn the_comparison_catches_a_missing_curve() {
    // Drop the total curve from Fig. 5: the snapshot must fail. (Not while blessing,
    // which would write the broken figure as the golden.)
    if std::env::var_os("QUADRANT_BLESS").is_some() {
        return;
    }
    let mut broken = figure(FigureName::Fig5, &[]);
    for panel in &mut broken.panels {
        panel
            .series
            .retain(|s| !s.label.to_lowercase().contains("total"));
    }
    let result = std::panic::catch_unwind(|| check("fig5", &broken));
    assert!(
        result.is_err(),
        "a figure without its total curve passed the snapshot"
    );
}
