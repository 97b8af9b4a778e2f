//! Text as coverage bitmaps: each glyph's outline rasterized once per size, rotation
//! and quarter-pixel position by its exact area coverage (ab_glyph_rasterizer), to be
//! drawn as one textured quad on whole pixels. Every raster output (the app's figures,
//! moving or still, and PNG, GIF and snapshot exports) draws text this way, so a glyph
//! has the same pixels wherever it is drawn at the same place.
//!
//! Why not fill the outlines as triangles: a glyph filled by lyon is dozens of thin
//! triangles, and a software rasterizer (lavapipe) pays for every one at each of the
//! canvas's four samples; text was two thirds of a moving figure's frame. Area
//! coverage also gives 256 levels of edge shading where 4x MSAA gives five.
//!
//! Why a quarter pixel: a glyph's origin is rounded to the nearest quarter pixel (at
//! most an eighth of a pixel away), so that tick labels and moving text reuse a few
//! bitmaps instead of one per fractional position; font renderers place glyphs on the
//! same kind of sub-pixel grid.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use ab_glyph_rasterizer::{Rasterizer, point};

use super::font::{Font, PathOp};

/// Positions a glyph may take within a pixel, along each axis.
const PHASES_PER_PX: f64 = 4.0;

/// Enough for every glyph of several figures at their few sizes and positions; past it
/// the cache starts again rather than grow without bound.
const CACHE_MAX: usize = 16_384;

/// What a glyph's bitmap depends on: the glyph, its size, the text's rotation (by the
/// bits of its cosine and sine) and the origin's quarter-pixel phase in x and y.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct GlyphKey {
    pub glyph: u16,
    size_bits: u64,
    cos_bits: u64,
    sin_bits: u64,
    phase: [u8; 2],
}

/// A glyph's coverage, one byte a pixel (0 none, 255 covered), rows top first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GlyphBitmap {
    pub key: GlyphKey,
    pub width: u32,
    pub height: u32,
    /// Where the bitmap's top left pixel lies from the pixel that holds the glyph's
    /// rounded origin.
    pub offset_px: [i32; 2],
    pub coverage: Vec<u8>,
}

/// A glyph to draw: its bitmap and the pixel its top left corner covers.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedGlyph {
    pub bitmap: Arc<GlyphBitmap>,
    pub top_left_px: [i32; 2],
}

/// The glyph `glyph` of `font` at `size_px`, rotated by (`cos`, `sin`) (as
/// [`super::font::TextPlacement::map`]) with its pen origin at `origin_px`; None for
/// a glyph with no ink (a space) or one off any canvas.
pub fn place(
    font: &Font,
    glyph: u16,
    size_px: f64,
    (cos, sin): (f64, f64),
    origin_px: [f64; 2],
) -> Option<PlacedGlyph> {
    let rounded = origin_px.map(|v| (v * PHASES_PER_PX).round());
    if !rounded.iter().all(|v| v.is_finite() && v.abs() < 1e9) {
        return None;
    }
    let whole = rounded.map(|v| (v / PHASES_PER_PX).floor());
    let phase = [0, 1].map(|i| (rounded[i] - whole[i] * PHASES_PER_PX) as u8);
    let key = GlyphKey {
        glyph,
        size_bits: size_px.to_bits(),
        cos_bits: cos.to_bits(),
        sin_bits: sin.to_bits(),
        phase,
    };
    let bitmap = bitmap(font, key)?;
    let top_left_px = [0, 1].map(|i| whole[i] as i32 + bitmap.offset_px[i]);
    Some(PlacedGlyph {
        bitmap,
        top_left_px,
    })
}

fn cache() -> &'static Mutex<HashMap<GlyphKey, Option<Arc<GlyphBitmap>>>> {
    static CACHE: OnceLock<Mutex<HashMap<GlyphKey, Option<Arc<GlyphBitmap>>>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// The bitmap of `key`, from the cache or rasterized now.
fn bitmap(font: &Font, key: GlyphKey) -> Option<Arc<GlyphBitmap>> {
    if let Ok(cache) = cache().lock()
        && let Some(bitmap) = cache.get(&key)
    {
        return bitmap.clone();
    }
    let bitmap = rasterize(font, key).map(Arc::new);
    if let Ok(mut cache) = cache().lock() {
        if cache.len() >= CACHE_MAX {
            cache.clear();
        }
        cache.insert(key, bitmap.clone());
    }
    bitmap
}

/// The outline of `key`'s glyph turned and moved to its phase, as closed contours of
/// lines and curves in pixels from the pixel holding the rounded origin.
fn outline(font: &Font, key: &GlyphKey) -> Vec<PathOp> {
    let (cos, sin) = (f64::from_bits(key.cos_bits), f64::from_bits(key.sin_bits));
    let shift = key.phase.map(|p| f64::from(p) / PHASES_PER_PX);
    let at = |p: [f64; 2]| {
        [
            shift[0] + p[0] * cos - p[1] * sin,
            shift[1] + p[0] * sin + p[1] * cos,
        ]
    };
    let mut ops = Vec::new();
    font.glyph_outline(key.glyph, f64::from_bits(key.size_bits), &mut |op| {
        ops.push(match op {
            PathOp::MoveTo(a) => PathOp::MoveTo(at(a)),
            PathOp::LineTo(a) => PathOp::LineTo(at(a)),
            PathOp::QuadTo(c, a) => PathOp::QuadTo(at(c), at(a)),
            PathOp::CubicTo(c1, c2, a) => PathOp::CubicTo(at(c1), at(c2), at(a)),
            PathOp::Close => PathOp::Close,
        })
    });
    ops
}

/// Every point of `ops`, control points included (the curves lie within their hull).
fn points(ops: &[PathOp]) -> impl Iterator<Item = [f64; 2]> + '_ {
    ops.iter().flat_map(|op| match *op {
        PathOp::MoveTo(a) | PathOp::LineTo(a) => vec![a],
        PathOp::QuadTo(c, a) => vec![c, a],
        PathOp::CubicTo(c1, c2, a) => vec![c1, c2, a],
        PathOp::Close => vec![],
    })
}

/// Larger than any glyph of any figure; a bigger one is not drawn.
const MAX_SIDE_PX: f64 = 4096.0;

fn rasterize(font: &Font, key: GlyphKey) -> Option<GlyphBitmap> {
    let ops = outline(font, &key);
    let (mut min, mut max) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in points(&ops) {
        for i in 0..2 {
            min[i] = min[i].min(p[i]);
            max[i] = max[i].max(p[i]);
        }
    }
    if min[0] > max[0] || min[1] > max[1] {
        return None;
    }
    let first = min.map(f64::floor);
    let size = [0, 1].map(|i| (max[i].ceil() - first[i]).max(1.0));
    if !size.iter().all(|s| *s <= MAX_SIDE_PX) || !first.iter().all(|f| f.abs() < 1e6) {
        return None;
    }
    let (width, height) = (size[0] as usize, size[1] as usize);
    let mut raster = Rasterizer::new(width, height);
    let p = |q: [f64; 2]| point((q[0] - first[0]) as f32, (q[1] - first[1]) as f32);
    // Each contour closed back to its start, as the outline's fill implies.
    let (mut start, mut pen) = (None, [0.0; 2]);
    let close = |raster: &mut Rasterizer, start: &mut Option<[f64; 2]>, pen: [f64; 2]| {
        if let Some(s) = start.take()
            && s != pen
        {
            raster.draw_line(p(pen), p(s));
        }
    };
    for op in &ops {
        match *op {
            PathOp::MoveTo(a) => {
                close(&mut raster, &mut start, pen);
                start = Some(a);
                pen = a;
            }
            PathOp::LineTo(a) => {
                raster.draw_line(p(pen), p(a));
                pen = a;
            }
            PathOp::QuadTo(c, a) => {
                raster.draw_quad(p(pen), p(c), p(a));
                pen = a;
            }
            PathOp::CubicTo(c1, c2, a) => {
                raster.draw_cubic(p(pen), p(c1), p(c2), p(a));
                pen = a;
            }
            PathOp::Close => {
                close(&mut raster, &mut start, pen);
                if let Some(s) = start {
                    pen = s;
                }
            }
        }
    }
    close(&mut raster, &mut start, pen);
    let mut coverage = vec![0u8; width * height];
    raster.for_each_pixel(|i, alpha| {
        if let Some(c) = coverage.get_mut(i) {
            *c = (alpha.clamp(0.0, 1.0) * 255.0).round() as u8;
        }
    });
    if coverage.iter().all(|&c| c == 0) {
        return None;
    }
    Some(GlyphBitmap {
        key,
        width: width as u32,
        height: height as u32,
        offset_px: [first[0] as i32, first[1] as i32],
        coverage,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::font::font;

    fn the_font() -> &'static Font {
        font().unwrap_or_else(|| panic!("the bundled font"))
    }

    fn glyph(c: char) -> u16 {
        let placement = the_font().place(
            &c.to_string(),
            20.0,
            [0.0, 0.0],
            crate::plot::scene::Anchor::Start,
            0.0,
        );
        placement.glyphs[0].0
    }

    fn ink(bitmap: &GlyphBitmap) -> f64 {
        bitmap.coverage.iter().map(|&c| f64::from(c) / 255.0).sum()
    }

    #[test]
    fn a_square_glyph_like_l_covers_its_stem_and_a_space_has_no_bitmap() {
        let font = the_font();
        let l = place(font, glyph('l'), 40.0, (1.0, 0.0), [10.0, 50.0]);
        let l = l.unwrap_or_else(|| panic!("an l has ink"));
        // The stem stands on the baseline (y 50) and rises over half the size.
        assert!(l.top_left_px[1] < 50 - 20, "{:?}", l.top_left_px);
        assert!(l.top_left_px[1] + l.bitmap.height as i32 <= 51);
        // Ubuntu Light's l at 40 px: a stem about 2.6 px wide and 29 px high.
        let area = ink(&l.bitmap);
        assert!(area > 50.0 && area < 120.0, "{area}");
        assert!(place(font, glyph(' '), 40.0, (1.0, 0.0), [10.0, 50.0]).is_none());
    }

    #[test]
    fn origins_round_to_a_quarter_pixel_and_equal_phases_share_a_bitmap() {
        let font = the_font();
        let g = glyph('8');
        let at = |x: f64, y: f64| place(font, g, 13.0, (1.0, 0.0), [x, y]).unwrap();
        let a = at(10.26, 20.0);
        let b = at(33.24, 7.0);
        assert_eq!(
            a.bitmap.key, b.bitmap.key,
            "phase 1/4 in x, 0 in y for both"
        );
        assert!(Arc::ptr_eq(&a.bitmap, &b.bitmap));
        assert_eq!(b.top_left_px[0] - a.top_left_px[0], 23);
        assert_eq!(b.top_left_px[1] - a.top_left_px[1], -13);
        let c = at(10.5, 20.0);
        assert_ne!(a.bitmap.key, c.bitmap.key);
        // A shift within the pixel moves ink, not the amount of it.
        assert!((ink(&a.bitmap) - ink(&c.bitmap)).abs() < 0.02 * ink(&a.bitmap));
    }

    #[test]
    fn a_quarter_turn_keeps_the_ink_and_swaps_the_sides() {
        let font = the_font();
        let g = glyph('T');
        let flat = place(font, g, 30.0, (1.0, 0.0), [40.0, 40.0]).unwrap();
        let (sin, cos) = (-90f64).to_radians().sin_cos();
        let up = place(font, g, 30.0, (cos, sin), [40.0, 40.0]).unwrap();
        let (a, b) = (ink(&flat.bitmap), ink(&up.bitmap));
        assert!((a - b).abs() < 0.01 * a, "{a} {b}");
        let flat_size = (flat.bitmap.width, flat.bitmap.height);
        let up_size = (up.bitmap.height, up.bitmap.width);
        assert!(flat_size.0.abs_diff(up_size.0) <= 1 && flat_size.1.abs_diff(up_size.1) <= 1);
        // Turned up about its origin, the T's ink runs up from it and to its left.
        assert!(up.top_left_px[0] + up.bitmap.width as i32 <= 41);
        assert!(up.top_left_px[1] + up.bitmap.height as i32 <= 41);
    }

    #[test]
    fn coverage_is_graded_at_the_edges_not_five_levels() {
        let bitmap = place(the_font(), glyph('o'), 17.0, (1.0, 0.0), [3.1, 20.0])
            .unwrap()
            .bitmap;
        let mut levels: Vec<u8> = bitmap.coverage.clone();
        levels.sort_unstable();
        levels.dedup();
        assert!(levels.len() > 20, "{} levels", levels.len());
    }
}
