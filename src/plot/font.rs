//! Text's geometry: glyph outlines of the bundled Ubuntu Light face (shipped by
//! `epaint_default_fonts`, as egui uses it), laid out along a baseline; the layout
//! measures text with it and [`super::glyphs`] rasterizes its outlines.

use std::sync::OnceLock;

use ttf_parser::{Face, GlyphId, OutlineBuilder};

use super::scene::Anchor;

/// One step of a glyph outline, in pixels (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathOp {
    MoveTo([f64; 2]),
    LineTo([f64; 2]),
    QuadTo([f64; 2], [f64; 2]),
    CubicTo([f64; 2], [f64; 2], [f64; 2]),
    Close,
}

/// The font family SVG output names for the same face.
pub const SVG_FONT_FAMILY: &str = "Ubuntu, 'Ubuntu Light', 'DejaVu Sans', Arial, sans-serif";

pub struct Font {
    face: Face<'static>,
    units_per_em: f64,
}

/// The bundled face; None only if the font data failed to parse.
pub fn font() -> Option<&'static Font> {
    static FONT: OnceLock<Option<Font>> = OnceLock::new();
    FONT.get_or_init(|| {
        let face = Face::parse(epaint_default_fonts::UBUNTU_LIGHT, 0).ok()?;
        let units_per_em = f64::from(face.units_per_em());
        Some(Font { face, units_per_em })
    })
    .as_ref()
}

/// Maps font units of a glyph to pixels relative to its pen origin: scale, flip y.
struct Scale {
    px_per_unit: f64,
}

impl Scale {
    fn map(&self, x: f32, y: f32) -> [f64; 2] {
        [
            f64::from(x) * self.px_per_unit,
            -f64::from(y) * self.px_per_unit,
        ]
    }
}

struct Sink<'a> {
    scale: &'a Scale,
    out: &'a mut dyn FnMut(PathOp),
}

impl OutlineBuilder for Sink<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        (self.out)(PathOp::MoveTo(self.scale.map(x, y)));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        (self.out)(PathOp::LineTo(self.scale.map(x, y)));
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let s = self.scale;
        (self.out)(PathOp::QuadTo(s.map(x1, y1), s.map(x, y)));
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let s = self.scale;
        (self.out)(PathOp::CubicTo(s.map(x1, y1), s.map(x2, y2), s.map(x, y)));
    }
    fn close(&mut self) {
        (self.out)(PathOp::Close);
    }
}

/// Where the glyphs of a text go: each glyph with its pen origin in pixels, and the
/// text's rotation, which maps a glyph's own pixels `[x, y]` to
/// `origin + [x cos - y sin, x sin + y cos]`.
#[derive(Debug, Clone, PartialEq)]
pub struct TextPlacement {
    pub cos: f64,
    pub sin: f64,
    pub glyphs: Vec<(u16, [f64; 2])>,
}

impl TextPlacement {
    pub fn map(&self, origin: [f64; 2], local: [f64; 2]) -> [f64; 2] {
        [
            origin[0] + local[0] * self.cos - local[1] * self.sin,
            origin[1] + local[0] * self.sin + local[1] * self.cos,
        ]
    }
}

impl Font {
    fn glyph(&self, c: char) -> GlyphId {
        self.face
            .glyph_index(c)
            .or_else(|| self.face.glyph_index('?'))
            .unwrap_or(GlyphId(0))
    }

    fn advance_units(&self, glyph: GlyphId) -> f64 {
        f64::from(self.face.glyph_hor_advance(glyph).unwrap_or(0))
    }

    /// The width of `text` set at `size_px`.
    pub fn text_width(&self, text: &str, size_px: f64) -> f64 {
        let scale = size_px / self.units_per_em;
        text.chars()
            .map(|c| self.advance_units(self.glyph(c)) * scale)
            .sum()
    }

    /// Lays `text` out at `size_px` with its baseline anchored at `position`, rotated
    /// by `rotation_deg` clockwise (screen y points down).
    pub fn place(
        &self,
        text: &str,
        size_px: f64,
        position: [f64; 2],
        anchor: Anchor,
        rotation_deg: f64,
    ) -> TextPlacement {
        let scale = size_px / self.units_per_em;
        let width = self.text_width(text, size_px);
        let mut pen_x = match anchor {
            Anchor::Start => 0.0,
            Anchor::Middle => -0.5 * width,
            Anchor::End => -width,
        };
        let (sin, cos) = rotation_deg.to_radians().sin_cos();
        let mut placement = TextPlacement {
            cos,
            sin,
            glyphs: Vec::with_capacity(text.len()),
        };
        for c in text.chars() {
            let glyph = self.glyph(c);
            let origin = placement.map(position, [pen_x, 0.0]);
            placement.glyphs.push((glyph.0, origin));
            pen_x += self.advance_units(glyph) * scale;
        }
        placement
    }

    /// Emits the outline of `glyph` at `size_px`, in pixels from its pen origin on the
    /// baseline (y down, unrotated).
    pub fn glyph_outline(&self, glyph: u16, size_px: f64, out: &mut dyn FnMut(PathOp)) {
        let scale = Scale {
            px_per_unit: size_px / self.units_per_em,
        };
        let mut sink = Sink { scale: &scale, out };
        let _ = self.face.outline_glyph(GlyphId(glyph), &mut sink);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bundled_face_has_latin_and_greek() {
        let font = font().unwrap();
        assert!(font.face.glyph_index('β').is_some());
        assert!(font.face.glyph_index('ψ').is_some());
        // It has no arrows: captions write "k_LR 5.3 -> 10.6".
        assert!(font.face.glyph_index('→').is_none());
        let wide = font.text_width("MMMM", 20.0);
        let narrow = font.text_width("iiii", 20.0);
        assert!(wide > 2.0 * narrow && wide < 80.0, "{wide} {narrow}");
        assert!((font.text_width("ab", 40.0) - 2.0 * font.text_width("ab", 20.0)).abs() < 1e-9);
    }

    /// The outline points of `text`, placed.
    fn placed_points(
        text: &str,
        position: [f64; 2],
        anchor: Anchor,
        rotation_deg: f64,
    ) -> Vec<[f64; 2]> {
        let font = font().unwrap();
        let placement = font.place(text, 100.0, position, anchor, rotation_deg);
        let mut points = Vec::new();
        for &(glyph, origin) in &placement.glyphs {
            font.glyph_outline(glyph, 100.0, &mut |op| {
                if let PathOp::MoveTo(p) | PathOp::LineTo(p) = op {
                    points.push(placement.map(origin, p));
                }
            });
        }
        points
    }

    #[test]
    fn outlines_sit_on_the_baseline_and_follow_the_anchor() {
        let points = placed_points("E", [500.0, 300.0], Anchor::End, 0.0);
        let max_x = points.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
        let min_y = points.iter().map(|p| p[1]).fold(f64::MAX, f64::min);
        let max_y = points.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        assert!(max_x <= 500.0 && max_x > 480.0, "{max_x}");
        // A capital stands above the baseline (y down), about 0.7 em tall.
        assert!(
            (max_y - 300.0).abs() < 1.0 && (230.0..250.0).contains(&min_y),
            "{min_y} {max_y}"
        );
        let rotated = placed_points("E", [0.0, 0.0], Anchor::Start, -90.0);
        // Rotated a quarter turn counter-clockwise, the glyph rises along -y.
        assert!(rotated.iter().all(|p| p[1] <= 1e-9 && p[0] <= 1e-9));
    }

    #[test]
    fn glyphs_follow_each_other_by_their_advance() {
        let font = font().unwrap();
        let placement = font.place("ab", 20.0, [10.0, 40.0], Anchor::Start, 0.0);
        let [(_, a), (_, b)] = placement.glyphs[..] else {
            panic!("two glyphs expected");
        };
        assert_eq!(a, [10.0, 40.0]);
        assert!((b[0] - 10.0 - font.text_width("a", 20.0)).abs() < 1e-9 && b[1] == 40.0);
    }
}
