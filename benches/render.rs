//! Offscreen render plus readback of a 1200x800 figure holding a 100,000-point line, the
//! size of a long simulation's track plot: the whole path (layout, simplification,
//! tessellation, GPU, readback) and, for comparison, the GPU alone on an unsimplified
//! mesh of 100,000 quads. On a machine without a GPU this measures the software adapter
//! (lavapipe). Run: cargo bench --bench render

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::plot::color::Color;
use quadrant::plot::figure::{Axis, Figure, LineStyle, Panel, Series};
use quadrant::plot::layout::layout;
use quadrant::plot::mesh::{Mesh, Vertex};
use quadrant::plot::offscreen::OffscreenRenderer;
use quadrant::plot::tessellate::tessellate;

const WIDTH: u32 = 1200;
const HEIGHT: u32 = 800;
const POINTS: usize = 100_000;
const LINE_WIDTH_PX: f32 = 2.0;

/// A sine wave of 20 periods across the canvas, each segment a 2 px quad of two
/// triangles, as a line tessellator produces (without joins).
fn line_mesh() -> Mesh {
    let color = [0.0, 114.0 / 255.0, 178.0 / 255.0, 1.0];
    let points: Vec<[f32; 2]> = (0..POINTS)
        .map(|i| {
            let t = i as f32 / (POINTS - 1) as f32;
            let phase = t * 20.0 * std::f32::consts::TAU;
            [t * WIDTH as f32, HEIGHT as f32 * (0.5 - 0.4 * phase.sin())]
        })
        .collect();
    let mut mesh = Mesh {
        skipped_shapes: 0,
        width_px: WIDTH,
        height_px: HEIGHT,
        background: [1.0; 4],
        vertices: Vec::with_capacity(4 * (POINTS - 1)),
        indices: Vec::with_capacity(6 * (POINTS - 1)),
        glyphs: Vec::new(),
        text_index_count: 0,
    };
    for pair in points.windows(2) {
        let ([x0, y0], [x1, y1]) = (pair[0], pair[1]);
        let length = (x1 - x0).hypot(y1 - y0).max(f32::EPSILON);
        let half = LINE_WIDTH_PX / 2.0;
        let (nx, ny) = (-(y1 - y0) / length * half, (x1 - x0) / length * half);
        let base = mesh.vertices.len() as u32;
        for position_px in [
            [x0 + nx, y0 + ny],
            [x0 - nx, y0 - ny],
            [x1 + nx, y1 + ny],
            [x1 - nx, y1 - ny],
        ] {
            mesh.vertices.push(Vertex::solid(position_px, color));
        }
        mesh.indices.extend([0, 1, 2, 2, 1, 3].map(|i| base + i));
    }
    mesh
}

/// The same sine as a figure: one panel with axes, ticks, labels and a legend.
fn line_figure() -> Figure {
    let points = (0..POINTS)
        .map(|i| {
            let t = i as f64 / (POINTS - 1) as f64;
            [600.0 * t, (t * 20.0 * std::f64::consts::TAU).sin()]
        })
        .collect();
    let mut panel = Panel::new("100 000 points", Axis::new("t (s)"), Axis::new("r (deg/s)"));
    panel.series.push(Series {
        label: "sine".into(),
        points,
        style: LineStyle::solid(Color::series(0)),
    });
    Figure::new("", 1, vec![panel])
}

fn render(c: &mut Criterion) {
    let mut renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
    eprintln!("adapter: {}", renderer.adapter_info());
    let mesh = line_mesh();
    let empty = Mesh {
        skipped_shapes: 0,
        vertices: Vec::new(),
        indices: Vec::new(),
        ..mesh.clone()
    };
    // A failed render would time the error path: check one first.
    let image = renderer.render(&mesh).unwrap_or_else(|e| panic!("{e}"));
    let drawn = image.pixels.chunks_exact(4).filter(|p| p[0] < 128).count();
    assert!(drawn > 10_000, "only {drawn} line pixels drawn");

    let mut group = c.benchmark_group("offscreen");
    group.sample_size(20);
    let figure = line_figure();
    group.bench_function("figure_1200x800_100k_line_vertices", |b| {
        b.iter(|| {
            let scene = layout(black_box(&figure), WIDTH, HEIGHT).scene;
            black_box(renderer.render(&tessellate(&scene)))
        })
    });
    group.bench_function("render_1200x800_line_100k_points", |b| {
        b.iter(|| black_box(renderer.render(black_box(&mesh))))
    });
    // The same figure with nothing drawn: clear, resolve and readback alone.
    group.bench_function("render_1200x800_empty", |b| {
        b.iter(|| black_box(renderer.render(black_box(&empty))))
    });
    group.finish();
}

criterion_group!(benches, render);
criterion_main!(benches);
