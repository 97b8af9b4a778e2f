//! Tessellation with lyon: strokes (with dashes split first), fills and glyph outlines
//! of a [`Scene`] become one triangle [`Mesh`].

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use lyon::math::point;
use lyon::path::Path;
use lyon::tessellation::{
    BuffersBuilder, FillOptions, FillRule, FillTessellator, FillVertex, LineCap, LineJoin,
    StrokeOptions, StrokeTessellator, StrokeVertex, TessellationResult, VertexBuffers,
};

use super::color::Color;
use super::dash::{dash_lengths_px, split_dashes};
use super::figure::Dash;
use super::font::{Font, PathOp, TextPlacement, font};
use super::mesh::{Mesh, Vertex};
use super::scene::{Item, Scene};

/// Curve flattening tolerance in pixels (glyph outlines, round joins and caps): below
/// what the eye or the rasterizer resolves. Every frame, moving or not, and every
/// export is flattened to it.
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

/// A glyph filled at one size, in pixels from its pen origin (unrotated).
struct GlyphMesh {
    positions: Vec<[f32; 2]>,
    indices: Vec<u32>,
}

/// Glyphs already filled, by glyph and size: a figure's text is the same few
/// characters at a few sizes (tick labels above all), so each is filled once.
type GlyphCache = HashMap<(u16, u64), Arc<GlyphMesh>>;

/// Enough for several fonts sizes of every glyph a figure uses; past it the cache
/// starts again rather than grow without bound.
const GLYPH_CACHE_MAX: usize = 4096;

fn glyph_cache() -> &'static Mutex<GlyphCache> {
    static CACHE: OnceLock<Mutex<GlyphCache>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

fn glyph_path(font: &Font, glyph: u16, size_px: f64) -> Path {
    let mut builder = Path::builder();
    let mut open = false;
    let p = |q: [f64; 2]| point(q[0] as f32, q[1] as f32);
    font.glyph_outline(glyph, size_px, &mut |op| match op {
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
    });
    if open {
        builder.end(true);
    }
    builder.build()
}

fn glyph_mesh(
    font: &Font,
    filler: &mut FillTessellator,
    glyph: u16,
    size_px: f64,
) -> Arc<GlyphMesh> {
    let key = (glyph, size_px.to_bits());
    if let Ok(cache) = glyph_cache().lock()
        && let Some(mesh) = cache.get(&key)
    {
        return Arc::clone(mesh);
    }
    let mut buffers: VertexBuffers<[f32; 2], u32> = VertexBuffers::new();
    // TrueType outlines wind their holes the other way: non-zero fill.
    let options = FillOptions::tolerance(TOLERANCE_PX).with_fill_rule(FillRule::NonZero);
    let mut sink = BuffersBuilder::new(&mut buffers, |v: FillVertex| v.position().to_array());
    let path = glyph_path(font, glyph, size_px);
    if filler.tessellate_path(&path, &options, &mut sink).is_err() {
        // A glyph lyon cannot fill shows as a gap, not as a stray partial outline.
        buffers.vertices.clear();
        buffers.indices.clear();
    }
    let mesh = Arc::new(GlyphMesh {
        positions: buffers.vertices,
        indices: buffers.indices,
    });
    if let Ok(mut cache) = glyph_cache().lock() {
        if cache.len() >= GLYPH_CACHE_MAX {
            cache.clear();
        }
        cache.insert(key, Arc::clone(&mesh));
    }
    mesh
}

/// Fills placed text from the glyph cache: each glyph's triangles, rotated and moved
/// to its place.
fn fill_text(
    filler: &mut FillTessellator,
    buffers: &mut VertexBuffers<Vertex, u32>,
    font: &Font,
    placement: &TextPlacement,
    size_px: f64,
    color: Color,
) {
    let rgba = color.to_f32();
    for &(glyph, origin) in &placement.glyphs {
        let mesh = glyph_mesh(font, filler, glyph, size_px);
        let Ok(base) = u32::try_from(buffers.vertices.len()) else {
            return;
        };
        buffers.vertices.extend(mesh.positions.iter().map(|p| {
            let at = placement.map(origin, [f64::from(p[0]), f64::from(p[1])]);
            Vertex {
                position_px: [at[0] as f32, at[1] as f32],
                color: rgba,
            }
        }));
        buffers
            .indices
            .extend(mesh.indices.iter().map(|i| i.saturating_add(base)));
    }
}

/// Tessellates every item of `scene` in order (later items draw on top).
pub fn tessellate(scene: &Scene) -> Mesh {
    let mut tessellator = Tessellator::default();
    let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
    let skipped_shapes = (scene.items.iter())
        .map(|item| tessellator.item_into(item, &mut buffers))
        .sum();
    Mesh {
        width_px: scene.width_px,
        height_px: scene.height_px,
        background: scene.background.to_f32(),
        vertices: buffers.vertices,
        indices: buffers.indices,
        skipped_shapes,
    }
}

/// One item's triangles, with indices into its own vertices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ItemMesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
    /// 1 when the tessellator rejected the shape (drawn as nothing).
    pub skipped_shapes: usize,
}

/// lyon's stroke and fill tessellators, kept from item to item.
#[derive(Default)]
pub struct Tessellator {
    stroker: StrokeTessellator,
    filler: FillTessellator,
}

impl Tessellator {
    /// The triangles of one item, as [`tessellate`] makes them in a scene.
    pub fn item(&mut self, item: &Item) -> ItemMesh {
        let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
        let skipped_shapes = self.item_into(item, &mut buffers);
        ItemMesh {
            vertices: buffers.vertices,
            indices: buffers.indices,
            skipped_shapes,
        }
    }

    /// Appends `item`'s triangles to `buffers`; the number of shapes skipped.
    fn item_into(&mut self, item: &Item, buffers: &mut VertexBuffers<Vertex, u32>) -> usize {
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
                let mut skipped = 0;
                for piece in pieces {
                    let Some(path) = polyline_path(&piece, whole) else {
                        continue;
                    };
                    let drawn = without_partial_output(buffers, |buffers| {
                        let mut sink = BuffersBuilder::new(buffers, |v: StrokeVertex| Vertex {
                            position_px: v.position().to_array(),
                            color: rgba,
                        });
                        self.stroker.tessellate_path(&path, &options, &mut sink)
                    });
                    skipped += usize::from(drawn.is_err());
                }
                skipped
            }
            Item::Fill { points, color } => polyline_path(points, true).map_or(0, |path| {
                let drawn = fill(&mut self.filler, buffers, &path, *color, FillRule::EvenOdd);
                usize::from(drawn.is_err())
            }),
            Item::Text {
                text,
                position,
                size_px,
                anchor,
                rotation_deg,
                color,
            } => {
                if let Some(font) = font() {
                    let placement = font.place(text, *size_px, *position, *anchor, *rotation_deg);
                    fill_text(
                        &mut self.filler,
                        buffers,
                        font,
                        &placement,
                        *size_px,
                        *color,
                    );
                }
                0
            }
        }
    }
}

/// Runs one shape's tessellation into `buffers`. lyon may fail part-way through a
/// degenerate path; then the shape's partial triangles are taken out again, so that it
/// draws as nothing rather than as a fragment.
fn without_partial_output(
    buffers: &mut VertexBuffers<Vertex, u32>,
    tessellate: impl FnOnce(&mut VertexBuffers<Vertex, u32>) -> TessellationResult,
) -> TessellationResult {
    let (vertices, indices) = (buffers.vertices.len(), buffers.indices.len());
    let result = tessellate(buffers);
    if result.is_err() {
        buffers.vertices.truncate(vertices);
        buffers.indices.truncate(indices);
    }
    result
}

fn fill(
    filler: &mut FillTessellator,
    buffers: &mut VertexBuffers<Vertex, u32>,
    path: &Path,
    color: Color,
    rule: FillRule,
) -> TessellationResult {
    let rgba = color.to_f32();
    let options = FillOptions::tolerance(TOLERANCE_PX).with_fill_rule(rule);
    without_partial_output(buffers, |buffers| {
        let mut sink = BuffersBuilder::new(buffers, |v: FillVertex| Vertex {
            position_px: v.position().to_array(),
            color: rgba,
        });
        filler.tessellate_path(path, &options, &mut sink)
    })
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

    #[test]
    fn text_from_the_glyph_cache_keeps_its_ink_when_rotated_and_repeated() {
        let label = |rotation_deg: f64, position: [f64; 2]| Item::Text {
            text: "x0 (m) 1250".into(),
            position,
            size_px: 17.0,
            anchor: Anchor::Middle,
            rotation_deg,
            color: Color::BLACK,
        };
        let first = tessellate(&scene(vec![label(0.0, [50.0, 50.0])]));
        let again = tessellate(&scene(vec![label(0.0, [50.0, 50.0])]));
        assert_eq!(first, again);
        let turned = tessellate(&scene(vec![label(-90.0, [20.0, 60.0])]));
        let (a, b) = (triangle_area(&first), triangle_area(&turned));
        assert!(a > 20.0 && (a - b).abs() < 1e-3 * a, "{a} {b}");
        // Turned a quarter counter-clockwise about its anchor, the text runs up the
        // column x = 20 (its baseline there, its ink to the left of it).
        let xs = turned.vertices.iter().map(|v| f64::from(v.position_px[0]));
        let (min_x, max_x) = xs.fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
        assert!(min_x > 5.0 && max_x < 24.0, "{min_x} {max_x}");
        // Two copies of the text make twice the triangles of one.
        let twice = tessellate(&scene(vec![
            label(0.0, [50.0, 30.0]),
            label(0.0, [50.0, 70.0]),
        ]));
        assert_eq!(twice.triangle_count(), 2 * first.triangle_count());
    }

    #[test]
    fn an_item_alone_makes_its_triangles_in_the_scene() {
        let items = vec![
            line(Dash::LongDash),
            Item::Text {
                text: "Ideal fluid: X 59, Y -2009 kN".into(),
                position: [2.0, 50.0],
                size_px: 13.0,
                anchor: Anchor::Start,
                rotation_deg: 0.0,
                color: Color::BLACK,
            },
        ];
        let whole = tessellate(&scene(items.clone()));
        let mut tessellator = Tessellator::default();
        let (mut vertices, mut indices) = (Vec::new(), Vec::new());
        for item in &items {
            let one = tessellator.item(item);
            let base = vertices.len() as u32;
            vertices.extend(one.vertices);
            indices.extend(one.indices.iter().map(|i| i + base));
        }
        assert!(whole.triangle_count() > 100, "{}", whole.triangle_count());
        assert_eq!((whole.vertices, whole.indices), (vertices, indices));
    }
}
