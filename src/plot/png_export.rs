//! PNG files of rendered figures, and reading them back for snapshot tests.

use std::io::Cursor;

use super::offscreen::{RenderError, RgbaImage};

/// Encodes `image` as an 8-bit RGBA PNG.
pub fn encode_png(image: &RgbaImage) -> Result<Vec<u8>, RenderError> {
    let expected = image.width as usize * image.height as usize * 4;
    if image.pixels.len() != expected {
        return Err(RenderError::PngEncode(format!(
            "a {}x{} image needs {expected} bytes of RGBA, got {}",
            image.width,
            image.height,
            image.pixels.len()
        )));
    }
    let encode_error = |e: png::EncodingError| RenderError::PngEncode(e.to_string());
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, image.width, image.height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(encode_error)?;
    writer
        .write_image_data(&image.pixels)
        .map_err(encode_error)?;
    writer.finish().map_err(encode_error)?;
    Ok(bytes)
}

/// Decodes an 8-bit RGBA or RGB PNG (RGB gets opaque alpha); other formats are refused
/// rather than converted, since snapshots are written by [`encode_png`].
pub fn decode_png(bytes: &[u8]) -> Result<RgbaImage, RenderError> {
    let decode_error = |e: png::DecodingError| RenderError::PngDecode(e.to_string());
    let mut reader = png::Decoder::new(Cursor::new(bytes))
        .read_info()
        .map_err(decode_error)?;
    let (color, depth) = reader.output_color_type();
    if depth != png::BitDepth::Eight || !matches!(color, png::ColorType::Rgba | png::ColorType::Rgb)
    {
        return Err(RenderError::PngDecode(format!(
            "{color:?} at {depth:?} bits is not supported: expected 8-bit RGBA or RGB"
        )));
    }
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| RenderError::PngDecode("image too large for memory".to_string()))?;
    let mut buffer = vec![0; size];
    let info = reader.next_frame(&mut buffer).map_err(decode_error)?;
    buffer.truncate(info.buffer_size());
    let pixels = match color {
        png::ColorType::Rgb => buffer
            .chunks_exact(3)
            .flat_map(|rgb| [rgb[0], rgb[1], rgb[2], 255])
            .collect(),
        _ => buffer,
    };
    Ok(RgbaImage {
        width: info.width,
        height: info.height,
        pixels,
    })
}
