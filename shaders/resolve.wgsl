// Resolves rectangles of a kept multisampled picture into the picture shown: each
// pixel the mean of its samples, as a render pass's resolve gives it, but only where
// the quads (the rectangles that changed) are drawn, so the rest costs nothing.

@group(0) @binding(0)
var canvas: texture_multisampled_2d<f32>;

@vertex
fn vs_main(@location(0) ndc: vec2<f32>) -> @builtin(position) vec4<f32> {
    return vec4<f32>(ndc, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let pixel = vec2<i32>(floor(position.xy));
    // The samples' sum, written out for the pipeline's sample count
    // (incremental/resolve.rs): lavapipe runs a loop over textureNumSamples far
    // slower (docs/performance.md), and this is the same sum in the same order.
    let sum = SUM_OF_SAMPLES;
    return sum / SAMPLE_COUNT.0;
}
