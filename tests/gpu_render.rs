//! Renders small meshes offscreen and checks the pixels. Runs on any adapter, software
//! ones included (lavapipe); without one every test fails with the renderer's message.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

use quadrant::plot::mesh::{Mesh, Vertex};
use quadrant::plot::offscreen::{OffscreenRenderer, RenderError, RgbaImage};
use quadrant::plot::png_export::{decode_png, encode_png};

const WHITE: [f32; 4] = [1.0, 1.0, 1.0, 1.0];
const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
const HALF_BLUE: [f32; 4] = [0.0, 0.0, 1.0, 0.5];

fn renderer() -> OffscreenRenderer {
    OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"))
}

fn render(renderer: &mut OffscreenRenderer, mesh: &Mesh) -> RgbaImage {
    renderer.render(mesh).unwrap_or_else(|e| panic!("{e}"))
}

fn vertex(x: f32, y: f32, color: [f32; 4]) -> Vertex {
    Vertex::solid([x, y], color)
}

/// Appends an axis-aligned rectangle as two triangles.
fn push_rect(mesh: &mut Mesh, (x0, y0): (f32, f32), (x1, y1): (f32, f32), color: [f32; 4]) {
    let base = mesh.vertices.len() as u32;
    mesh.vertices.extend([
        vertex(x0, y0, color),
        vertex(x1, y0, color),
        vertex(x1, y1, color),
        vertex(x0, y1, color),
    ]);
    mesh.indices.extend([0, 1, 2, 0, 2, 3].map(|i| base + i));
}

/// 64x48 on white: a red right triangle with its right angle at the top left (so a
/// flipped y shows), and a 50 % blue rectangle on the right.
fn test_mesh() -> Mesh {
    let mut mesh = Mesh {
        skipped_shapes: 0,
        width_px: 64,
        height_px: 48,
        background: WHITE,
        vertices: vec![
            vertex(4.0, 4.0, RED),
            vertex(28.0, 4.0, RED),
            vertex(4.0, 40.0, RED),
        ],
        indices: vec![0, 1, 2],
        glyphs: Vec::new(),
        text_index_count: 0,
    };
    push_rect(&mut mesh, (36.0, 8.0), (60.0, 40.0), HALF_BLUE);
    mesh
}

fn pixel(image: &RgbaImage, x: u32, y: u32) -> [u8; 4] {
    image
        .pixel(x, y)
        .unwrap_or_else(|| panic!("pixel ({x}, {y}) outside {}x{}", image.width, image.height))
}

fn assert_near(actual: [u8; 4], expected: [u8; 4], tolerance: u8, what: &str) {
    let close = actual
        .iter()
        .zip(expected)
        .all(|(&a, e)| a.abs_diff(e) <= tolerance);
    assert!(
        close,
        "{what}: got {actual:?}, expected {expected:?} ±{tolerance}"
    );
}

#[test]
fn triangle_and_transparent_quad() {
    let mut renderer = renderer();
    let image = render(&mut renderer, &test_mesh());
    assert_eq!((image.width, image.height), (64, 48));
    assert_eq!(image.pixels.len(), 64 * 48 * 4);

    // Inside the triangle, near its right angle at the top left.
    for (x, y) in [(8, 8), (20, 8), (5, 30)] {
        assert_eq!(
            pixel(&image, x, y),
            [255, 0, 0, 255],
            "triangle at ({x}, {y})"
        );
    }
    // Below the hypotenuse: white only if the origin is at the top.
    assert_eq!(
        pixel(&image, 20, 30),
        [255, 255, 255, 255],
        "beside the triangle"
    );
    assert_eq!(pixel(&image, 63, 47), [255, 255, 255, 255], "far corner");
    assert_eq!(pixel(&image, 0, 0), [255, 255, 255, 255], "near corner");

    // 50 % blue over white, blended in gamma space.
    for (x, y) in [(37, 9), (48, 24), (59, 39)] {
        assert_near(pixel(&image, x, y), [127, 127, 255, 255], 2, "blended quad");
    }
    assert_eq!(pixel(&image, 48, 5), [255, 255, 255, 255], "above the quad");
}

#[test]
fn edges_are_antialiased() {
    let mut renderer = renderer();
    assert_eq!(
        renderer.sample_count(),
        4,
        "adapter {}",
        renderer.adapter_info()
    );
    let image = render(&mut renderer, &test_mesh());
    // Along the hypotenuse, red over white keeps r = 255 and ramps g and b together.
    let partial: Vec<_> = (4..40)
        .flat_map(|y| (0..32).map(move |x| (x, y)))
        .map(|(x, y)| pixel(&image, x, y))
        .filter(|p| p[0] == 255 && (20..=235).contains(&p[1]))
        .collect();
    assert!(
        partial.len() >= 20,
        "too few intermediate pixels: {partial:?}"
    );
    for p in &partial {
        assert_eq!(p[1], p[2], "partial coverage blends toward white: {p:?}");
    }
    // Pixel (17, 19) has two of the four standard sample positions inside (drivers may
    // place samples elsewhere, hence the wide margin).
    assert_near(
        pixel(&image, 17, 19),
        [255, 127, 127, 255],
        64,
        "half-covered pixel",
    );
}

#[test]
fn empty_mesh_renders_the_background() {
    let mut renderer = renderer();
    let empty = Mesh {
        skipped_shapes: 0,
        width_px: 64,
        height_px: 48,
        background: [0.2, 0.4, 0.6, 1.0],
        vertices: Vec::new(),
        indices: Vec::new(),
        glyphs: Vec::new(),
        text_index_count: 0,
    };
    let background = [51, 102, 153, 255];
    let image = render(&mut renderer, &empty);
    assert!(image.pixels.chunks_exact(4).all(|p| p == background));

    // The same renderer goes on to draw a full mesh and then nothing again.
    let full = render(&mut renderer, &test_mesh());
    assert_eq!(pixel(&full, 8, 8), [255, 0, 0, 255]);
    let again = render(&mut renderer, &empty);
    assert_eq!(again, image);
}

#[test]
fn rerendering_at_other_sizes() {
    let mut renderer = renderer();
    let first = render(&mut renderer, &test_mesh());

    // 30 px rows (120 bytes) are padded to 256 in the readback: a wrong unpadding shifts
    // the green band from row to row.
    let mut small = Mesh {
        skipped_shapes: 0,
        width_px: 30,
        height_px: 20,
        background: [0.0, 0.0, 0.0, 1.0],
        vertices: Vec::new(),
        indices: Vec::new(),
        glyphs: Vec::new(),
        text_index_count: 0,
    };
    push_rect(&mut small, (0.0, 0.0), (10.0, 20.0), [0.0, 1.0, 0.0, 1.0]);
    let image = render(&mut renderer, &small);
    assert_eq!((image.width, image.height), (30, 20));
    assert_eq!(image.pixels.len(), 30 * 20 * 4);
    for y in 0..20 {
        for x in 0..30 {
            let expected = if x < 10 {
                [0, 255, 0, 255]
            } else {
                [0, 0, 0, 255]
            };
            assert_eq!(pixel(&image, x, y), expected, "pixel ({x}, {y})");
        }
    }

    let back = render(&mut renderer, &test_mesh());
    assert_eq!(back, first, "the first size again gives the same image");
}

#[test]
fn rejects_empty_and_oversized_figures() {
    let mut renderer = renderer();
    let mut mesh = test_mesh();
    mesh.width_px = 0;
    let error = renderer.render(&mesh).err();
    assert!(
        matches!(
            error,
            Some(RenderError::EmptyFigure {
                width: 0,
                height: 48
            })
        ),
        "{error:?}"
    );

    mesh.width_px = 1_000_000;
    let message = renderer.render(&mesh).map(|_| ()).unwrap_err().to_string();
    assert!(
        message.starts_with("figure size 1000000x48 exceeds the GPU's limit of "),
        "{message}"
    );
    assert!(message.ends_with(" pixels"), "{message}");

    // Still usable afterwards.
    let image = render(&mut renderer, &test_mesh());
    assert_eq!(pixel(&image, 8, 8), [255, 0, 0, 255]);
}

#[test]
fn png_round_trip_is_exact() {
    let mut renderer = renderer();
    let image = render(&mut renderer, &test_mesh());
    let bytes = encode_png(&image).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let decoded = decode_png(&bytes).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(decoded, image);
}

#[test]
fn png_decodes_rgb_as_opaque() {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, 2, 1);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().unwrap();
    writer.write_image_data(&[1, 2, 3, 4, 5, 6]).unwrap();
    writer.finish().unwrap();

    let image = decode_png(&bytes).unwrap();
    assert_eq!((image.width, image.height), (2, 1));
    assert_eq!(image.pixels, [1, 2, 3, 255, 4, 5, 6, 255]);
}

#[test]
fn png_rejects_bad_input() {
    let short = RgbaImage {
        width: 2,
        height: 2,
        pixels: vec![0; 15],
    };
    let message = encode_png(&short).unwrap_err().to_string();
    assert_eq!(
        message,
        "could not encode PNG: a 2x2 image needs 16 bytes of RGBA, got 15"
    );

    assert!(matches!(
        decode_png(b"not a png"),
        Err(RenderError::PngDecode(_))
    ));

    let mut grey = Vec::new();
    let mut encoder = png::Encoder::new(&mut grey, 1, 1);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().unwrap();
    writer.write_image_data(&[7]).unwrap();
    writer.finish().unwrap();
    let message = decode_png(&grey).unwrap_err().to_string();
    assert!(message.contains("expected 8-bit RGBA or RGB"), "{message}");
}
