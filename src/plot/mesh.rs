//! The tessellated form of a figure: coloured triangles in pixel coordinates, ready for
//! the GPU, and over them its text, as quads of glyph bitmaps on whole pixels.

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};

use super::glyphs::GlyphBitmap;

/// One vertex: position in pixels (origin top left, y down), a straight-alpha colour
/// in sRGB gamma space (blended as egui and SVG viewers do), and for a glyph's quad the
/// texel of its coverage bitmap (negative for a plain triangle).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    pub position_px: [f32; 2],
    pub color: [f32; 4],
    pub texel: [f32; 2],
}

impl Vertex {
    /// A vertex of a plain triangle, its colour not modulated by any glyph.
    pub const fn solid(position_px: [f32; 2], color: [f32; 4]) -> Self {
        Self {
            position_px,
            color,
            texel: [-1.0, -1.0],
        }
    }
}

/// A glyph drawn as the four vertices from `first_vertex` (two triangles), whose texels
/// run over `bitmap` from (0, 0): the renderer moves them to where it keeps the bitmap.
#[derive(Debug, Clone, PartialEq)]
pub struct GlyphQuad {
    pub first_vertex: u32,
    pub bitmap: Arc<GlyphBitmap>,
}

/// Triangles (three indices each) over `vertices`, for a canvas of the given size.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub width_px: u32,
    pub height_px: u32,
    pub background: [f32; 4],
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
    /// The glyphs among the vertices.
    pub glyphs: Vec<GlyphQuad>,
    /// How many of the last `indices` are the glyphs' quads: text is drawn over every
    /// shape, and over the anti-aliased picture once it is resolved (one sample a
    /// pixel is all a quad on whole pixels needs).
    pub text_index_count: u32,
    /// Shapes the tessellator rejected (a degenerate dash, a glyph lyon cannot fill):
    /// drawn as nothing, with no partial triangles left behind.
    pub skipped_shapes: usize,
}

impl Mesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// A canvas covered by one rectangle (two triangles) of `background`: for drawing
    /// where there is no clear to paint the background, as in a shared render pass.
    pub fn filled(width_px: u32, height_px: u32, background: [f32; 4]) -> Self {
        let (w, h) = (width_px as f32, height_px as f32);
        let corner = |x, y| Vertex::solid([x, y], background);
        Self {
            width_px,
            height_px,
            background,
            vertices: vec![
                corner(0.0, 0.0),
                corner(w, 0.0),
                corner(w, h),
                corner(0.0, h),
            ],
            indices: vec![0, 1, 2, 0, 2, 3],
            glyphs: Vec::new(),
            text_index_count: 0,
            skipped_shapes: 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_filled_canvas_is_two_triangles_covering_it() {
        let grey = [0.2, 0.2, 0.2, 1.0];
        let mesh = Mesh::filled(30, 20, grey);
        assert_eq!(mesh.triangle_count(), 2);
        let area: f32 = mesh
            .indices
            .chunks(3)
            .map(|t| {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.vertices[i as usize].position_px);
                ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])).abs() / 2.0
            })
            .sum();
        assert_eq!(area, 600.0);
        assert!(mesh.vertices.iter().all(|v| v.color == grey));
        assert_eq!(mesh.background, grey);
    }
}
