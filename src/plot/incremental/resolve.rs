//! The kept multisampled picture resolved into the one shown, rectangle by rectangle:
//! a render pass resolves its whole target, which for a picture that changed in a
//! few places costs a software rasterizer more than drawing the change.

use wgpu::util::DeviceExt;

use super::damage::PxRect;
use crate::plot::pipelines::{MAIN_ENTRY_POINTS, PipelineSpec, over_picture, render_pipeline};

const SHADER: &str = include_str!("../../../shaders/resolve.wgsl");

const ATTRIBUTES: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![0 => Float32x2];

/// The resolve shader for a canvas of `samples` per pixel: its samples summed one by
/// one from the first, as a loop would, then divided by their count.
fn shader(samples: u32) -> String {
    let loads: Vec<String> = (0..samples.max(1))
        .map(|i| format!("textureLoad(canvas, pixel, {i})"))
        .collect();
    SHADER
        .replace("SUM_OF_SAMPLES", &loads.join(" + "))
        .replace("SAMPLE_COUNT", &samples.max(1).to_string())
}

pub struct Resolve {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

impl Resolve {
    /// Resolves a canvas of `samples` per pixel into pictures of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("quadrant plot resolve"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: true,
                },
                count: None,
            }],
        });
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "quadrant plot resolve",
                shader: &shader(samples),
                entry_points: MAIN_ENTRY_POINTS,
                bind_group_layouts: &[&layout],
                vertex: Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<[f32; 2]>() as wgpu::BufferAddress,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &ATTRIBUTES,
                }),
                target_format: format,
                sample_count: 1,
                blend: None,
            },
        );
        Self { pipeline, layout }
    }

    /// The bind group that reads `canvas` (multisampled).
    pub fn bind_group(&self, device: &wgpu::Device, canvas: &wgpu::TextureView) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("quadrant plot resolve"),
            layout: &self.layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(canvas),
            }],
        })
    }

    /// Records the resolve of `rects` of the canvas `canvas` reads into `shown`
    /// (the rest of `shown` kept), both `size` pixels.
    pub fn record(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        canvas: &wgpu::BindGroup,
        shown: &wgpu::TextureView,
        size: (u32, u32),
        rects: &[PxRect],
    ) {
        let ndc = |x: u32, y: u32| {
            [
                x as f32 / size.0 as f32 * 2.0 - 1.0,
                1.0 - y as f32 / size.1 as f32 * 2.0,
            ]
        };
        let corners: Vec<[f32; 2]> = rects
            .iter()
            .flat_map(|r| {
                let (a, b, c, d) = (
                    ndc(r.x0, r.y0),
                    ndc(r.x1, r.y0),
                    ndc(r.x1, r.y1),
                    ndc(r.x0, r.y1),
                );
                [a, b, c, a, c, d]
            })
            .collect();
        if corners.is_empty() {
            return;
        }
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("quadrant plot resolve"),
            contents: bytemuck::cast_slice(&corners),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let mut pass = over_picture(encoder, "quadrant plot resolve", shown);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, canvas, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.draw(0..corners.len() as u32, 0..1);
    }
}
