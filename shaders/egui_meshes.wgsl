// Draws egui's tessellated widgets: vertices in points, texture coordinates into an
// egui texture (the font atlas), and a premultiplied sRGB colour that the texel
// multiplies. The target is a non-sRGB format: colours stay in gamma space, as egui
// blends them. One texture sample a pixel and no other work, so that a software
// rasterizer spends little on each pixel.

struct Screen {
    // The window's size in points.
    size_points: vec2<f32>,
    // Pads the struct to 16 bytes.
    _pad: vec2<f32>,
}

@group(0) @binding(0)
var<uniform> screen: Screen;

@group(1) @binding(0)
var egui_texture: texture_2d<f32>;
@group(1) @binding(1)
var egui_sampler: sampler;

struct VertexIn {
    @location(0) position_points: vec2<f32>,
    @location(1) uv: vec2<f32>,
    // Four bytes r, g, b, a (premultiplied, gamma), r in the lowest.
    @location(2) color: u32,
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) color: vec4<f32>,
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let ndc = in.position_points / screen.size_points * 2.0 - 1.0;
    var out: VertexOut;
    // Points grow downwards, clip-space y grows upwards.
    out.clip = vec4<f32>(ndc.x, -ndc.y, 0.0, 1.0);
    out.uv = in.uv;
    out.color = unpack4x8unorm(in.color);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.color * textureSample(egui_texture, egui_sampler, in.uv);
}
