// Copies a plot texture onto the area egui gave a paint callback: one triangle that
// covers the viewport (egui sets the viewport to the callback's rect), texel for
// pixel. A flat shader like this costs a software rasterizer a few ns a pixel, where
// egui's own image shader costs some 60; loading the texel rather than filtering
// four gives the same colour (the texture has the viewport's size, so each pixel's
// centre is a texel's) for less.

@group(0) @binding(0)
var plot: texture_2d<f32>;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // (0,0), (2,0), (0,2) in uv: a triangle whose inside holds the unit square.
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: VertexOut;
    out.clip = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(plot));
    let last = vec2<i32>(size) - 1;
    let at = clamp(vec2<i32>(floor(in.uv * size)), vec2<i32>(0), last);
    return textureLoad(plot, at, 0);
}
