//! Tessellation with lyon: strokes (with dashes split first) and fills of a [`Scene`]
//! become one triangle [`Mesh`], its text a quad per glyph ([`super::glyphs`]).

use lyon::math::point;
use lyon::path::Path;
use lyon::tessellation::{
    BuffersBuilder, FillOptions, FillRule, FillTessellator, FillVertex, LineCap, LineJoin,
    StrokeOptions, StrokeTessellator, StrokeVertex, TessellationResult, VertexBuffers,
};

use super::color::Color;
use super::dash::{dash_lengths_px, split_dashes};
use super::figure::Dash;
use super::font::{Font, TextPlacement, font};
use super::glyphs;
use super::mesh::{GlyphQuad, Mesh, Vertex};
use super::scene::{Item, Scene};

/// Curve flattening tolerance in pixels (round joins and caps): below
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

/// Places text as one quad per glyph over whole pixels, each showing its coverage
/// bitmap ([`super::glyphs`]) in the text's colour.
fn text_quads(
    buffers: &mut VertexBuffers<Vertex, u32>,
    glyphs: &mut Vec<GlyphQuad>,
    font: &Font,
    placement: &TextPlacement,
    size_px: f64,
    color: Color,
) {
    let rgba = color.to_f32();
    for &(glyph, origin) in &placement.glyphs {
        let Some(placed) =
            glyphs::place(font, glyph, size_px, (placement.cos, placement.sin), origin)
        else {
            continue;
        };
        let Ok(base) = u32::try_from(buffers.vertices.len()) else {
            return;
        };
        let [x0, y0] = placed.top_left_px.map(|v| v as f32);
        let (w, h) = (placed.bitmap.width as f32, placed.bitmap.height as f32);
        buffers
            .vertices
            .extend([[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]].map(|t| Vertex {
                position_px: [x0 + t[0], y0 + t[1]],
                color: rgba,
                texel: t,
            }));
        buffers.indices.extend([0, 1, 2, 0, 2, 3].map(|i| base + i));
        glyphs.push(GlyphQuad {
            first_vertex: base,
            bitmap: placed.bitmap,
        });
    }
}

/// Tessellates every item of `scene` in order (later items draw on top), text over
/// every shape.
pub fn tessellate(scene: &Scene) -> Mesh {
    let mut tessellator = Tessellator::default();
    let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
    let mut glyphs = Vec::new();
    let mut skipped_shapes = 0;
    // Shapes in the scene's order, then the text in its order (see Mesh::text_index_count).
    let mut text: VertexBuffers<Vertex, u32> = VertexBuffers::new();
    for item in &scene.items {
        match item {
            Item::Text { .. } => {
                tessellator.item_into(item, &mut text, &mut glyphs);
            }
            _ => skipped_shapes += tessellator.item_into(item, &mut buffers, &mut glyphs),
        }
    }
    let (shape_vertices, text_index_count) = (buffers.vertices.len(), text.indices.len());
    let base = u32::try_from(shape_vertices).unwrap_or(u32::MAX);
    for quad in &mut glyphs {
        quad.first_vertex = quad.first_vertex.saturating_add(base);
    }
    buffers.vertices.extend(text.vertices);
    (buffers.indices).extend(text.indices.iter().map(|i| i.saturating_add(base)));
    Mesh {
        width_px: scene.width_px,
        height_px: scene.height_px,
        background: scene.background.to_f32(),
        vertices: buffers.vertices,
        indices: buffers.indices,
        glyphs,
        text_index_count: u32::try_from(text_index_count).unwrap_or(0),
        skipped_shapes,
    }
}

/// One item's triangles, with indices into its own vertices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ItemMesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
    /// The glyphs among the vertices.
    pub glyphs: Vec<GlyphQuad>,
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
        let mut glyphs = Vec::new();
        let skipped_shapes = self.item_into(item, &mut buffers, &mut glyphs);
        ItemMesh {
            vertices: buffers.vertices,
            indices: buffers.indices,
            glyphs,
            skipped_shapes,
        }
    }

    /// Appends `item`'s triangles to `buffers` (its glyphs also to `glyphs`); the
    /// number of shapes skipped.
    fn item_into(
        &mut self,
        item: &Item,
        buffers: &mut VertexBuffers<Vertex, u32>,
        glyphs: &mut Vec<GlyphQuad>,
    ) -> usize {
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
                        let mut sink = BuffersBuilder::new(buffers, |v: StrokeVertex| {
                            Vertex::solid(v.position().to_array(), rgba)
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
                    text_quads(buffers, glyphs, font, &placement, *size_px, *color);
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
        let mut sink = BuffersBuilder::new(buffers, |v: FillVertex| {
            Vertex::solid(v.position().to_array(), rgba)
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

    /// The ink of a mesh's text: its glyphs' coverage summed, in pixels.
    fn ink(mesh: &Mesh) -> f64 {
        (mesh.glyphs.iter())
            .flat_map(|g| g.bitmap.coverage.iter())
            .map(|&c| f64::from(c) / 255.0)
            .sum()
    }

    #[test]
    fn fills_make_triangles_and_text_a_quad_per_glyph() {
        let square = Item::Fill {
            points: vec![[10.0, 10.0], [30.0, 10.0], [30.0, 30.0], [10.0, 30.0]],
            color: Color::series(1),
        };
        let mesh = tessellate(&scene(vec![square]));
        assert!((triangle_area(&mesh) - 400.0).abs() < 1e-3);
        assert!(mesh.glyphs.is_empty() && mesh.vertices.iter().all(|v| v.texel[0] < 0.0));
        let label = Item::Text {
            text: "o".into(),
            position: [10.0, 50.0],
            size_px: 40.0,
            anchor: Anchor::Start,
            rotation_deg: 0.0,
            color: Color::BLACK,
        };
        let mesh = tessellate(&scene(vec![label]));
        assert_eq!((mesh.triangle_count(), mesh.glyphs.len()), (2, 1));
        // The quad covers the glyph's bitmap on whole pixels, its texels from 0.
        let bitmap = &mesh.glyphs[0].bitmap;
        assert_eq!(
            triangle_area(&mesh),
            f64::from(bitmap.width * bitmap.height)
        );
        assert!(
            mesh.vertices
                .iter()
                .all(|v| v.position_px.map(f32::fract) == [0.0; 2])
        );
        assert_eq!(
            mesh.vertices[2].texel,
            [bitmap.width as f32, bitmap.height as f32]
        );
        // An "o" is a ring: far less ink than its bounding box, but some.
        let area = ink(&mesh);
        assert!(area > 50.0 && area < 0.6 * 20.0 * 20.0, "{area}");
        assert!(
            mesh.vertices
                .iter()
                .all(|v| v.color == [0.0, 0.0, 0.0, 1.0])
        );
    }

    #[test]
    fn text_keeps_its_ink_when_rotated_and_repeated() {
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
        // Nine glyphs with ink (the two spaces have none).
        assert_eq!(first.glyphs.len(), 9);
        let turned = tessellate(&scene(vec![label(-90.0, [20.0, 60.0])]));
        let (a, b) = (ink(&first), ink(&turned));
        assert!(a > 20.0 && (a - b).abs() < 1e-2 * a, "{a} {b}");
        // Turned a quarter counter-clockwise about its anchor, the text runs up the
        // column x = 20 (its baseline there, its ink to the left of it).
        let xs = turned.vertices.iter().map(|v| f64::from(v.position_px[0]));
        let (min_x, max_x) = xs.fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
        assert!(min_x > 5.0 && max_x <= 24.0, "{min_x} {max_x}");
        // Two copies of the text make twice the quads of one.
        let twice = tessellate(&scene(vec![
            label(0.0, [50.0, 30.0]),
            label(0.0, [50.0, 70.0]),
        ]));
        assert_eq!(twice.triangle_count(), 2 * first.triangle_count());
        assert_eq!(twice.glyphs.len(), 2 * first.glyphs.len());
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
        let (mut vertices, mut indices, mut glyphs) = (Vec::new(), Vec::new(), Vec::new());
        for item in &items {
            let one = tessellator.item(item);
            let base = vertices.len() as u32;
            vertices.extend(one.vertices);
            indices.extend(one.indices.iter().map(|i| i + base));
            glyphs.extend(one.glyphs.into_iter().map(|g| GlyphQuad {
                first_vertex: g.first_vertex + base,
                ..g
            }));
        }
        // 23 glyphs with ink (not the five spaces).
        assert_eq!(whole.glyphs.len(), 23);
        assert_eq!(
            (whole.vertices, whole.indices, whole.glyphs),
            (vertices, indices, glyphs)
        );
    }
}
