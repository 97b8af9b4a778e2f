//! Figure export: one layout drawn offscreen by the GPU into a PNG, and written as SVG.
//! Both files are written atomically.

use std::path::{Path, PathBuf};

use thiserror::Error;

use super::figure::Figure;
use super::layout::{Layout, layout_export};
use super::offscreen::{OffscreenRenderer, RenderError};
use super::png_export::encode_png;
use super::svg::to_svg;
use super::tessellate::tessellate;
use crate::atomic_write::write_atomically;

/// Canvas sizes accepted at the edges: enough for a thumbnail, small enough for memory.
pub const MIN_SIZE_PX: u32 = 64;
pub const MAX_SIZE_PX: u32 = 8192;

/// Why a figure could not be exported.
#[derive(Debug, Error)]
pub enum ExportError {
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// Text sizes accepted for `--font-scale`: times the size the canvas gives.
pub const FONT_SCALE_RANGE: std::ops::RangeInclusive<f64> = 0.5..=4.0;

/// A `--font-scale` outside [`FONT_SCALE_RANGE`].
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("`{0}` is not a font scale from 0.5 to 4 (1 = the size the canvas gives), e.g. 1.5")]
pub struct FontScaleError(String);

/// Parses a font scale (e.g. `1.5`).
pub fn parse_font_scale(text: &str) -> Result<f64, FontScaleError> {
    match text.trim().parse::<f64>() {
        Ok(scale) if FONT_SCALE_RANGE.contains(&scale) => Ok(scale),
        _ => Err(FontScaleError(text.to_string())),
    }
}

/// A canvas size that is not `WxH` within [`MIN_SIZE_PX`]..=[`MAX_SIZE_PX`].
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("`{0}` is not a size WxH with W and H from {MIN_SIZE_PX} to {MAX_SIZE_PX}, e.g. 1200x800")]
pub struct SizeError(String);

/// Parses `WxH` (e.g. `1200x800`).
pub fn parse_size(text: &str) -> Result<(u32, u32), SizeError> {
    let invalid = || SizeError(text.to_string());
    let (w, h) = text.trim().split_once(['x', 'X']).ok_or_else(invalid)?;
    let w: u32 = w.trim().parse().map_err(|_| invalid())?;
    let h: u32 = h.trim().parse().map_err(|_| invalid())?;
    if (MIN_SIZE_PX..=MAX_SIZE_PX).contains(&w) && (MIN_SIZE_PX..=MAX_SIZE_PX).contains(&h) {
        Ok((w, h))
    } else {
        Err(invalid())
    }
}

/// The laid-out figure as PNG bytes, rendered by `renderer`.
pub fn png_bytes(
    renderer: &mut OffscreenRenderer,
    placed: &Layout,
) -> Result<Vec<u8>, RenderError> {
    let image = renderer.render(&tessellate(&placed.scene))?;
    encode_png(&image)
}

/// A figure's PNG and SVG files, each only if asked for.
#[derive(Debug, Default)]
pub struct FigureBytes {
    pub png: Option<Vec<u8>>,
    pub svg: Option<Vec<u8>>,
}

/// Figures side by side on one canvas, as PNG and SVG bytes (each only if asked for),
/// for a caller that writes them itself.
pub fn figure_bytes(
    figures: &[Figure],
    size: (u32, u32),
    png: bool,
    svg: bool,
    font_scale: f64,
) -> Result<FigureBytes, RenderError> {
    let placed = layout_export(figures, size.0, size.1, font_scale);
    let svg = svg.then(|| to_svg(&placed.scene).into_bytes());
    let png = if png {
        let mut renderer = OffscreenRenderer::new()?;
        Some(png_bytes(&mut renderer, &placed)?)
    } else {
        None
    };
    Ok(FigureBytes { png, svg })
}

/// Writes figures, side by side on one canvas, as PNG and/or SVG.
pub fn write_figures(
    figures: &[Figure],
    size: (u32, u32),
    png: Option<&Path>,
    svg: Option<&Path>,
) -> Result<(), ExportError> {
    let bytes = figure_bytes(figures, size, png.is_some(), svg.is_some(), 1.0)?;
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes).map_err(|source| ExportError::Write {
            path: path.to_path_buf(),
            source,
        })
    };
    if let (Some(path), Some(bytes)) = (svg, bytes.svg) {
        write(path, &bytes)?;
    }
    if let (Some(path), Some(bytes)) = (png, bytes.png) {
        write(path, &bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn font_scales() {
        assert_eq!(parse_font_scale("1.5"), Ok(1.5));
        assert_eq!(parse_font_scale(" 0.5"), Ok(0.5));
        for bad in ["0", "-1", "5", "big", "NaN"] {
            let message = parse_font_scale(bad)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert!(
                message.contains(bad) && message.contains("0.5 to 4"),
                "{bad}: {message}"
            );
        }
    }

    #[test]
    fn sizes() {
        assert_eq!(parse_size("1200x800"), Ok((1200, 800)));
        assert_eq!(parse_size(" 3000X2000 "), Ok((3000, 2000)));
        for bad in ["1200", "0x800", "12x8", "99999x800", "axb", "1200x-5"] {
            let message = parse_size(bad)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert!(
                message.contains(bad.trim()) && message.contains("WxH"),
                "{bad}: {message}"
            );
        }
    }
}
