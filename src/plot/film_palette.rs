//! One palette for a whole animation, and each frame written as its change from the
//! last. The playback figures draw the same few colours in every frame (white paper,
//! the run and ghost styles, the mechanisms' arrows, black text and their
//! antialiased edges), so a palette learnt once from a few frames serves them all;
//! quantizing every frame afresh spent most of a film's time. Pixels mapped through a
//! table of 6 bits per channel cost a lookup each, and only the rectangle that changed
//! is encoded, the rest left transparent over the previous frame.

use gif::{DisposalMethod, Frame};

/// The palette index left transparent: "as in the previous frame".
pub const UNCHANGED: u8 = 255;
/// Colours the quantizer may choose (all but [`UNCHANGED`]).
const COLOURS: usize = 255;
/// NeuQuant's sampling factor (1 best .. 30 fastest); it learns from a few frames only.
const SAMPLING: i32 = 3;
/// Bits kept of each colour channel for the lookup table.
const BITS: u32 = 6;

/// A palette learnt from sample frames and the table mapping colours to it.
pub struct FilmPalette {
    rgb: Vec<u8>,
    table: Vec<u8>,
}

/// The table's slot of an RGBA pixel.
fn slot(pixel: &[u8]) -> usize {
    let keep = |c: u8| usize::from(c >> (8 - BITS));
    (keep(pixel[0]) << (2 * BITS)) | (keep(pixel[1]) << BITS) | keep(pixel[2])
}

impl FilmPalette {
    /// Learns the palette from `samples`, RGBA frames (opaque; alpha is ignored).
    pub fn learn(samples: &[&[u8]]) -> Self {
        let pixels: Vec<u8> = samples.iter().flat_map(|s| s.iter().copied()).collect();
        let quantizer = color_quant::NeuQuant::new(SAMPLING, COLOURS, &pixels);
        let mut rgb = quantizer.color_map_rgb();
        rgb.resize(3 * 256, 0);
        // Each slot's colour repeats its kept bits into the dropped ones, so that the
        // slots of 0 and 255 stand for 0 and 255 exactly.
        let channel = |s: usize, shift: u32| {
            let kept = ((s >> shift) & ((1 << BITS) - 1)) as u8;
            (kept << (8 - BITS)) | (kept >> (2 * BITS - 8))
        };
        let table = (0..1usize << (3 * BITS))
            .map(|s| {
                let colour = [channel(s, 2 * BITS), channel(s, BITS), channel(s, 0), 255];
                // index_of is below 255: the quantizer has 255 colours.
                quantizer.index_of(&colour) as u8
            })
            .collect();
        Self { rgb, table }
    }

    /// The 256 RGB entries, the last one [`UNCHANGED`].
    pub fn rgb(&self) -> &[u8] {
        &self.rgb
    }

    /// The palette index of each pixel of an RGBA frame.
    pub fn indices(&self, rgba: &[u8]) -> Vec<u8> {
        rgba.chunks_exact(4).map(|p| self.table[slot(p)]).collect()
    }
}

/// The frame that turns `previous` (palette indices of the whole canvas, None for the
/// first frame) into `current`: the smallest rectangle holding every changed pixel,
/// with the unchanged ones in it [`UNCHANGED`]. A frame with no change is one
/// transparent pixel, so that it still holds its delay.
pub fn delta_frame(
    previous: Option<&[u8]>,
    current: &[u8],
    width: u16,
    height: u16,
) -> Frame<'static> {
    let (w, h) = (usize::from(width), usize::from(height));
    let changed = |i: usize| previous.is_none_or(|p| p[i] != current[i]);
    let (mut left, mut right, mut top, mut bottom) = (w, 0, h, 0);
    for y in 0..h {
        for x in 0..w {
            if changed(y * w + x) {
                left = left.min(x);
                right = right.max(x + 1);
                top = top.min(y);
                bottom = bottom.max(y + 1);
            }
        }
    }
    let mut frame = Frame {
        dispose: DisposalMethod::Keep,
        transparent: Some(UNCHANGED),
        ..Frame::default()
    };
    if left >= right {
        frame.width = 1;
        frame.height = 1;
        frame.buffer = vec![UNCHANGED].into();
        return frame;
    }
    let mut buffer = Vec::with_capacity((right - left) * (bottom - top));
    for y in top..bottom {
        for x in left..right {
            let i = y * w + x;
            buffer.push(if changed(i) { current[i] } else { UNCHANGED });
        }
    }
    // The rectangle lies within the canvas, whose sides fit u16.
    let side = |v: usize| u16::try_from(v).unwrap_or(u16::MAX);
    frame.left = side(left);
    frame.top = side(top);
    frame.width = side(right - left);
    frame.height = side(bottom - top);
    frame.buffer = buffer.into();
    frame
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opaque(colours: &[[u8; 3]]) -> Vec<u8> {
        colours
            .iter()
            .flat_map(|c| [c[0], c[1], c[2], 255])
            .collect()
    }

    #[test]
    fn the_figures_colours_survive_within_the_tables_resolution() {
        // White paper, black text, a blue track, a red arrow and a grey edge.
        let colours = [
            [255, 255, 255],
            [0, 0, 0],
            [31, 119, 180],
            [214, 39, 40],
            [128, 128, 128],
        ];
        let mut frame = Vec::new();
        for (k, c) in colours.iter().enumerate() {
            // Weight the paper as a figure does: most pixels are white.
            frame.extend(std::iter::repeat_n(*c, if k == 0 { 4000 } else { 500 }));
        }
        let pixels = opaque(&frame);
        let palette = FilmPalette::learn(&[&pixels]);
        for c in colours {
            let index = usize::from(palette.indices(&opaque(&[c]))[0]);
            assert!(index < 255);
            let got = &palette.rgb()[3 * index..3 * index + 3];
            for (g, want) in got.iter().zip(c) {
                assert!(
                    (i16::from(*g) - i16::from(want)).abs() <= 6,
                    "{c:?} -> {got:?}"
                );
            }
        }
    }

    #[test]
    fn a_delta_frame_holds_only_the_changed_rectangle() {
        let previous = vec![1u8; 6 * 4];
        let mut current = previous.clone();
        current[6 + 2] = 7; // (2, 1)
        current[2 * 6 + 4] = 9; // (4, 2)
        let frame = delta_frame(Some(&previous), &current, 6, 4);
        assert_eq!(
            (frame.left, frame.top, frame.width, frame.height),
            (2, 1, 3, 2)
        );
        assert_eq!(
            &frame.buffer[..],
            &[7, UNCHANGED, UNCHANGED, UNCHANGED, UNCHANGED, 9]
        );
        assert_eq!(frame.transparent, Some(UNCHANGED));
        let first = delta_frame(None, &current, 6, 4);
        assert_eq!((first.width, first.height, first.buffer.len()), (6, 4, 24));
        let still = delta_frame(Some(&current), &current, 6, 4);
        assert_eq!(
            (still.width, still.height, &still.buffer[..]),
            (1, 1, &[UNCHANGED][..])
        );
    }
}
