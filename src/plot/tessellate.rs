//! Tessellation with lyon: strokes (with dashes split first), fills and glyph outlines
//! of a [`Scene`] become one triangle [`Mesh`].

use lyon::math::point;
use lyon::path::Path;
use lyon::tessellation::{
    BuffersBuilder, FillOptions, FillRule, FillTessellator, FillVertex, LineCap, LineJoin,
    StrokeOptions, StrokeTessellator, StrokeVertex, VertexBuffers,
};

use super::color::Color;
use super::dash::{dash_lengths_px, split_dashes};
use super::figure::Dash;
use super::font::{PathOp, font};
use super::mesh::{Mesh, Vertex};
use super::scene::{Item, Scene};

/// Curve flattening tolerance in pixels: below what the eye or the rasterizer resolves.
const TOLERANCE_PX: f32 = 0.05;

fn polyline_path(points: &[[f64; 2]], closed: bool) -> Option<Path> {
    let (first, rest) = points.split_first()?;
    let mut builder = Path::builder();
    builder.begin(point(first[0] as f32, first[1] as f32));
    for p in rest {
        builder.line_to(point(p[0] as f32, p[1] as f32));
    }
    builder.end(closed);
    Some(builder.build())
}

fn text_path(
    text: &str,
    size_px: f64,
    position: [f64; 2],
    anchor: super::scene::Anchor,
    rotation_deg: f64,
) -> Path {
    let mut builder = Path::builder();
    let mut open = false;
    let p = |q: [f64; 2]| point(q[0] as f32, q[1] as f32);
    if let Some(font) = font() {
        font.outline(
            text,
            size_px,
            position,
            anchor,
            rotation_deg,
            &mut |op| match op {
                PathOp::MoveTo(a) => {
                    if open {
                        builder.end(true);
                    }
                    builder.begin(p(a));
                    open = true;
                }
                PathOp::LineTo(a) if open => {
                    builder.line_to(p(a));
                }
                PathOp::QuadTo(c, a) if open => {
                    builder.quadratic_bezier_to(p(c), p(a));
                }
                PathOp::CubicTo(c1, c2, a) if open => {
                    builder.cubic_bezier_to(p(c1), p(c2), p(a));
                }
                PathOp::Close if open => {
                    builder.end(true);
                    open = false;
                }
                _ => {}
            },
        );
    }
    if open {
        builder.end(true);
    }
    builder.build()
}

/// Tessellates every item of `scene` in order (later items draw on top).
pub fn tessellate(scene: &Scene) -> Mesh {
    let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
    let mut stroker = StrokeTessellator::new();
    let mut filler = FillTessellator::new();
    for item in &scene.items {
        match item {
            Item::Stroke {
                points,
                closed,
                color,
                width_px,
                dash,
            } => {
                let rgba = color.to_f32();
                let lengths = dash_lengths_px(dash.pattern(), *width_px);
                let pieces = if lengths.is_empty() {
                    vec![points.clone()]
                } else {
                    let mut ring = points.clone();
                    if *closed {
                        ring.extend(points.first().copied());
                    }
                    split_dashes(&ring, &lengths)
                };
                let whole = lengths.is_empty() && *closed;
                let cap = if *dash == Dash::Dotted {
                    LineCap::Round
                } else {
                    LineCap::Butt
                };
                let options = StrokeOptions::tolerance(TOLERANCE_PX)
                    .with_line_width(*width_px as f32)
                    .with_line_join(LineJoin::Round)
                    .with_line_cap(cap);
                for piece in pieces {
                    let Some(path) = polyline_path(&piece, whole) else {
                        continue;
                    };
                    let mut sink = BuffersBuilder::new(&mut buffers, |v: StrokeVertex| Vertex {
                        position_px: v.position().to_array(),
                        color: rgba,
                    });
                    // A degenerate piece only draws nothing.
                    let _ = stroker.tessellate_path(&path, &options, &mut sink);
                }
            }
            Item::Fill { points, color } => {
                if let Some(path) = polyline_path(points, true) {
                    fill(&mut filler, &mut buffers, &path, *color, FillRule::EvenOdd);
                }
            }
            Item::Text {
                text,
                position,
                size_px,
                anchor,
                rotation_deg,
                color,
            } => {
                let path = text_path(text, *size_px, *position, *anchor, *rotation_deg);
                // TrueType outlines wind their holes the other way: non-zero fill.
                fill(&mut filler, &mut buffers, &path, *color, FillRule::NonZero);
            }
        }
    }
    Mesh {
        width_px: scene.width_px,
        height_px: scene.height_px,
        background: scene.background.to_f32(),
        vertices: buffers.vertices,
        indices: buffers.indices,
    }
}

fn fill(
    filler: &mut FillTessellator,
    buffers: &mut VertexBuffers<Vertex, u32>,
    path: &Path,
    color: Color,
    rule: FillRule,
) {
    let rgba = color.to_f32();
    let options = FillOptions::tolerance(TOLERANCE_PX).with_fill_rule(rule);
    let mut sink = BuffersBuilder::new(buffers, |v: FillVertex| Vertex {
        position_px: v.position().to_array(),
        color: rgba,
    });
    let _ = filler.tessellate_path(path, &options, &mut sink);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::scene::Anchor;

    fn scene(items: Vec<Item>) -> Scene {
        Scene {
            width_px: 100,
            height_px: 100,
            background: Color::WHITE,
            items,
        }
    }

    fn triangle_area(mesh: &Mesh) -> f64 {
        mesh.indices
            .chunks(3)
            .map(|t| {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.vertices[i as usize].position_px);
                0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])).abs() as f64
            })
            .sum()
    }

    fn line(dash: Dash) -> Item {
        Item::Stroke {
            points: vec![[0.0, 50.0], [100.0, 50.0]],
            closed: false,
            color: Color::BLACK,
            width_px: 2.0,
            dash,
        }
    }

    #[test]
    fn a_stroke_covers_length_times_width() {
        let mesh = tessellate(&scene(vec![line(Dash::Solid)]));
        assert!(
            (triangle_area(&mesh) - 200.0).abs() < 1e-3,
            "{}",
            triangle_area(&mesh)
        );
    }

    #[test]
    fn dashes_cover_their_on_fraction() {
        // Long dash at 2 px: 18 px on, 8 px off, so 0-18, 26-44, 52-70 and 78-96 are on.
        let mesh = tessellate(&scene(vec![line(Dash::LongDash)]));
        assert!(
            (triangle_area(&mesh) - 144.0).abs() < 1e-3,
            "{}",
            triangle_area(&mesh)
        );
    }

    #[test]
    fn fills_and_text_make_triangles() {
        let square = Item::Fill {
            points: vec![[10.0, 10.0], [30.0, 10.0], [30.0, 30.0], [10.0, 30.0]],
            color: Color::series(1),
        };
        let mesh = tessellate(&scene(vec![square]));
        assert!((triangle_area(&mesh) - 400.0).abs() < 1e-3);
        let label = Item::Text {
            text: "o".into(),
            position: [10.0, 50.0],
            size_px: 40.0,
            anchor: Anchor::Start,
            rotation_deg: 0.0,
            color: Color::BLACK,
        };
        let mesh = tessellate(&scene(vec![label]));
        // An "o" is a ring: far less ink than its bounding box, but some.
        let area = triangle_area(&mesh);
        assert!(area > 50.0 && area < 0.6 * 20.0 * 20.0, "{area}");
        assert!(
            mesh.vertices
                .iter()
                .all(|v| v.color == [0.0, 0.0, 0.0, 1.0])
        );
    }
}
