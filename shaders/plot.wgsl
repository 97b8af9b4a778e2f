// Draws plot meshes: coloured triangles in pixel coordinates (origin top left, y down),
// and text as quads over whole pixels whose alpha is the glyph's coverage, read texel
// for pixel from the atlas. Colours are straight-alpha sRGB values passed through
// unchanged, so blending happens in gamma space on a non-sRGB target, as egui and SVG
// viewers do.

struct View {
    // Size of the area the mesh is drawn into, in pixels.
    viewport_px: vec2<f32>,
    // Affine map applied to the mesh's pixel positions first (pan and zoom without
    // re-tessellating): position * scale + offset. Identity by default.
    scale: vec2<f32>,
    offset: vec2<f32>,
    // Pads the struct to 32 bytes, a multiple of 16 as every backend accepts.
    _pad: vec2<f32>,
}

@group(0) @binding(0)
var<uniform> view: View;

// Glyph coverage, one byte a texel.
@group(0) @binding(1)
var glyphs: texture_2d<f32>;

struct VertexIn {
    @location(0) position_px: vec2<f32>,
    @location(1) color: vec4<f32>,
    // The atlas texel at this corner of a glyph's quad (unused by plain triangles).
    @location(2) texel: vec2<f32>,
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
}

fn clip_of(position_px: vec2<f32>) -> vec4<f32> {
    let px = position_px * view.scale + view.offset;
    let ndc = px / view.viewport_px * 2.0 - 1.0;
    // Pixel rows grow downwards, clip-space y grows upwards.
    return vec4<f32>(ndc.x, -ndc.y, 0.0, 1.0);
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = clip_of(in.position_px);
    out.color = in.color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.color;
}

struct GlyphOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) texel: vec2<f32>,
}

@vertex
fn vs_glyph(in: VertexIn) -> GlyphOut {
    var out: GlyphOut;
    out.clip = clip_of(in.position_px);
    out.color = in.color;
    out.texel = in.texel;
    return out;
}

@fragment
fn fs_glyph(in: GlyphOut) -> @location(0) vec4<f32> {
    // At a pixel's centre the texel coordinate is the texel's centre: floor finds it.
    let last = vec2<i32>(textureDimensions(glyphs)) - 1;
    let at = clamp(vec2<i32>(floor(in.texel)), vec2<i32>(0), last);
    let coverage = textureLoad(glyphs, at, 0).r;
    return vec4<f32>(in.color.rgb, in.color.a * coverage);
}
