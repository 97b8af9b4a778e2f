// Copies a plot texture onto the area egui gave a paint callback: a quad that covers
// the viewport (egui sets the viewport to the callback's rect), texel for pixel.
//
// Written so that Mesa's llvmpipe (lavapipe) takes its "linear" path for it, which
// copies rows of texels instead of running a shader for each pixel, several times
// faster (docs/performance.md, "The plot's copy into the window").
// What that path asks (Mesa 22.3, lp_state_fs_analysis.c and lp_state_fs.c): the
// colour is one texture sample whose coordinate is taken straight from an
// interpolated input's components (hence the vec4 varying read as .xy), a 2D
// texture in the target's format, nearest filtering, no blending, one sample, and
// a B8G8R8A8 or B8G8R8X8 target. Other rasterizers draw the same pixels: the texture
// has the viewport's size, so each pixel's centre falls on a texel's centre.

@group(0) @binding(0)
var plot: texture_2d<f32>;
@group(0) @binding(1)
var nearest: sampler;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec4<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // Two triangles, (0,0) (1,0) (0,1) and (1,0) (1,1) (0,1), in uv.
    let corner = array<vec2<f32>, 6>(
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 0.0), vec2<f32>(0.0, 1.0),
        vec2<f32>(1.0, 0.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let uv = corner[index];
    var out: VertexOut;
    out.clip = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = vec4<f32>(uv, 0.0, 1.0);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return textureSample(plot, nearest, in.uv.xy);
}
