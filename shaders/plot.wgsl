// Draws plot meshes: coloured triangles in pixel coordinates (origin top left, y down).
// Colours are straight-alpha sRGB values passed through unchanged, so blending happens
// in gamma space on a non-sRGB target, as egui and SVG viewers do.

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

struct VertexIn {
    @location(0) position_px: vec2<f32>,
    @location(1) color: vec4<f32>,
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let px = in.position_px * view.scale + view.offset;
    let ndc = px / view.viewport_px * 2.0 - 1.0;
    var out: VertexOut;
    // Pixel rows grow downwards, clip-space y grows upwards.
    out.clip = vec4<f32>(ndc.x, -ndc.y, 0.0, 1.0);
    out.color = in.color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.color;
}
